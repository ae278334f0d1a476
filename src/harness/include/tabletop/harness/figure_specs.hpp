#pragma once
// Figure specifications for scripts/plot.py that several studies draw alike.
#include <string>
#include <utility>
#include <vector>

namespace tabletop::harness {

/// A `curves` figure over a long summary table (as written by summarise_long: columns `mean`,
/// `ci95_low`, `ci95_high`): one line with its 95% band per value of `series` over `x`, one panel
/// per value of `facet`, from the rows whose `metric` column is `metric` and that pass `filter`
/// (column -> allowed values).
struct CurvesFigure {
  std::string table;  // relative to the run directory, e.g. "tables/over_steps.csv"
  std::string x = "step", series, facet, metric;
  std::string title, xlabel, ylabel;
  std::vector<std::pair<std::string, std::vector<std::string>>> filter;
};
/// The figure's JSON specification.
std::string curves_figure(const CurvesFigure& f);

}  // namespace tabletop::harness
