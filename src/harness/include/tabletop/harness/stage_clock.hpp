#pragma once
// Wall time of a trial's stages: `lap("render")` records the time since the previous lap (or the
// clock's start) as a timing row {stage, seconds, extra...} of the trial's output; and the
// per-stage summary table the reports share.
#include <chrono>
#include <string>
#include <vector>

#include "tabletop/core/interrupt.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::harness {

using Clock = std::chrono::steady_clock;

/// Wall time since `t` [s].
inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class StageClock {
 public:
  explicit StageClock(TrialOutput& out) : out_(out), t_(Clock::now()) {}
  /// Appends {stage, seconds since the last lap, extra...} to the output's timing rows; a
  /// recorded SIGINT or SIGTERM stops the trial here (throws Interrupted).
  void lap(const std::string& stage, std::vector<Cell> extra = {}) {
    check_interrupt();
    std::vector<Cell> row{stage, seconds_since(t_)};
    row.insert(row.end(), extra.begin(), extra.end());
    out_.timing_rows.push_back(std::move(row));
    t_ = Clock::now();
  }

 private:
  TrialOutput& out_;
  Clock::time_point t_;
};

/// Wall time per stage: n, mean, median and max of `seconds` over the timing rows of each
/// distinct `stage` (for plans whose timing columns start with {"stage", "seconds"}).
Table stage_timing_table(const Table& timings);

}  // namespace tabletop::harness
