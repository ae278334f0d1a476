// `tabletop compare`: the metric tables of two runs side by side, value by value.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tabletop/core/error.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/harness/runner.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness {

namespace {

// The study a run directory's manifest names; empty when it has none (e.g. a committed
// reference, which holds only tables/).
std::string study_of(const fs::path& dir) {
  const fs::path manifest = dir / "manifest.json";
  if (!fs::is_regular_file(manifest)) return "";
  try {
    const auto j = nlohmann::json::parse(read_file(manifest));
    return j.contains("study") && j["study"].is_string() ? j["study"].get<std::string>() : "";
  } catch (const nlohmann::json::exception& e) {
    throw DataError(manifest.string() + ": not valid JSON: " + e.what());
  }
}

void check_tolerance(const char* flag, double v) {
  if (!(std::isfinite(v) && v >= 0))
    throw ConfigError(std::string(flag) + " " + std::to_string(v) +
                      ": must be a finite number >= 0");
}

}  // namespace

int compare_runs(const fs::path& a, const fs::path& b, const CompareOptions& options,
                 std::ostream& out) {
  check_tolerance("--rtol", options.rtol);
  check_tolerance("--atol", options.atol);
  for (const auto& dir : {a, b})
    if (!fs::is_directory(dir / "tables"))
      throw DataError(dir.string() + ": not a run directory (no tables/)");
  const std::string sa = study_of(a), sb = study_of(b);
  if (!sa.empty() && !sb.empty() && sa != sb)
    throw DataError(a.string() + " is a run of " + sa + ", " + b.string() + " of " + sb +
                    ": runs of different studies cannot be compared");
  std::set<std::string> names;
  for (const auto& dir : {a, b})
    for (const auto& e : fs::directory_iterator(dir / "tables"))
      if (e.path().extension() == ".csv") names.insert(e.path().filename().string());
  int differing = 0;
  for (const auto& file : names) {
    const fs::path pa = a / "tables" / file, pb = b / "tables" / file;
    if (!fs::exists(pa) || !fs::exists(pb)) {
      out << "tables/" << file << ": only in " << (fs::exists(pa) ? a : b).string() << "\n";
      ++differing;
      continue;
    }
    const Table ta = Table::from_csv(read_file(pa), pa.string());
    const Table tb = Table::from_csv(read_file(pb), pb.string());
    if (ta.columns() != tb.columns() || ta.size() != tb.size()) {
      out << "tables/" << file << ": different shape (" << ta.size() << " vs " << tb.size()
          << " rows, " << ta.columns().size() << " vs " << tb.columns().size() << " columns)\n";
      ++differing;
      continue;
    }
    int values = 0, diffs = 0;
    std::ostringstream detail;
    for (std::size_t r = 0; r < ta.size(); ++r) {
      std::string label;
      std::ostringstream line;
      bool row_differs = false;
      for (std::size_t c = 0; c < ta.columns().size(); ++c) {
        const Cell& x = ta.rows()[r][c];
        const Cell& y = tb.rows()[r][c];
        const auto nx = ta.number(r, ta.columns()[c]), ny = tb.number(r, tb.columns()[c]);
        if (nx && ny) {
          ++values;
          const bool bad = std::fabs(*nx - *ny) > options.atol + options.rtol * std::fabs(*ny);
          line << " " << ta.columns()[c] << "=" << format_cell(x) << "|" << format_cell(y)
               << (bad ? " *" : "");
          if (bad) ++diffs, row_differs = true;
        } else if (format_cell(x) != format_cell(y)) {
          line << " " << ta.columns()[c] << "=" << format_cell(x) << "|" << format_cell(y) << " *";
          ++values, ++diffs, row_differs = true;
        } else if (!std::holds_alternative<std::monostate>(x)) {
          label += (label.empty() ? "" : " ") + format_cell(x);
        }
      }
      if (row_differs || ta.size() <= 30) detail << "  [" << label << "]" << line.str() << "\n";
    }
    out << "tables/" << file << ": " << values << " values, " << diffs << " differ (rtol "
        << options.rtol << ", atol " << options.atol << ")\n"
        << detail.str();
    differing += diffs;
  }
  out << (differing ? "DIFFERENT: " : "SAME: ") << differing
      << " value(s) differ beyond tolerance\n";
  return differing;
}

}  // namespace tabletop::harness
