#pragma once
// What run_config and report_run share (internal to the harness): the run log, and the tables,
// figures and report.md derived from a run's trial tables.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <string>

#include "tabletop/core/params.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::harness::detail {

/// Run log: timestamped lines, echoed to stderr unless quiet, saved as log.txt.
class RunLog {
 public:
  explicit RunLog(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()) {}
  void line(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "[%8.2fs] ", seconds());
    text_ += stamp + text + "\n";
    if (!quiet_) std::cerr << "tabletop: " << text << "\n";
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  const std::string& text() const { return text_; }

 private:
  bool quiet_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::string text_;
};

/// The text on one line (newlines become spaces): for error cells and log lines.
std::string one_line(std::string s);

using Writer = std::function<void(const std::string&, const std::string&)>;

/// The plot.py that draws a run's figures: $TABLETOP_PLOT_SCRIPT, else the one beside the
/// binary (resources()).
std::filesystem::path plot_script();

/// Draws the figures of `dir`/figures.json with scripts/plot.py; returns "" on success, else
/// why not (no matplotlib, no plot.py, plot.py's error).
std::string make_figures(const std::filesystem::path& dir, RunLog& log);

/// Tables, figures and report.md from the trial tables, each written through `write`; `dir` is
/// where scripts/plot.py draws. Returns the headline table (Aggregation::headline) for the end of
/// the run: its name, caption and at most 12 rows as Markdown; empty when the study has no table.
std::string write_report(const Study& study, const Params& params, const TrialTables& tables,
                         const std::filesystem::path& dir, const Writer& write, RunLog& log,
                         const std::string& run_title);

}  // namespace tabletop::harness::detail
