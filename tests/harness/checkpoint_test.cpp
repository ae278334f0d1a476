// Interrupted runs: a finished trial survives on disk exactly, a resumed run gives the tables of
// an uninterrupted one, and the CLI refuses to mix runs or to drop finished trials silently.
#include "../../src/harness/checkpoint.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "../cli_util.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::harness {
namespace {

namespace fs = std::filesystem;
using detail::CheckpointStore;
using namespace tabletop::testing;

bool same_cell(const Cell& a, const Cell& b) {
  if (a.index() != b.index()) return false;
  if (const auto* x = std::get_if<double>(&a)) {
    const double y = std::get<double>(b);
    if (std::isnan(*x)) return std::isnan(y);
    return *x == y && std::signbit(*x) == std::signbit(y);
  }
  return a == b;
}

bool same_rows(const std::vector<std::vector<Cell>>& a, const std::vector<std::vector<Cell>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (a[r].size() != b[r].size()) return false;
    for (std::size_t c = 0; c < a[r].size(); ++c)
      if (!same_cell(a[r][c], b[r][c])) return false;
  }
  return true;
}

TEST(Checkpoint, ATrialRoundTripsBitForBit) {
  TrialOutput out;
  const double inf = std::numeric_limits<double>::infinity();
  out.results = {std::int64_t{-7},
                 0.1,
                 std::nan(""),
                 inf,
                 -inf,
                 -0.0,
                 4.9e-324,
                 std::string("a \"quoted\"\nline, with comma"),
                 Cell{}};
  out.rows = {{std::string("sr"), 1.0 / 3.0}, {std::string("fitc"), Cell{}}};
  out.curves = {{0.5, 0.25}};
  out.timings = {1.2345678901234567};
  out.timing_rows = {{std::string("nearest"), 8.3e-3}};
  out.row_status = {{"ok", ""}, {"no_data", "no observed cell"}};
  out.status = "no_convergence";
  out.error = "stopped at the iteration limit";
  out.artifacts = {{"example/map.csv", "x,y\n1,2\n"},
                   {"meshes/a.ply", std::string("ply\n\0\xff\x80\x01", 8)}};
  const TrialOutput back = detail::trial_from_json(detail::trial_to_json(out), "t.json");
  EXPECT_TRUE(same_rows({back.results}, {out.results}));
  EXPECT_TRUE(same_rows(back.rows, out.rows));
  EXPECT_TRUE(same_rows(back.curves, out.curves));
  EXPECT_TRUE(same_rows({back.timings}, {out.timings}));
  EXPECT_TRUE(same_rows(back.timing_rows, out.timing_rows));
  EXPECT_EQ(back.status, out.status);
  EXPECT_EQ(back.error, out.error);
  EXPECT_EQ(back.artifacts, out.artifacts);
  EXPECT_EQ(back.row_status, out.row_status);
}

TEST(Checkpoint, AGarbledFileNamesItself) {
  for (const std::string text : {"", "{", "{\"status\": 3}", "[1, 2]"}) {
    try {
      detail::trial_from_json(text, "/runs/.x.trials/trial-000004.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const DataError& e) {
      EXPECT_EQ(
          std::string(e.what()).rfind("/runs/.x.trials/trial-000004.json: not a saved trial", 0),
          0u)
          << e.what();
    }
  }
}

// Trial i yields i^2 and counts the calls; trials at or after `fail_from` throw (a machine
// failure, e.g. memory), trial 4 reports an algorithm outcome.
class CountingPlan final : public StudyPlan {
 public:
  explicit CountingPlan(std::size_t fail_from) : fail_from_(fail_from) {}
  std::size_t num_trials() const override { return 6; }
  std::vector<std::string> key_columns() const override { return {"scene"}; }
  std::vector<Cell> trial_key(std::size_t i) const override {
    return {static_cast<std::int64_t>(i)};
  }
  std::vector<std::string> result_columns() const override { return {"value"}; }
  std::vector<std::string> timing_columns() const override { return {"seconds"}; }
  TrialOutput run_trial(std::size_t i) const override {
    ++calls;
    if (i >= fail_from_) throw std::runtime_error("out of memory");
    TrialOutput out;
    out.results = {static_cast<double>(i * i) / 7.0};
    out.timings = {0.001 * static_cast<double>(i)};
    if (i == 4) out.status = "no_convergence", out.error = "iteration limit";
    return out;
  }
  mutable std::atomic<int> calls{0};

 private:
  std::size_t fail_from_;
};

TEST(Checkpoint, AResumedRunEqualsAnUninterruptedOne) {
  const fs::path dir = fresh_dir("checkpoint_resume") / ".run.trials";
  const CountingPlan whole(99);
  const TrialTables reference = run_trials(whole, 2, true, "ref", nullptr);

  const CountingPlan interrupted(3);  // trials 3, 4, 5 fail: not kept
  {
    const CheckpointStore store(dir, "identity", false, false);
    run_trials(interrupted, 2, true, "first", nullptr, nullptr, &store);
  }
  const CountingPlan rest(99);
  const CheckpointStore store(dir, "identity", true, false);
  EXPECT_EQ(store.found(), 3u);
  std::vector<std::string> lines;
  const TrialTables resumed = run_trials(
      rest, 2, true, "again", [&](const std::string& l) { lines.push_back(l); }, nullptr, &store);
  EXPECT_EQ(rest.calls, 3);  // only the three that had failed
  EXPECT_EQ(resumed.trials.to_csv(), reference.trials.to_csv());
  EXPECT_EQ(resumed.timings.to_csv(), reference.timings.to_csv());
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "resumed: 3 of 6 trials taken from the interrupted run");
  EXPECT_EQ(lines.back(), "5 of 6 trials ok");  // the saved no_convergence trial still counts
}

