// `tabletop compare`: the metric tables of two runs side by side, value by value.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tabletop/core/error.hpp"
#include "tabletop/core/params.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/harness/registry.hpp"
#include "tabletop/harness/runner.hpp"

#include "headline.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness {

namespace detail {

std::string format_g4(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// A run directory's manifest.json; none when it has none (e.g. a committed reference, which
// holds only tables/).
std::optional<nlohmann::json> run_manifest(const fs::path& dir) {
  const fs::path manifest = dir / "manifest.json";
  if (!fs::is_regular_file(manifest)) return std::nullopt;
  try {
    return nlohmann::json::parse(read_file(manifest));
  } catch (const nlohmann::json::exception& e) {
    throw DataError(manifest.string() + ": not valid JSON: " + e.what());
  }
}

// The study a run directory's manifest names; empty when it has none.
std::string study_of(const fs::path& dir) {
  const auto j = run_manifest(dir);
  return j && j->contains("study") && (*j)["study"].is_string() ? (*j)["study"].get<std::string>()
                                                                : "";
}

Summary summarize_headline(const std::vector<double>& values) {
  const bool rate = !values.empty() && std::all_of(values.begin(), values.end(),
                                                   [](double v) { return v == 0 || v == 1; });
  return summarize(values, true, rate);
}

HeadlineValues headline_values(const fs::path& dir, const HeadlineMetric& h) {
  const fs::path path = dir / "trials.csv";
  if (!fs::is_regular_file(path)) throw DataError(path.string() + ": missing");
  const Table t = Table::from_csv(read_file(path), path.string());
  HeadlineValues v;
  const auto& cols = t.columns();
  const auto status = std::find(cols.begin(), cols.end(), "status");
  if (cols.empty() || cols[0] != "trial" || status == cols.end())
    throw DataError(path.string() + ": not a trials table (no trial and status columns)");
  v.key_columns.assign(cols.begin() + 1, status);
  for (const std::string& c : h.methods)
    if (std::find(v.key_columns.begin(), v.key_columns.end(), c) == v.key_columns.end())
      throw DataError(path.string() + ": no key column '" + c + "' for the headline metric");
  if (std::find(cols.begin(), cols.end(), h.metric) == cols.end())
    throw DataError(path.string() + ": no column '" + h.metric + "' (the headline metric)");
  for (std::size_t r = 0; r < t.size(); ++r) {
    const auto value = t.number(r, h.metric);
    if (t.text(r, "status") != "ok" || !value || !std::isfinite(*value)) continue;
    std::string method, pair;
    for (const std::string& c : v.key_columns) {
      const bool is_method = std::find(h.methods.begin(), h.methods.end(), c) != h.methods.end();
      std::string& into = is_method ? method : pair;
      const std::string cell = format_cell(t.rows()[r][t.column(c)]);
      into.append(into.empty() ? "" : " ").append(cell.empty() ? std::string("-") : cell);
    }
    if (!v.by_method.count(method)) v.method_order.push_back(method);
    v.by_method[method][pair] = *value;
  }
  return v;
}

std::optional<HeadlineMetric> run_headline(const Study& study, const fs::path& dir) {
  const fs::path config = dir / "config.resolved.yaml";
  if (!fs::is_regular_file(config)) throw DataError(config.string() + ": missing");
  return study.headline_metric(resolve_params(config_schema(study), config, {}));
}

}  // namespace detail

namespace {

using detail::headline_values;
using detail::HeadlineValues;
using detail::study_of;

void check_tolerance(const char* flag, double v) {
  if (!(std::isfinite(v) && v >= 0))
    throw ConfigError(std::string(flag) + " " + std::to_string(v) +
                      ": must be a finite number >= 0");
}

std::string g4(double v) { return detail::format_g4(v); }

// What made the run (manifest.json's build, git commit, seed, CPU and the environment that picks
// OpenBLAS's kernels; config.resolved.yaml's keys as "/config/gp.likelihood"), flattened to
// "/build/libraries/openblas" -> value; empty when the directory has no manifest (a committed
// reference).
using Making = std::map<std::string, std::string>;
Making making_of(const fs::path& dir) {
  Making m;
  const std::optional<nlohmann::json> manifest = detail::run_manifest(dir);
  if (!manifest) return m;
  const nlohmann::json& j = *manifest;
  nlohmann::json parts = nlohmann::json::object();
  for (const char* key : {"seed", "build", "environment"})
    if (j.contains(key)) parts[key] = j[key];
  if (j.contains("git") && j["git"].is_object())
    for (const char* key : {"commit", "dirty"})
      if (j["git"].contains(key)) parts["git"][key] = j["git"][key];
  if (j.contains("host") && j["host"].is_object() && j["host"].contains("cpu"))
    parts["host"]["cpu"] = j["host"]["cpu"];
  // The resolved config (defaults included), but its seed: the manifest's says it.
  // A damaged one is said, not fatal: this is a note beside the tables.
  if (const fs::path config = dir / "config.resolved.yaml"; fs::is_regular_file(config)) {
    try {
      for (const auto& [key, value] : config_leaves(config))
        if (key != "seed") m["/config/" + key] = value;
    } catch (const ConfigError& e) {
      m["/config"] = std::string("(unreadable: ") + e.what() + ")";
    }
  }
  const nlohmann::json flat = parts.flatten();  // (kept: items() only refers to it)
  for (const auto& [path, value] : flat.items())
    if (!value.is_null())  // (an empty object, e.g. no environment variable set, flattens to null)
      m[path] = value.is_string() ? value.get<std::string>() : value.dump();
  return m;
}

// Where both runs have a manifest, the lines of what made them that differ: another commit,
// compiler, library version or OpenBLAS kernel (by CPU or OPENBLAS_CORETYPE) can round
// differently, another seed draws other scenes. Informative only; the tables decide.
void note_making_differences(const Making& ma, const Making& mb, std::ostream& out) {
  if (ma.empty() || mb.empty()) return;
  std::set<std::string> keys;
  for (const Making* m : {&ma, &mb})
    for (const auto& [k, v] : *m) keys.insert(k);
  std::ostringstream lines;
  for (const std::string& k : keys) {
    const auto in = [&](const Making& m) {
      return m.count(k) ? m.at(k) : std::string("(not recorded)");
    };
    if (in(ma) != in(mb)) lines << "  " << k.substr(1) << ": " << in(ma) << " | " << in(mb) << "\n";
  }
  if (!lines.str().empty())
    out << "A and B were made differently (manifest.json and config.resolved.yaml, A | B):\n"
        << lines.str() << "\n";
}

double mean_of(const std::map<std::string, double>& values) {
  double sum = 0;
  for (const auto& [pair, x] : values) sum += x;
  return values.empty() ? NAN : sum / static_cast<double>(values.size());
}

}  // namespace

void compare_summary(const Registry& registry, const fs::path& a, const fs::path& b,
                     std::ostream& out) {
  const std::string sa = study_of(a), sb = study_of(b);
  if (sa.empty()) throw DataError(a.string() + ": not a run directory (no manifest.json)");
  if (sb.empty()) throw DataError(b.string() + ": not a run directory (no manifest.json)");
  if (sa != sb)
    throw DataError(a.string() + " is a run of " + sa + ", " + b.string() + " of " + sb +
                    ": runs of different studies cannot be compared");
  const Study& study = registry.find(sa, (a / "manifest.json").string());
  auto headline = [&](const fs::path& dir) {
    const auto h = detail::run_headline(study, dir);
    if (!h)
      throw DataError(sa + " defines no headline metric: compare the tables without --summary");
    return *h;
  };
  const HeadlineMetric h = headline(a);
  const HeadlineMetric hb = headline(b);
  if (hb.metric != h.metric || hb.methods != h.methods)
    throw DataError(b.string() + ": its headline metric is " + hb.metric + ", " + a.string() +
                    "'s " + h.metric + " (another source or mode): not comparable");
  const HeadlineValues va = headline_values(a, h), vb = headline_values(b, h);
  if (va.key_columns != vb.key_columns)
    throw DataError(b.string() + ": its trials have other key columns than " + a.string() + "'s");
  std::vector<std::string> methods = va.method_order;
  for (const auto& m : vb.method_order)
    if (!va.by_method.count(m)) methods.push_back(m);
  std::vector<std::string> pair_columns;
  for (const auto& c : va.key_columns)
    if (std::find(h.methods.begin(), h.methods.end(), c) == h.methods.end())
      pair_columns.push_back(c);
  std::string method_label, pair_label;
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "literal" + std::string.
  for (const auto& c : h.methods) method_label.append(method_label.empty() ? "" : " ").append(c);
  for (const auto& c : pair_columns) pair_label.append(pair_label.empty() ? "" : ", ").append(c);
  out << sa << ": " << h.metric << " (" << (h.higher_is_better ? "higher" : "lower")
      << " is better), mean over the ok trials of A = " << a.string() << " and B = " << b.string()
      << "; pairs: the same " << (pair_label.empty() ? "trial" : pair_label)
      << " in both, two-sided exact Wilcoxon signed-rank test of B - A.\n\n";
  Table t({method_label, "n_A", "mean_A", "n_B", "mean_B", "B_minus_A", "pairs", "B_better",
           "wilcoxon_p"});
  for (const std::string& m : methods) {
    static const std::map<std::string, double> kNone;
    const auto& xa = va.by_method.count(m) ? va.by_method.at(m) : kNone;
    const auto& xb = vb.by_method.count(m) ? vb.by_method.at(m) : kNone;
    std::vector<double> pa, pb;
    for (const auto& [pair, x] : xa)
      if (xb.count(pair)) pa.push_back(x), pb.push_back(xb.at(pair));
    std::vector<Cell> row{m,
                          static_cast<std::int64_t>(xa.size()),
                          g4(mean_of(xa)),
                          static_cast<std::int64_t>(xb.size()),
                          g4(mean_of(xb)),
                          g4(mean_of(xb) - mean_of(xa)),
                          static_cast<std::int64_t>(pa.size())};
    if (!pa.empty()) {
      const PairedTest w = wilcoxon_signed_rank(pb, pa);
      std::size_t better = 0;
      for (std::size_t i = 0; i < pa.size(); ++i)
        better += h.higher_is_better ? pb[i] > pa[i] : pb[i] < pa[i];
      row.push_back(static_cast<std::int64_t>(better));
      row.push_back(w.n > 0 ? g4(w.p_value) : std::string("(all equal)"));
    } else {
      row.push_back(std::monostate{});
      row.push_back(std::monostate{});
    }
    t.add_row(std::move(row));
  }
  out << t.to_markdown();
  // Trials are drawn from (seed, study, trial index): under other seeds "the same scene" is
  // another draw, and the pairs are not paired observations.
  const auto ma = making_of(a), mb = making_of(b);
  if (ma.count("/seed") && mb.count("/seed") && ma.at("/seed") != mb.at("/seed"))
    out << "\nWarning: A ran with seed " << ma.at("/seed") << ", B with seed " << mb.at("/seed")
        << ": their trials of the same " << (pair_label.empty() ? "trial" : pair_label)
        << " were drawn differently, so the pairs and the Wilcoxon test do not apply; compare "
           "the means.\n";
  std::ostringstream made;
  note_making_differences(ma, mb, made);
  const std::string lines = made.str();
  if (!lines.empty()) out << "\n" << lines.substr(0, lines.size() - 1);  // (no blank line last)
}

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
  note_making_differences(making_of(a), making_of(b), out);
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
          label.append(label.empty() ? "" : " ").append(format_cell(x));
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
