#pragma once
// Runs the `tabletop` binary as a user would, for the CLI and study tests.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tabletop::testing {

struct CliResult {
  int status = -1;
  std::string out, err;
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs TABLETOP_BINARY with `args`; captures stdout, stderr and the exit status.
/// `env` (optional) holds NAME=value settings for the child's environment.
inline CliResult run_tabletop(const std::vector<std::string>& args,
                              const std::filesystem::path& scratch,
                              const std::vector<std::string>& env = {}) {
  std::filesystem::create_directories(scratch);
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  std::string cmd;
  if (!env.empty()) cmd = "env ";
  for (const auto& e : env) cmd += shell_quote(e) + " ";
  cmd += shell_quote(TABLETOP_BINARY);
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "literal" + std::string&&.
  for (const auto& a : args) cmd.append(" ").append(shell_quote(a));
  cmd.append(" >").append(shell_quote(out.string()));
  cmd.append(" 2>").append(shell_quote(err.string())).append(" </dev/null");
  const int rc = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("tabletop_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// fresh_dir named after `prefix` and the running test: one folder per test, since ctest runs
/// the tests of one fixture in parallel processes.
inline std::filesystem::path per_test_dir(const std::string& prefix) {
  return fresh_dir(prefix + "_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
}

/// The environment of a run whose figures are not drawn (the plot script points at nothing):
/// for tests that check tables, not figures.
inline std::vector<std::string> without_figures(const std::filesystem::path& root) {
  return {"TABLETOP_PLOT_SCRIPT=" + (root / "no-plot.py").string()};
}

/// A CSV read naively (split at every comma; no quoted fields): for the tests' own checks of
/// tables whose cells hold no commas.
struct PlainCsv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::size_t column(const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return c;
    throw std::out_of_range("no column " + name);
  }
};
inline PlainCsv read_plain_csv(const std::filesystem::path& file) {
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  };
  std::istringstream in(slurp(file));
  PlainCsv csv;
  std::string line;
  std::getline(in, line);
  csv.header = split(line);
  while (std::getline(in, line)) {
    csv.rows.push_back(split(line));
    csv.rows.back().resize(csv.header.size());
  }
  return csv;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// Runs experiments/<study>/ci.yaml with `jobs` once per test process (later calls reuse the
/// run) and returns its run directory; the run must succeed and print only that directory.
inline std::filesystem::path run_ci_config(const std::string& study, int jobs) {
  const std::filesystem::path root = std::filesystem::path(::testing::TempDir()) /
                                     ("tabletop_" + study + "_ci_" + std::to_string(::getpid()));
  const std::filesystem::path out = root / ("jobs" + std::to_string(jobs));
  const std::filesystem::path dir = out / study / "ci";
  // A folder left by an earlier process of the same pid (pids wrap; /tmp keeps them) is not
  // this build's run: the first call of this process starts afresh.
  static std::set<std::string> made;
  if (made.insert(out.string()).second) std::filesystem::remove_all(out);
  if (!std::filesystem::exists(dir / "trials.csv")) {
    const std::filesystem::path config =
        std::filesystem::path(TABLETOP_SOURCE_DIR) / "experiments" / study / "ci.yaml";
    const CliResult r = run_tabletop(
        {"run", config.string(), "--out", out.string(), "--jobs", std::to_string(jobs), "-q"},
        root / ("io" + std::to_string(jobs)));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, dir.string() + "\n");  // e.g. PCL's Poisson prints to stdout: not through here
  }
  return dir;
}

}  // namespace tabletop::testing
