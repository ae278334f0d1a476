#pragma once
// A run's headline metric read back from its directory (internal to the harness): what
// `compare --summary` and `summarize` tabulate.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tabletop/core/stats.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::harness::detail {

/// A number for a summary table: 4 significant digits, "" when not finite.
std::string format_g4(double v);

/// The study a run directory's manifest names; empty when it has none (e.g. a committed
/// reference, which holds only tables/). DataError when the manifest is not JSON.
std::string study_of(const std::filesystem::path& dir);

/// One run's headline values: per method, per pair (what the method ran on), the metric of each
/// ok row; methods in order of first appearance.
struct HeadlineValues {
  std::vector<std::string> key_columns;
  std::vector<std::string> method_order;
  std::map<std::string, std::map<std::string, double>> by_method;  // method -> pair -> value
};

/// The study's headline metric under the run's config.resolved.yaml (DataError when missing).
std::optional<HeadlineMetric> run_headline(const Study& study, const std::filesystem::path& dir);

/// Reads `dir`/trials.csv; DataError when it is missing or lacks the metric's columns.
HeadlineValues headline_values(const std::filesystem::path& dir, const HeadlineMetric& h);

/// Mean and 95% interval of one method's headline values, as a study's own tables give them: the
/// Wilson interval when every value is 0 or 1 (a rate, e.g. icp-recognition's pose_ok), the
/// expanded percentile bootstrap otherwise.
Summary summarize_headline(const std::vector<double>& values);

}  // namespace tabletop::harness::detail
