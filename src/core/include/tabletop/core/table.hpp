#pragma once
// Tidy tables: named, typed columns; a missing value is an empty cell (never -1 or NaN).
// CSV numbers use the shortest representation that round-trips, so files are byte-stable.
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace tabletop {

using Cell = std::variant<std::monostate, std::int64_t, double, std::string>;

/// A double that is NaN or infinite becomes a missing cell.
Cell number_cell(double v);
std::string format_cell(const Cell& cell);
/// A number as a label or a file-name part: the stream's default text ("45", "0.02", "-2.5").
std::string number_label(double v);

/// A row under construction for a table whose columns are fixed in one place (a study plan's
/// result columns), set by column name: nothing is matched by position. An unknown column is a
/// std::logic_error (a bug); a cell not set stays missing.
class Row {
 public:
  explicit Row(std::shared_ptr<const std::vector<std::string>> columns);
  explicit Row(std::vector<std::string> columns);

  Cell& operator[](const std::string& column);
  const std::vector<std::string>& columns() const { return *columns_; }
  const std::vector<Cell>& cells() const { return cells_; }

 private:
  std::shared_ptr<const std::vector<std::string>> columns_;
  std::vector<Cell> cells_;
};

class Table {
 public:
  Table() = default;
  explicit Table(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<Cell>>& rows() const { return rows_; }
  std::size_t size() const { return rows_.size(); }
  bool has_column(const std::string& name) const;
  std::size_t column(const std::string& name) const;  // throws DataError when absent

  void add_row(std::vector<Cell> row);
  /// Adds a Row built for exactly this table's columns.
  void add_row(const Row& row);
  /// Adds a row from (column, value) pairs; unnamed columns stay missing.
  void add(std::initializer_list<std::pair<std::string, Cell>> cells);

  /// Typed access; nullopt for a missing cell. Strings that hold numbers are not converted.
  std::optional<double> number(std::size_t row, const std::string& col) const;
  std::string text(std::size_t row, const std::string& col) const;

  std::string to_csv() const;
  /// Markdown with numbers rounded to `digits` significant digits (for reading, not for data).
  std::string to_markdown(int digits = 4) const;
  /// Parses CSV written by to_csv (or by hand): integers, numbers, strings, empty = missing.
  static Table from_csv(const std::string& text, const std::string& source_name);

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace tabletop
