#include "worker_processes.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <thread>

#include "checkpoint.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/interrupt.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/core/table.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness::detail {
namespace {

std::string trial_file(const fs::path& dir, std::size_t i, const char* suffix) {
  char name[48];
  std::snprintf(name, sizeof name, "trial-%06zu%s", i, suffix);
  return (dir / name).string();
}

// A scratch directory unique to this call, named with the run's pid; scratch directories of runs
// that are gone (killed before they could clean up) are removed first.
fs::path make_scratch() {
  const std::string prefix = "tabletop-workers-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const auto dash = name.find('-', prefix.size());
    const std::string digits = name.substr(prefix.size(), dash - prefix.size());
    if (dash == std::string::npos || digits.empty() ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid != getpid() && kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
  std::string tmpl =
      (fs::temp_directory_path() / (prefix + std::to_string(getpid()) + "-XXXXXX")).string();
  if (!mkdtemp(tmpl.data()))
    throw IoError(tmpl + ": cannot create the workers' scratch directory: " + std::strerror(errno));
  return tmpl;
}

[[noreturn]] void worker(const std::vector<std::size_t>& todo, std::atomic<std::size_t>* next,
                         const fs::path& scratch,
                         const std::function<TrialOutput(std::size_t)>& run_one,
                         const TrialStore* store, pid_t parent, const TrialLimits& limits) {
  // A worker ends with its run: on SIGINT / SIGTERM (the run's handlers are not inherited), and
  // when the run itself dies, even by SIGKILL (no orphans computing on).
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(1);  // the run died before the line above
  if (limits.memory_mb > 0) {         // what a trial may add to the program and data loaded so far
    std::size_t pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    const rlim_t cap = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) +
                       static_cast<rlim_t>(limits.memory_mb) * 1024 * 1024;
    const rlimit rl{cap, cap};
    setrlimit(RLIMIT_AS, &rl);
  }
  const int devnull = open("/dev/null", O_WRONLY);
  if (devnull >= 0) {
    std::fflush(stdout);
    dup2(devnull, STDOUT_FILENO);
    close(devnull);
  }
  try {
    for (std::size_t k = next->fetch_add(1); k < todo.size(); k = next->fetch_add(1)) {
      const std::size_t i = todo[k];
      write_file_atomic(trial_file(scratch, i, ".started"), std::to_string(getpid()));
      const TrialOutput out = run_one(i);
      if (store) store->save(i, out);
      write_file_atomic(trial_file(scratch, i, ".json"), trial_to_json(out));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tabletop: worker process: %s\n", e.what());
    std::fflush(stderr);
    _exit(3);
  }
  std::fflush(stderr);
  _exit(0);
}

// Kills the worker of every started, unfinished trial older than `timeout_s` (its .started file
// holds the worker's pid) and notes the trial.
void kill_overdue(const std::vector<std::size_t>& todo, const fs::path& scratch, double timeout_s,
                  std::set<std::size_t>& timed_out) {
  const auto now = fs::file_time_type::clock::now();
  for (const auto i : todo) {
    if (timed_out.count(i)) continue;
    const fs::path started = trial_file(scratch, i, ".started");
    std::error_code ec;
    const auto since = fs::last_write_time(started, ec);
    if (ec || fs::exists(trial_file(scratch, i, ".json"))) continue;
    if (std::chrono::duration<double>(now - since).count() <= timeout_s) continue;
    pid_t pid = 0;
    std::ifstream(started) >> pid;
    if (pid > 0 && kill(pid, SIGKILL) == 0) timed_out.insert(i);
  }
}

std::size_t count_results(const fs::path& scratch) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scratch, ec)) n += e.path().extension() == ".json";
  return n;
}

std::string describe_status(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "signal " + std::to_string(sig) + ", " + strsignal(sig);
  }
  return "exit status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

void run_in_worker_processes(const std::vector<std::size_t>& all, int jobs,
                             const std::function<TrialOutput(std::size_t)>& run_one,
                             std::vector<TrialOutput>& outputs, const TrialStore* store,
                             Progress& progress, const TrialLimits& limits) {
  if (all.empty()) return;
  std::set<std::size_t> timed_out;
  const fs::path scratch = make_scratch();
  void* shared = mmap(nullptr, sizeof(std::atomic<std::size_t>), PROT_READ | PROT_WRITE,
                      MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) {
    fs::remove_all(scratch);
    throw IoError(std::string("cannot map memory shared with the worker processes: ") +
                  std::strerror(errno));
  }
  auto* next = new (shared) std::atomic<std::size_t>(0);
  const pid_t parent = getpid();
  std::set<std::size_t> finished;
  std::vector<std::size_t> todo = all;
  std::string last_death;
  std::size_t reported = 0;
  // Rounds: a worker that dies takes its trial with it; trials no worker started yet get new
  // workers, until every trial has been started once.
  while (!todo.empty()) {
    next->store(0);
    const int workers =
        static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), todo.size()));
    std::set<pid_t> alive;
    for (int w = 0; w < workers; ++w) {
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = fork();
      if (pid < 0) {
        if (alive.empty()) {
          munmap(shared, sizeof(std::atomic<std::size_t>));
          fs::remove_all(scratch);
          throw IoError(std::string("cannot start a worker process: ") + std::strerror(errno));
        }
        break;
      }
      if (pid == 0) worker(todo, next, scratch, run_one, store, parent, limits);
      alive.insert(pid);
    }
    while (!alive.empty()) {
      if (const int sig = interrupt_signal()) {
        // Stop: end the workers (their running trials are lost, the saved ones kept), clean up.
        for (const pid_t w : alive) kill(w, SIGTERM);
        for (const pid_t w : alive) waitpid(w, nullptr, 0);
        munmap(shared, sizeof(std::atomic<std::size_t>));
        std::error_code ec;
        fs::remove_all(scratch, ec);
        check_interrupt();  // throws Interrupted for `sig`
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid > 0) {
        alive.erase(pid);
        if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) last_death = describe_status(status);
      } else if (pid < 0 && errno != EINTR) {
        break;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      const std::size_t done = count_results(scratch);
      if (done > reported) progress.advance(done - reported), reported = done;
      if (limits.timeout_s > 0) kill_overdue(todo, scratch, limits.timeout_s, timed_out);
    }
    std::vector<std::size_t> unstarted;
    for (const auto i : todo) {
      const fs::path result = trial_file(scratch, i, ".json");
      if (fs::exists(result)) {
        outputs[i] = trial_from_json(read_file(result), result.string());
        finished.insert(i);
      } else if (timed_out.count(i)) {
        outputs[i] = TrialOutput{};
        outputs[i].status = "timeout";
        outputs[i].error = "stopped after --trial-timeout " + number_label(limits.timeout_s) + " s";
        progress.advance(1);
      } else if (fs::exists(trial_file(scratch, i, ".started"))) {
        outputs[i] = TrialOutput{};
        outputs[i].status = "error";
        outputs[i].error = "the worker process running this trial died (" +
                           (last_death.empty() ? std::string("unknown cause") : last_death) + ")";
        progress.advance(1);
      } else {
        unstarted.push_back(i);
      }
    }
    if (unstarted.size() == todo.size()) {  // no progress at all: give up on them
      for (const auto i : unstarted) {
        outputs[i] = TrialOutput{};
        outputs[i].status = "error";
        outputs[i].error = "no worker process could run this trial (" + last_death + ")";
      }
      break;
    }
    todo = std::move(unstarted);
  }
  munmap(shared, sizeof(std::atomic<std::size_t>));
  std::error_code ec;
  fs::remove_all(scratch, ec);
}

}  // namespace tabletop::harness::detail
