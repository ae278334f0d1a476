#pragma once
// Queries on tidy tables, what every study's aggregation is made of: select rows, group them by
// key columns, summarise each group into named columns (mean, std, 95% interval, median, counts,
// or any function of the group's rows), and pivot a column's values into columns. Groups come in
// the order nested loops over each key column's distinct values would visit them, so a table
// reads like its report.
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tabletop/core/stats.hpp"
#include "tabletop/core/table.hpp"

namespace tabletop {

/// Which rows of a table a query uses.
struct Where {
  /// Every (column, text) pair must equal the cell's text.
  std::vector<std::pair<std::string, std::string>> equal;
  /// These cells must hold a value.
  std::vector<std::string> present;
  /// Only rows whose `status` is "ok" (when the table has a status column).
  bool ok_only = true;
  /// A further test (optional).
  std::function<bool(const Table&, std::size_t)> test;

  bool matches(const Table& t, std::size_t row) const;
  /// Every row, failed trials included.
  static Where all() {
    Where w;
    w.ok_only = false;
    return w;
  }
};

/// The distinct cells (texts) of a column in order of first appearance; none without the column.
std::vector<Cell> distinct_cells(const Table& t, const std::string& col);
std::vector<std::string> distinct_values(const Table& t, const std::string& col);

std::vector<std::size_t> rows_where(const Table& t, const Where& where);
/// The numbers of `col` in the matching rows, or in `rows`; missing cells are skipped.
std::vector<double> values(const Table& t, const std::string& col, const Where& where = {});
std::vector<double> values(const Table& t, const std::string& col,
                           const std::vector<std::size_t>& rows);

struct Group {
  std::vector<Cell> key;          // the key columns' cells (as first seen in the table)
  std::vector<std::size_t> rows;  // the group's matching rows, in table order
};

enum class GroupOrder {
  kNested,          // nested loops over each column's distinct values (the product)
  kFirstAppearance  // the order in which each combination first appears
};

struct GroupOptions {
  GroupOrder order = GroupOrder::kNested;
  /// kNested: also the combinations without a matching row.
  bool keep_empty = false;
  /// kNested: a column's values in this order instead of the table's (values not listed are
  /// left out).
  std::map<std::string, std::vector<std::string>> levels;
};

/// The rows matching `where`, grouped by the texts of the `by` columns. The distinct values of
/// each column are taken from the whole table (failed rows too), so an empty group can be kept.
std::vector<Group> group_by(const Table& t, const std::vector<std::string>& by,
                            const Where& where = {}, const GroupOptions& options = {});

enum class Stat { kN, kMean, kStd, kCi95Low, kCi95High, kMedian, kMin, kMax };
/// A statistic of a summary as a cell (missing when undefined: no values, or n < 2 for std and
/// the interval).
Cell stat_cell(const Summary& s, Stat stat);
/// n, mean, std, ci95_low, ci95_high, median: the cells of a summary table's statistics columns
/// (`summary_columns` appends their names to the key columns).
std::vector<Cell> summary_cells(const Summary& s);
std::vector<std::string> summary_columns(std::vector<std::string> keys);
/// "0.912 ± 0.013" with `decimals` decimals (std 0 for one value); empty for no values.
Cell mean_pm_std(const Summary& s, int decimals);

/// One output column of a summary: its cell from a group's rows.
struct Column {
  std::string name;
  std::function<Cell(const Table&, const std::vector<std::size_t>&)> value;
};
/// A statistic of `metric` over the group's rows that also match `within` (values times
/// `scale`, e.g. 1000 for m -> mm).
Column stat(std::string name, std::string metric, Stat s, double scale = 1.0,
            Where within = Where::all());
/// The number of the group's rows that match `within`.
Column count(std::string name, Where within = Where::all());
/// The group's first value of `metric` (a cell of a table with one row per group).
Column first(std::string name, std::string metric);
/// n, mean, std, ci95_low, ci95_high, median of `metric` (the summary tables' columns).
std::vector<Column> summary_stats(const std::string& metric, double scale = 1.0);

/// One row per group: the key columns, then `columns`.
Table summarise(const Table& t, const std::vector<std::string>& by,
                const std::vector<Column>& columns, const Where& where = {},
                const GroupOptions& options = {});

/// One row per group and metric: the key columns, `metric_column` (the metric's name), then
/// n, mean, std, ci95_low, ci95_high, median; a (group, metric) without values is left out.
/// The metrics in `proportions` (0/1 outcomes) get the Wilson interval (summarize).
Table summarise_long(const Table& t, const std::vector<std::string>& by,
                     const std::vector<std::string>& metrics, const Where& where = {},
                     const std::string& metric_column = "metric",
                     const std::vector<std::string>& proportions = {});

/// Rows: the groups of `by` (every distinct combination, empty ones too); columns: for every
/// combination of the distinct values of `across` and every cell column c, one column named
/// c.name + "_" + the values joined by "_" (just the values when c.name is empty), whose cell is
/// c.value of the rows of that row group and combination.
Table pivot(const Table& t, const std::vector<std::string>& by,
            const std::vector<std::string>& across, const std::vector<Column>& cells,
            const Where& where = {});

/// Rows of `a` and `b` paired by the text of `pair_col`: the values of `metric_a` in the rows
/// matching `where_a` and of `metric_b` in those matching `where_b`, in order of first
/// appearance of the pairing key in `a`; keys without a value on either side are left out.
void paired_values(const Table& t, const std::string& pair_col, const Where& where_a,
                   const std::string& metric_a, const Where& where_b, const std::string& metric_b,
                   std::vector<double>& a, std::vector<double>& b);

}  // namespace tabletop
