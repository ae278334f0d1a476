// Stopping runs: SIGINT and SIGTERM end a run cleanly (exit 130 / 143, one line saying how to
// resume, no staging directory, finished trials kept, worker processes gone), the resumed run
// equals an uninterrupted one; a run's workers die with it even on SIGKILL; a second run of the
// same name is refused while the first is alive; an edited saved trial is refused on --resume.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "../cli_util.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/interrupt.hpp"
#include "tabletop/core/run_dir.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

// The occupancy config of the checkpoint tests: 36 trials on threads, a few seconds.
const char* kThreads =
    "study: occupancy-kernels\nseed: 5\nscenes: 6\nscene:\n  cols: 40\n  rows: 40\n"
    "  objects: 6\ngp:\n  kernels: [SE, SEARD, Mat3]\n  free_samples: [100, 200]\n"
    "  max_occupied_samples: 100\n  max_iterations: 30\n";

// `tabletop run cfg --out out --name r [extra]` in the background, stderr to `err`.
pid_t start_run(const fs::path& cfg, const fs::path& out, const fs::path& err,
                const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{TABLETOP_BINARY, "run",    cfg.string(), "--out",
                                out.string(),    "--name", "r",          "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(TABLETOP_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

std::size_t saved_trials(const fs::path& store) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(store, ec)) n += e.path().extension() == ".json";
  return n;
}

bool wait_until(const std::function<bool()>& done, int seconds = 120) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (!done())
    if (std::chrono::steady_clock::now() > deadline)
      return false;
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return true;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Processes whose command line mentions `needle` (the run and its workers).
int processes_with(const std::string& needle) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    std::ifstream in(e.path() / "cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmd.find(needle) != std::string::npos && cmd.find("tabletop") != std::string::npos) {
      // A zombie (exited, not yet reaped) has an empty command line: counted out above.
      ++n;
    }
  }
  return n;
}

// A fresh folder with the threaded config, and where its run `r` keeps its trials.
struct ThreadRun {
  fs::path dir, cfg, out, store;
};

ThreadRun thread_run(const std::string& name) {
  ThreadRun t;
  t.dir = fresh_dir(name);
  t.cfg = t.dir / "c.yaml";
  write_text(t.cfg, kThreads);
  t.out = t.dir / "out";
  t.store = t.out / "occupancy-kernels/.r.trials";
  return t;
}

bool has_staging(const fs::path& study_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(study_dir, ec))
    if (e.path().filename().string().find(".staging-") != std::string::npos) return true;
  return false;
}

TEST(Interrupt, SigintStopsAThreadRunThatResumesToTheUninterruptedTables) {
  const auto [dir, cfg, out, store] = thread_run("interrupt_threads");
  const CliResult ref = run_tabletop(
      {"run", cfg.string(), "--out", (dir / "ref").string(), "-q", "--name", "r"}, dir / "io0");
  ASSERT_EQ(ref.status, 0) << ref.err;
  const pid_t pid = start_run(cfg, out, dir / "err.txt");
  ASSERT_TRUE(wait_until([&] { return saved_trials(store) >= 3; }));
  kill(pid, SIGINT);
  const int rc = wait_exit(pid);
  const std::string err = slurp(dir / "err.txt");
  ASSERT_EQ(rc, 130) << err;
  const std::size_t kept = saved_trials(store);
  EXPECT_NE(err.find("tabletop: interrupted by SIGINT: " + std::to_string(kept) +
                     " of 36 trials finished and kept; continue with: "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find(" --resume\n"), std::string::npos) << err;
  EXPECT_FALSE(has_staging(out / "occupancy-kernels"));
  EXPECT_FALSE(fs::exists(out / "occupancy-kernels/r"));
  EXPECT_FALSE(fs::exists(out / "occupancy-kernels/.r.lock"));
  const CliResult resumed = run_tabletop(
      {"run", cfg.string(), "--out", out.string(), "-q", "--name", "r", "--resume"}, dir / "io1");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(slurp(out / "occupancy-kernels/r/trials.csv"),
            slurp(dir / "ref/occupancy-kernels/r/trials.csv"));
}

TEST(Interrupt, SigtermStopsAWorkerProcessRunAndItsWorkers) {
  const fs::path dir = fresh_dir("interrupt_workers");
  const fs::path cfg = fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-completion/ci.yaml";
  const fs::path out = dir / "out", store = out / "shape-completion/.r.trials";
  const pid_t pid = start_run(cfg, out, dir / "err.txt", {"--jobs", "2"});
  ASSERT_TRUE(wait_until([&] { return saved_trials(store) >= 1; }));
  kill(pid, SIGTERM);  // the run only, as a batch system does: it ends its workers itself
  const int rc = wait_exit(pid);
  const std::string err = slurp(dir / "err.txt");
  ASSERT_EQ(rc, 143) << err;
  EXPECT_NE(err.find("tabletop: interrupted by SIGTERM: "), std::string::npos) << err;
  EXPECT_FALSE(has_staging(out / "shape-completion"));
  EXPECT_TRUE(wait_until([&] { return processes_with(out.string()) == 0; }, 10))
      << "worker processes outlived the run";
  EXPECT_GE(saved_trials(store), 1u);
}

TEST(Interrupt, AKilledRunTakesItsWorkersAndTheNextRunRemovesItsStaging) {
  const fs::path dir = fresh_dir("interrupt_kill");
  const fs::path cfg = fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-completion/ci.yaml";
  const fs::path out = dir / "out", study = out / "shape-completion";
  const pid_t pid = start_run(cfg, out, dir / "err.txt", {"--jobs", "2"});
  ASSERT_TRUE(wait_until([&] { return saved_trials(study / ".r.trials") >= 1; }));
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), -SIGKILL);
  EXPECT_TRUE(wait_until([&] { return processes_with(out.string()) == 0; }, 10))
      << "orphaned worker processes";
  EXPECT_TRUE(has_staging(study));  // SIGKILL leaves it ...
  const CliResult other =
      run_tabletop({"run", cfg.string(), "--out", out.string(), "-q", "--name", "other", "--set",
                    "objects=[can]", "--set", "orientations_deg=[0]"},
                   dir / "io");
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_FALSE(has_staging(study));  // ... and the next run in the same place removes it
}

