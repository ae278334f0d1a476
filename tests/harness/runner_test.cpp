// The harness's trial loop: failing trials are recorded and the run goes on; results are in
// trial order whatever the number of jobs.
#include "tabletop/harness/runner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

namespace tabletop::harness {
namespace {

// Trial i yields i^2; trial 2 throws, trial 4 reports an algorithm outcome.
class FakePlan final : public StudyPlan {
 public:
  std::size_t num_trials() const override { return 6; }
  std::vector<std::string> key_columns() const override { return {"scene"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    return {static_cast<std::int64_t>(i)};
  }
  std::vector<std::string> result_columns() const override { return {"value", "other"}; }
  std::vector<std::string> curve_columns() const override { return {"x"}; }
  TrialOutput run_trial(std::size_t i) const override {
    if (i == 2) throw std::runtime_error("singular\nmatrix");
    TrialOutput out;
    out.results = {static_cast<std::int64_t>(i * i)};  // "other" left missing
    out.curves = {{static_cast<double>(i)}, {static_cast<double>(i) + 0.5}};
    if (i == 4) out.status = "no_convergence", out.error = "stopped at the iteration limit";
    return out;
  }
};

TEST(RunTrials, RecordsAFailingTrialAndGoesOn) {
  FakePlan plan;
  std::vector<std::string> lines;
  const TrialTables t =
      run_trials(plan, 2, true, "fake", [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(t.trials.size(), 6u);
  EXPECT_EQ(t.trials.to_csv(),
            "trial,scene,status,error,value,other\n"
            "0,0,ok,,0,\n"
            "1,1,ok,,1,\n"
            "2,2,error,singular matrix,,\n"
            "3,3,ok,,9,\n"
            "4,4,no_convergence,stopped at the iteration limit,16,\n"
            "5,5,ok,,25,\n");
  EXPECT_EQ(t.curves.size(), 10u);  // two rows for each of the five trials that returned
  EXPECT_EQ(lines.back(), "4 of 6 trials ok");
}

TEST(RunTrials, OrderDoesNotDependOnJobs) {
  FakePlan plan;
  const TrialTables one = run_trials(plan, 1, true, "fake", nullptr);
  const TrialTables four = run_trials(plan, 4, true, "fake", nullptr);
  EXPECT_EQ(one.trials.to_csv(), four.trials.to_csv());
  EXPECT_EQ(one.curves.to_csv(), four.curves.to_csv());
}

// Each trial evaluates two methods on the same data: one row per method.
class TwoMethodPlan final : public StudyPlan {
 public:
  std::size_t num_trials() const override { return 3; }
  std::vector<std::string> key_columns() const override { return {"scene"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    return {static_cast<std::int64_t>(i)};
  }
  std::vector<std::string> inner_key_columns() const override { return {"method"}; }
  std::vector<std::string> result_columns() const override { return {"error_m"}; }
  TrialOutput run_trial(std::size_t i) const override {
    if (i == 1) throw std::runtime_error("no table plane");
    TrialOutput out;
    out.rows = {{std::string("nearest"), 0.5 * static_cast<double>(i)},
                {std::string("gp"), 0.25 * static_cast<double>(i)}};
    return out;
  }
};

TEST(RunTrials, ATrialMayReturnOneRowPerMethod) {
  TwoMethodPlan plan;
  const TrialTables t = run_trials(plan, 2, true, "two", nullptr);
  EXPECT_EQ(t.trials.to_csv(),
            "trial,scene,method,status,error,error_m\n"
            "0,0,nearest,ok,,0\n"
            "0,0,gp,ok,,0\n"
            "1,1,,error,no table plane,\n"
            "2,2,nearest,ok,,1\n"
            "2,2,gp,ok,,0.5\n");
}

// FakePlan's trials in worker processes; trial 5 kills its worker (a crash in a library).
class ProcessPlan final : public StudyPlan {
 public:
  explicit ProcessPlan(bool crash) : crash_(crash) {}
  std::size_t num_trials() const override { return 6; }
  std::vector<std::string> key_columns() const override { return inner_.key_columns(); }
  std::vector<Cell> trial_key(std::size_t i) const override { return inner_.trial_key(i); }
  std::vector<std::string> result_columns() const override { return inner_.result_columns(); }
  std::vector<std::string> curve_columns() const override { return inner_.curve_columns(); }
  TrialOutput run_trial(std::size_t i) const override {
    if (crash_ && i == 5) std::raise(SIGSEGV);
    std::printf("noise on stdout from trial %zu\n", i);  // must not reach the harness's stdout
    return inner_.run_trial(i);
  }
  bool thread_safe() const override { return false; }

 private:
  FakePlan inner_;
  bool crash_;
};

TEST(RunTrials, WorkerProcessesGiveTheSameTablesAsThreads) {
  FakePlan threads;
  const TrialTables ref = run_trials(threads, 2, true, "threads", nullptr);
  for (int jobs : {1, 2, 3}) {
    ProcessPlan procs(false);
    testing::internal::CaptureStdout();
    const TrialTables t = run_trials(procs, jobs, true, "procs", nullptr);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
    EXPECT_EQ(t.trials.to_csv(), ref.trials.to_csv()) << jobs;
    EXPECT_EQ(t.curves.to_csv(), ref.curves.to_csv()) << jobs;
  }
}

TEST(RunTrials, AWorkerThatDiesCostsOnlyItsTrial) {
  ProcessPlan procs(true);
  const TrialTables t = run_trials(procs, 2, true, "procs", nullptr);
  ASSERT_EQ(t.trials.size(), 6u);
  EXPECT_EQ(t.trials.text(5, "status"), "error");
#if defined(__SANITIZE_ADDRESS__)
  // ASan catches the SIGSEGV, reports it and aborts (abort_on_error): the worker dies by SIGABRT.
  const std::string died = "the worker process running this trial died (signal 6";
#else
  const std::string died = "the worker process running this trial died (signal 11";
#endif
  EXPECT_EQ(t.trials.text(5, "error").rfind(died, 0), 0u) << t.trials.text(5, "error");
  EXPECT_EQ(t.trials.text(3, "status"), "ok");
  EXPECT_EQ(t.trials.text(3, "value"), "9");
}

// A thread-safe plan whose trial 1 runs for a minute and trial 3 allocates 4 GiB.
class HungryPlan final : public StudyPlan {
 public:
  std::size_t num_trials() const override { return 5; }
  std::vector<std::string> key_columns() const override { return {"scene"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    return {static_cast<std::int64_t>(i)};
  }
  std::vector<std::string> result_columns() const override { return {"value"}; }
  TrialOutput run_trial(std::size_t i) const override {
    if (i == 1) std::this_thread::sleep_for(std::chrono::seconds(60));
    TrialOutput out;
    if (i == 3) {
      std::vector<char> big(std::size_t{4} << 30, 1);
      out.results = {static_cast<std::int64_t>(big[12345])};
      return out;
    }
    out.results = {static_cast<std::int64_t>(i)};
    return out;
  }
};

// --trial-timeout and --trial-memory: the slow trial is stopped (timeout), the hungry one stops
// at its allocation (memory_limit), the others are untouched; neither stop is kept for
// --resume.
TEST(RunTrials, TrialLimitsStopTheSlowAndTheHungryTrialOnly) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: a worker under "
                  "RLIMIT_AS (--trial-memory) cannot start in this build";
#endif
  HungryPlan plan;
  const auto t0 = std::chrono::steady_clock::now();
  const TrialTables t = run_trials(plan, 2, true, "limits", nullptr, nullptr, nullptr,
                                   {.timeout_s = 1.0, .memory_mb = 512});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
  ASSERT_EQ(t.trials.size(), 5u);
  EXPECT_EQ(t.trials.text(1, "status"), "timeout");
  EXPECT_EQ(t.trials.text(1, "error"), "stopped after --trial-timeout 1 s");
  EXPECT_EQ(t.trials.text(3, "status"), "memory_limit");
  EXPECT_EQ(t.trials.text(3, "error"), "needed more than --trial-memory 512 MiB");
  for (std::size_t i : {0u, 2u, 4u}) {
    EXPECT_EQ(t.trials.text(i, "status"), "ok") << i;
    EXPECT_EQ(t.trials.text(i, "value"), std::to_string(i));
  }
}

}  // namespace
}  // namespace tabletop::harness
