#pragma once
// The plain files outside methods read and write (`tabletop export` / `tabletop score`): unit
// names, CSV columns written exactly (%.17g: strtod reads back the same double), and the checked
// reading of a prediction column (every problem a DataError naming the file and the line).
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "tabletop/core/table.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::harness {

/// ConfigError "--method NAME: <what> has that name" when the outside method (if any) is named
/// like one of the study's own, `builtin`.
void refuse_builtin_name(const std::optional<ExternalMethod>& method,
                         const std::vector<std::string>& builtin, const std::string& what);
/// ConfigError "--predictions-of METHOD: not <what>" unless `method` is one of `names`.
void require_method(const std::string& method, const std::vector<std::string>& names,
                    const std::string& what);

/// A unit's folder name from its key: "scene=3+camera_height_m=0.6".
std::string unit_id(const std::vector<std::pair<std::string, Cell>>& key);

/// A CSV with a header line and one row per index of the (equally long) columns, each value
/// written with %.17g (integral columns too: they read back as numbers).
std::string csv_columns(const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& columns);

/// One column of a prediction file: its name, the range its values must lie in, and whether a
/// file may leave it out (then only after every required column, and all optional ones
/// together).
struct PredictionColumn {
  std::string name;
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool optional = false;
};

/// Reads `file`: a CSV whose header is the required columns, or all the columns, in order, with
/// `rows` rows of finite numbers each within its column's range; DataError naming the file (and
/// the line) otherwise ("N rows, expected M (one per <one_per>)"). Returns one vector per
/// column, empty for an optional column left out.
std::vector<std::vector<double>> read_prediction_table(const std::filesystem::path& file,
                                                       const std::vector<PredictionColumn>& columns,
                                                       std::size_t rows,
                                                       const std::string& one_per = "query row");

/// Reads `file`, a CSV whose header is exactly `column` and which has `rows` numeric rows, each
/// finite and within [low, high]; DataError naming the file (and the line) otherwise.
std::vector<double> read_prediction_column(const std::filesystem::path& file,
                                           const std::string& column, std::size_t rows,
                                           double low = -std::numeric_limits<double>::infinity(),
                                           double high = std::numeric_limits<double>::infinity());

}  // namespace tabletop::harness