// A trial that threw or was stopped by a limit is retried by a resumed run: not kept.
TEST(Checkpoint, ErrorsAndLimitStopsAreNotKept) {
  const fs::path dir = fresh_dir("checkpoint_statuses") / ".run.trials";
  const CheckpointStore store(dir, "config", false, false);
  const std::vector<std::string> statuses{"error", "timeout", "memory_limit", "no_table"};
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    TrialOutput out;
    out.status = statuses[i];
    store.save(i, out);
  }
  EXPECT_FALSE(store.load(0).has_value());
  EXPECT_FALSE(store.load(1).has_value());
  EXPECT_FALSE(store.load(2).has_value());
  ASSERT_TRUE(store.load(3).has_value());  // an algorithm outcome is a result
  EXPECT_EQ(store.load(3)->status, "no_table");
}

TEST(Checkpoint, RefusesAnotherRunsTrialsAndKeepsThemWithoutResume) {
  const fs::path dir = fresh_dir("checkpoint_identity") / ".run.trials";
  {
    const CheckpointStore store(dir, "config A", false, false);
    TrialOutput out;
    out.results = {1.0};
    store.save(0, out);
  }
  try {
    const CheckpointStore other(dir, "config B", true, false);
    ADD_FAILURE() << "resumed another config's trials";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "identity.txt").string() +
                  ": the interrupted run had another study or config than this one; rerun "
                  "without --resume (and with --force) to start over");
  }
  try {
    const CheckpointStore fresh(dir, "config A", false, false);
    ADD_FAILURE() << "dropped finished trials without --force";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.string() +
                  ": an interrupted run left 1 finished trial(s) here; pass --resume "
                  "to continue it or --force to start over");
  }
  EXPECT_TRUE(fs::exists(dir / "trial-000000.json"));
  const CheckpointStore forced(dir, "config B", false, true);
  EXPECT_FALSE(forced.load(0).has_value());
}

// The command itself: kill a run after a few trials, resume it, get the uninterrupted tables.
TEST(Checkpoint, AKilledRunResumesFromTheCommandLine) {
  const fs::path dir = fresh_dir("checkpoint_cli");
  const fs::path cfg = dir / "resume.yaml";
  write_text(cfg,
             "study: occupancy-kernels\nseed: 5\nscenes: 6\nscene:\n  cols: 40\n  rows: 40\n"
             "  objects: 6\ngp:\n  kernels: [SE, SEARD, Mat3]\n  free_samples: [100, 200]\n"
             "  max_occupied_samples: 100\n  max_iterations: 30\n");
  const CliResult ref = run_tabletop(
      {"run", cfg.string(), "--out", (dir / "ref").string(), "-q", "--name", "r"}, dir / "io0");
  ASSERT_EQ(ref.status, 0) << ref.err;
  const fs::path ref_dir = dir / "ref" / "occupancy-kernels" / "r";
  EXPECT_FALSE(fs::exists(dir / "ref" / "occupancy-kernels" / ".r.trials"));  // removed at commit

  const fs::path out = dir / "out";
  const fs::path store = out / "occupancy-kernels" / ".r.trials";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(TABLETOP_BINARY, TABLETOP_BINARY, "run", cfg.c_str(), "--out", out.c_str(), "-q",
          "--name", "r", static_cast<char*>(nullptr));
    _exit(127);
  }
  auto finished = [&] {
    std::size_t n = 0;
    if (fs::exists(store))
      for (const auto& e : fs::directory_iterator(store)) n += e.path().extension() == ".json";
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (finished() < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGKILL);
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  ASSERT_TRUE(WIFSIGNALED(wstatus)) << "the run ended before it could be interrupted";
  const std::size_t kept = finished();
  ASSERT_GE(kept, 3u);
  ASSERT_FALSE(fs::exists(out / "occupancy-kernels" / "r"));

  const CliResult again =
      run_tabletop({"run", cfg.string(), "--out", out.string(), "--name", "r"}, dir / "io1");
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("pass --resume to continue it"), std::string::npos) << again.err;

  const CliResult resumed = run_tabletop(
      {"run", cfg.string(), "--out", out.string(), "--name", "r", "--resume"}, dir / "io2");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resumed: " + std::to_string(kept) + " of 36 trials"),
            std::string::npos)
      << resumed.err;
  const fs::path run_dir = out / "occupancy-kernels" / "r";
  EXPECT_EQ(slurp(run_dir / "trials.csv"), slurp(ref_dir / "trials.csv"));
  EXPECT_EQ(slurp(run_dir / "curves.csv"), slurp(ref_dir / "curves.csv"));
  EXPECT_NE(slurp(run_dir / "manifest.json").find("\"resumed\""), std::string::npos);
  EXPECT_FALSE(fs::exists(store));
}

}  // namespace
}  // namespace tabletop::harness
