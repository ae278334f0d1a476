#include "tabletop/core/table.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "tabletop/core/error.hpp"

namespace tabletop {
namespace {

std::string shortest(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

Cell parse_cell(const std::string& s) {
  if (s.empty()) return std::monostate{};
  std::int64_t i = 0;
  const char* end = s.data() + s.size();
  if (auto [p, ec] = std::from_chars(s.data(), end, i); ec == std::errc() && p == end) return i;
  double d = 0;
  if (auto [p, ec] = std::from_chars(s.data(), end, d);
      ec == std::errc() && p == end && std::isfinite(d))
    return d;  // "nan" and "inf" stay text: a missing value is an empty cell
  return s;
}

}  // namespace

Cell number_cell(double v) {
  if (!std::isfinite(v)) return std::monostate{};
  return v;
}

std::string number_label(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string format_cell(const Cell& cell) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          return "";
        else if constexpr (std::is_same_v<T, std::int64_t>)
          return std::to_string(x);
        else if constexpr (std::is_same_v<T, double>)
          return std::isfinite(x) ? shortest(x) : "";
        else
          return x;
      },
      cell);
}

Row::Row(std::shared_ptr<const std::vector<std::string>> columns)
    : columns_(std::move(columns)), cells_(columns_->size()) {}

Row::Row(std::vector<std::string> columns)
    : Row(std::make_shared<const std::vector<std::string>>(std::move(columns))) {}

Cell& Row::operator[](const std::string& column) {
  for (std::size_t i = 0; i < columns_->size(); ++i)
    if ((*columns_)[i] == column) return cells_[i];
  throw std::logic_error("row: no column '" + column + "'");
}

Table::Table(std::vector<std::string> columns) : columns_(std::move(columns)) {}

bool Table::has_column(const std::string& name) const {
  for (const auto& c : columns_)
    if (c == name) return true;
  return false;
}

std::size_t Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return i;
  throw DataError("table: no column '" + name + "'");
}

void Table::add_row(std::vector<Cell> row) {
  if (row.size() != columns_.size())
    throw std::logic_error("table row has " + std::to_string(row.size()) + " cells for " +
                           std::to_string(columns_.size()) + " columns");
  rows_.push_back(std::move(row));
}

void Table::add_row(const Row& row) {
  if (row.columns() != columns_) throw std::logic_error("table row built for other columns");
  rows_.push_back(row.cells());
}

void Table::add(std::initializer_list<std::pair<std::string, Cell>> cells) {
  std::vector<Cell> row(columns_.size());
  for (const auto& [name, value] : cells) row[column(name)] = value;
  rows_.push_back(std::move(row));
}

std::optional<double> Table::number(std::size_t row, const std::string& col) const {
  const Cell& c = rows_.at(row)[column(col)];
  if (auto* i = std::get_if<std::int64_t>(&c)) return static_cast<double>(*i);
  if (auto* d = std::get_if<double>(&c)) return *d;
  return std::nullopt;
}

std::string Table::text(std::size_t row, const std::string& col) const {
  return format_cell(rows_.at(row)[column(col)]);
}

std::string Table::to_csv() const {
  std::ostringstream out;
  for (std::size_t i = 0; i < columns_.size(); ++i)
    out << (i ? "," : "") << csv_escape(columns_[i]);
  out << "\n";
  for (const auto& row : rows_) {
    for (std::size_t i = 0; i < row.size(); ++i)
      out << (i ? "," : "") << csv_escape(format_cell(row[i]));
    if (row.size() == 1 && std::holds_alternative<std::monostate>(row[0]))
      out << "\"\"";  // not a blank line
    out << "\n";
  }
  return out.str();
}

std::string Table::to_markdown(int digits) const {
  std::ostringstream out;
  out << "|";
  for (const auto& c : columns_) out << " " << c << " |";
  out << "\n|";
  for (std::size_t i = 0; i < columns_.size(); ++i) out << "---|";
  out << "\n";
  for (const auto& row : rows_) {
    out << "|";
    for (const auto& cell : row) {
      std::string s;
      if (auto* d = std::get_if<double>(&cell)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*g", digits, *d);
        s = std::isfinite(*d) ? buf : "";
      } else {
        s = format_cell(cell);
      }
      for (auto& ch : s)
        if (ch == '|') ch = '/';
      out << " " << s << " |";
    }
    out << "\n";
  }
  return out.str();
}

Table Table::from_csv(const std::string& text, const std::string& source_name) {
  // RFC-4180 style: quoted fields may hold commas, quotes ("") and newlines.
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool in_quotes = false, field_started = false;
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        in_quotes = false;
      else
        field += c, line += c == '\n';
      continue;
    }
    if (c == '"' && field.empty())
      in_quotes = true, field_started = true;
    else if (c == ',')
      record.push_back(field), field.clear(), field_started = true;
    else if (c == '\r')
      continue;
    else if (c == '\n') {
      if (field_started || !field.empty() || !record.empty()) {
        record.push_back(field);
        records.push_back(record);
      }
      record.clear(), field.clear(), field_started = false, ++line;
    } else {
      field += c, field_started = true;
    }
  }
  if (in_quotes) throw DataError(source_name + ":" + std::to_string(line) + ": unterminated quote");
  if (field_started || !field.empty() || !record.empty())
    record.push_back(field), records.push_back(record);
  if (records.empty()) throw DataError(source_name + ": empty table (no header line)");
  Table table(records[0]);
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.columns_.size())
      throw DataError(source_name + ": record " + std::to_string(r + 1) + " has " +
                      std::to_string(records[r].size()) + " fields, the header has " +
                      std::to_string(table.columns_.size()));
    std::vector<Cell> row;
    for (const auto& f : records[r]) row.push_back(parse_cell(f));
    table.rows_.push_back(std::move(row));
  }
  return table;
}

}  // namespace tabletop
