#include "tabletop/harness/external_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/run_dir.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness {

void refuse_builtin_name(const std::optional<ExternalMethod>& method,
                         const std::vector<std::string>& builtin, const std::string& what) {
  if (method && std::find(builtin.begin(), builtin.end(), method->name) != builtin.end())
    throw ConfigError("--method " + method->name + ": " + what + " has that name");
}

void require_method(const std::string& method, const std::vector<std::string>& names,
                    const std::string& what) {
  if (std::find(names.begin(), names.end(), method) == names.end())
    throw ConfigError("--predictions-of " + method + ": not " + what);
}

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

std::vector<std::vector<double>> read_prediction_table(const fs::path& file,
                                                       const std::vector<PredictionColumn>& columns,
                                                       std::size_t rows,
                                                       const std::string& one_per) {
  if (!fs::is_regular_file(file)) throw DataError(file.string() + ": missing");
  std::string required, all;
  std::size_t n_required = 0;
  for (const PredictionColumn& c : columns) {
    all += (all.empty() ? "" : ",") + c.name;
    if (!c.optional) required += (required.empty() ? "" : ",") + c.name, ++n_required;
  }
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != required && line != all)
    throw DataError(file.string() + ": line 1: the header is '" + line.substr(0, 60) +
                    "', expected '" + required + "'" +
                    (all != required ? " or '" + all + "'" : std::string()));
  const std::size_t width = line == all ? columns.size() : n_required;
  std::vector<std::vector<double>> values(columns.size());
  std::size_t count = 0;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const char* p = line.c_str();
    for (std::size_t c = 0; c < width; ++c) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      const bool last = c + 1 == width;
      if (end == p || (last ? *end != '\0' : *end != ','))
        throw DataError(file.string() + ": line " + std::to_string(n) + ": '" + line.substr(0, 40) +
                        "' is not " + std::to_string(width) +
                        (width == 1 ? " number" : " numbers separated by ','"));
      const PredictionColumn& col = columns[c];
      const std::string text(p, static_cast<std::size_t>(end - p));
      if (!std::isfinite(v))
        throw DataError(file.string() + ": line " + std::to_string(n) + ": " + col.name + " " +
                        text + " is not finite");
      if (v < col.low || v > col.high) {
        char range[64];
        std::snprintf(range, sizeof range, "[%g, %g]", col.low, col.high);
        throw DataError(file.string() + ": line " + std::to_string(n) + ": " + col.name + " " +
                        text + " is outside " + range);
      }
      values[c].push_back(v);
      p = end + (last ? 0 : 1);
    }
    ++count;
  }
  if (count != rows)
    throw DataError(file.string() + ": " + std::to_string(count) + " rows, expected " +
                    std::to_string(rows) + " (one per " + one_per + ")");
  return values;
}

std::vector<double> read_prediction_column(const fs::path& file, const std::string& column,
                                           std::size_t rows, double low, double high) {
  return read_prediction_table(file, {{column, low, high}}, rows).front();
}

}  // namespace tabletop::harness
