#pragma once
// Queries on trial tables shared by the studies' report code (internal).
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "tabletop/core/stats.hpp"
#include "tabletop/core/table.hpp"

namespace tabletop::studies::detail {

/// The distinct cell texts of a column in order of first appearance (none without the column).
inline std::vector<std::string> distinct_values(const Table& t, const std::string& col) {
  std::vector<std::string> out;
  if (!t.has_column(col)) return out;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string v = t.text(r, col);
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

/// Values of `metric` over the ok rows (status "ok", when there is a status column) matching
/// every (column, value) of `where`; empty cells are skipped.
inline std::vector<double> metric_values(
    const Table& t, const std::string& metric,
    const std::vector<std::pair<std::string, std::string>>& where) {
  std::vector<double> v;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.has_column("status") && t.text(r, "status") != "ok") continue;
    bool match = true;
    for (const auto& [col, value] : where) match = match && t.text(r, col) == value;
    if (!match) continue;
    if (auto x = t.number(r, metric)) v.push_back(*x);
  }
  return v;
}

/// Wall time per stage: n, mean, median and max of `seconds` over the timing rows of each
/// distinct `stage` (for plans whose timing columns are {"stage", "seconds"}).
inline Table stage_timing_table(const Table& timings) {
  Table out(std::vector<std::string>{"stage", "n", "mean_s", "median_s", "max_s"});
  for (const auto& st : distinct_values(timings, "stage")) {
    const Summary sm = summarize(metric_values(timings, "seconds", {{"stage", st}}));
    out.add_row({st, static_cast<std::int64_t>(sm.n), number_cell(sm.mean), number_cell(sm.median),
                 number_cell(sm.max)});
  }
  return out;
}

}  // namespace tabletop::studies::detail