TEST(Interrupt, ASecondRunOfTheSameNameIsRefusedWhileTheFirstRuns) {
  const auto [dir, cfg, out, store] = thread_run("interrupt_lock");
  const pid_t pid = start_run(cfg, out, dir / "err.txt");
  ASSERT_TRUE(wait_until([&] { return saved_trials(store) >= 1; }));
  // Even with --force (which would discard an interrupted run's trials).
  const CliResult second = run_tabletop(
      {"run", cfg.string(), "--out", out.string(), "-q", "--name", "r", "--force"}, dir / "io");
  EXPECT_EQ(second.status, 2);
  EXPECT_EQ(second.err, "tabletop: error: " + (out / "occupancy-kernels/r").string() +
                            ": another run of this name is in progress (pid " +
                            std::to_string(pid) +
                            "); wait for it to end or choose another --name\n");
  EXPECT_GE(saved_trials(store), 1u);  // the live run's trials are untouched
  EXPECT_EQ(wait_exit(pid), 0);
  EXPECT_TRUE(fs::exists(out / "occupancy-kernels/r/trials.csv"));
}

TEST(Interrupt, AnEditedSavedTrialIsRefusedOnResume) {
  const auto [dir, cfg, out, store] = thread_run("interrupt_checksum");
  const pid_t pid = start_run(cfg, out, dir / "err.txt");
  ASSERT_TRUE(wait_until([&] { return fs::exists(store / "trial-000000.json"); }));
  kill(pid, SIGINT);
  ASSERT_EQ(wait_exit(pid), 130) << slurp(dir / "err.txt");
  // Change one digit of the saved trial's JSON: still a valid trial, but not the one saved.
  const fs::path trial = store / "trial-000000.json";
  std::string text = slurp(trial);
  const auto at = text.find_first_of("0123456789", text.find('\n') + 1);
  ASSERT_NE(at, std::string::npos);
  text[at] = text[at] == '1' ? '2' : '1';
  write_text(trial, text);
  const CliResult resumed = run_tabletop(
      {"run", cfg.string(), "--out", out.string(), "-q", "--name", "r", "--resume"}, dir / "io");
  EXPECT_EQ(resumed.status, 2);
  EXPECT_EQ(resumed.err, "tabletop: error: " + trial.string() +
                             ": checksum mismatch (the saved trial was edited or damaged); "
                             "delete the file to rerun that trial\n");
  EXPECT_FALSE(fs::exists(out / "occupancy-kernels/r"));
}

TEST(InterruptScope, RecordsTheFirstSignalAndRestoresTheHandlers) {
  struct sigaction before {};
  sigaction(SIGTERM, nullptr, &before);
  {
    const InterruptScope scope;
    EXPECT_EQ(interrupt_signal(), 0);
    EXPECT_NO_THROW(check_interrupt());
    std::raise(SIGTERM);  // handled: the test process lives on
    EXPECT_EQ(interrupt_signal(), SIGTERM);
    try {
      check_interrupt();
      ADD_FAILURE() << "no Interrupted";
    } catch (const Interrupted& e) {
      EXPECT_EQ(e.signal(), SIGTERM);
      EXPECT_STREQ(e.what(), "interrupted by SIGTERM");
    }
    set_interrupt_for_testing(0);
  }
  struct sigaction after {};
  sigaction(SIGTERM, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
}

TEST(RunLock, IsExclusiveAndNamesItsHolder) {
  const fs::path dir = fresh_dir("run_lock");
  const fs::path file = dir / ".r.lock";
  {
    const RunLock a(file, "/runs/r");
    try {
      const RunLock b(file, "/runs/r");
      ADD_FAILURE() << "two holders";
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()), "/runs/r: another run of this name is in progress (pid " +
                                           std::to_string(::getpid()) +
                                           "); wait for it to end or choose another --name");
    }
  }
  EXPECT_FALSE(fs::exists(file));  // released and removed
  const RunLock again(file, "/runs/r");
}

TEST(RunDirectory, RemovesOnlyTheStagingOfDeadProcesses) {
  const fs::path dir = fresh_dir("stale_staging");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a pid that is gone
  const std::string dead = std::to_string(child), alive = std::to_string(::getppid());
  for (const auto& name : {".a.staging-" + dead, ".a.old-" + dead, ".b.staging-" + alive,
                           ".c.staging-x" + dead, "d.staging-" + dead})
    fs::create_directories(dir / name / "tables");
  EXPECT_EQ(remove_stale_staging(dir), 2u);
  EXPECT_FALSE(fs::exists(dir / (".a.staging-" + dead)));
  EXPECT_FALSE(fs::exists(dir / (".a.old-" + dead)));
  EXPECT_TRUE(fs::exists(dir / (".b.staging-" + alive)));  // its process lives
  EXPECT_TRUE(fs::exists(dir / (".c.staging-x" + dead)));  // not a pid
  EXPECT_TRUE(fs::exists(dir / ("d.staging-" + dead)));    // not hidden: not ours
}

}  // namespace
}  // namespace tabletop::testing
