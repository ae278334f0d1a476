#include "tabletop/harness/external_files.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/run_dir.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness {

std::string unit_id(const std::vector<std::pair<std::string, Cell>>& key) {
  std::string id;
  for (const auto& [name, value] : key) {
    std::string v;
    for (char c : format_cell(value))
      v +=
          std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
    id += (id.empty() ? "" : "+") + name + "=" + v;
  }
  return id;
}

std::string csv_columns(const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& columns) {
  std::string out;
  for (std::size_t c = 0; c < names.size(); ++c) out += (c ? "," : "") + names[c];
  out += "\n";
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  char buf[40];
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::snprintf(buf, sizeof buf, "%.17g", columns[c][r]);
      if (c) out += ",";
      out += buf;
    }
    out += "\n";
  }
  return out;
}

std::vector<double> read_prediction_column(const fs::path& file, const std::string& column,
                                           std::size_t rows, double low, double high) {
  if (!fs::is_regular_file(file)) throw DataError(file.string() + ": missing");
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != column)
    throw DataError(file.string() + ": line 1: the header is '" + line.substr(0, 60) +
                    "', expected '" + column + "'");
  std::vector<double> values;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    char* end = nullptr;
    const double v = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || *end != '\0')
      throw DataError(file.string() + ": line " + std::to_string(n) + ": '" + line.substr(0, 40) +
                      "' is not a number");
    if (!std::isfinite(v))
      throw DataError(file.string() + ": line " + std::to_string(n) + ": " + line +
                      " is not finite");
    if (v < low || v > high) {
      char range[64];
      std::snprintf(range, sizeof range, "[%g, %g]", low, high);
      throw DataError(file.string() + ": line " + std::to_string(n) + ": " + line + " is outside " +
                      range);
    }
    values.push_back(v);
  }
  if (values.size() != rows)
    throw DataError(file.string() + ": " + std::to_string(values.size()) + " values, expected " +
                    std::to_string(rows) + " (one per query row)");
  return values;
}

}  // namespace tabletop::harness
