// `tabletop summarize RUN_OR_SWEEP_DIR...`: each run's headline metric per method (mean and
// 95% interval over its ok trials) in one table and one figure per study, so that methods can be
// compared across datasets, settings and sweeps in one command.
#include <map>
#include <nlohmann/json.hpp>

#include "headline.hpp"
#include "report.hpp"

#include "tabletop/core/error.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/harness/labels.hpp"
#include "tabletop/harness/registry.hpp"
#include "tabletop/harness/runner.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace tabletop::harness {
namespace {

// One run to summarise: where it is, the sweep it belongs to, and its swept values.
struct Entry {
  fs::path dir;
  std::string sweep, run;
  std::vector<std::pair<std::string, std::string>> values;
};

fs::path without_trailing_slash(fs::path p) { return p.filename().empty() ? p.parent_path() : p; }

// The runs an argument names: a run directory, or every run of a sweep folder's index.csv that
// exists (those that do not are listed in `missing`).
std::vector<Entry> entries_of(const fs::path& arg, std::vector<std::string>& missing) {
  const fs::path dir = without_trailing_slash(arg);
  if (fs::exists(dir / "shard.json"))
    throw DataError(dir.string() + ": a shard, not a run; merge its shards first (tabletop merge)");
  if (fs::is_regular_file(dir / "manifest.json") && fs::is_regular_file(dir / "trials.csv"))
    return {Entry{dir, "", dir.filename().string(), {}}};
  const fs::path index = dir / "index.csv";
  if (!fs::is_regular_file(index))
    throw DataError(dir.string() +
                    ": neither a run directory (no manifest.json and trials.csv) nor a sweep "
                    "folder (no index.csv)");
  const Table t = Table::from_csv(read_file(index), index.string());
  if (t.columns().empty() || t.columns()[0] != "run")
    throw DataError(index.string() + ": not a sweep index (its first column is not 'run')");
  std::vector<Entry> out;
  for (std::size_t r = 0; r < t.size(); ++r) {
    Entry e{dir / t.text(r, "run"), dir.filename().string(), t.text(r, "run"), {}};
    for (std::size_t c = 1; c < t.columns().size(); ++c)
      e.values.emplace_back(t.columns()[c], format_cell(t.rows()[r][c]));
    if (fs::is_regular_file(e.dir / "trials.csv"))
      out.push_back(std::move(e));
    else
      missing.push_back(e.dir.string());
  }
  return out;
}

struct Row {
  std::string study, metric, sweep, run, method;
  bool higher_is_better = true;
  std::vector<std::pair<std::string, std::string>> values;
  Summary summary;
};

}  // namespace

fs::path summarize_runs(const Registry& registry, const SummarizeRequest& req) {
  if (req.inputs.empty()) throw ConfigError("summarize: no run or sweep directories given");
  std::vector<std::string> missing;
  std::vector<Entry> entries;
  for (const fs::path& a : req.inputs) {
    std::vector<Entry> more = entries_of(a, missing);
    entries.insert(entries.end(), more.begin(), more.end());
  }
  if (entries.empty())
    throw DataError(
        "summarize: none of the sweeps' runs exists yet (first missing: " + missing.front() + ")");
  // Two runs of the same name (from two results roots, say) are told apart by their folders:
  // the run column is what the figures group by.
  std::map<std::string, int> seen;
  for (const Entry& e : entries) ++seen[e.sweep + "/" + e.run];
  for (Entry& e : entries)
    if (seen[e.sweep + "/" + e.run] > 1) e.run = e.dir.lexically_normal().string();
  std::vector<Row> rows;
  std::vector<std::string> keys;  // every swept key, in order of first appearance
  for (const Entry& e : entries) {
    const std::string study_name = detail::study_of(e.dir);
    if (study_name.empty()) throw DataError(e.dir.string() + ": not a run directory (no study)");
    const Study& study = registry.find(study_name, (e.dir / "manifest.json").string());
    const auto h = detail::run_headline(study, e.dir);
    if (!h) throw DataError(e.dir.string() + ": " + study_name + " defines no headline metric");
    const detail::HeadlineValues v = detail::headline_values(e.dir, *h);
    for (const auto& [k, value] : e.values)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    for (const std::string& m : v.method_order) {
      std::vector<double> x;
      for (const auto& [pair, value] : v.by_method.at(m)) x.push_back(value);
      rows.push_back({study_name, h->metric, e.sweep, e.run, m, h->higher_is_better, e.values,
                      detail::summarize_headline(x)});
    }
  }

  std::vector<std::string> cols{"study", "metric", "sweep", "run"};
  cols.insert(cols.end(), keys.begin(), keys.end());
  for (const char* c : {"method", "n", "mean", "ci95_low", "ci95_high"}) cols.push_back(c);
  Table csv(cols), md(cols);
  for (const Row& r : rows) {
    std::vector<Cell> a{r.study, r.metric, r.sweep, r.run}, b = a;
    for (const std::string& k : keys) {
      Cell value;
      for (const auto& [key, v] : r.values)
        if (key == k) value = v;
      a.push_back(value), b.push_back(value);
    }
    const Summary& s = r.summary;
    a.insert(a.end(), {r.method, static_cast<std::int64_t>(s.n), s.mean, s.ci95_low, s.ci95_high});
    b.insert(b.end(), {r.method, static_cast<std::int64_t>(s.n), detail::format_g4(s.mean),
                       detail::format_g4(s.ci95_low), detail::format_g4(s.ci95_high)});
    csv.add_row(std::move(a));
    md.add_row(std::move(b));
  }

  // One figure per study and metric: the mean and interval per run, one colour per method.
  Json figures = Json::array();
  std::vector<std::pair<std::string, std::string>> drawn;
  for (const Row& r : rows) {
    if (std::find(drawn.begin(), drawn.end(), std::make_pair(r.study, r.metric)) != drawn.end())
      continue;
    drawn.emplace_back(r.study, r.metric);
    figures.push_back({{"kind", "bar_ci"},
                       {"name", r.study + "-" + r.metric},
                       {"table", "summary.csv"},
                       {"group", "run"},
                       {"hue", "method"},
                       {"filter", {{"study", {r.study}}, {"metric", {r.metric}}}},
                       {"title", r.study + ": " + generic_label(r.metric) + " per run (" +
                                     (r.higher_is_better ? "higher" : "lower") + " is better)"},
                       {"ylabel", generic_label(r.metric)}});
  }

  std::string text = "# Summary of " + std::to_string(entries.size()) + " run(s)\n\n";
  text +=
      "Each run's headline metric per method: the mean over its ok trials and a 95% "
      "interval of the mean (as in the runs' own tables: Wilson's for a metric of 0s and 1s, "
      "the expanded percentile bootstrap otherwise).\n\n";
  text += md.to_markdown() + "\n";
  if (!missing.empty()) {
    text += "Not run (yet), so not summarised:";
    for (const std::string& m : missing) text += "\n- " + m;
    text += "\n\n";
  }
  for (const auto& [study, metric] : drawn)
    text += "![" + study + ": " + metric + "](figures/" + study + "-" + metric + ".png)\n\n";

  detail::RunLog log(req.quiet);
  RunDirectory out(req.out_dir, req.force);
  out.write("summary.csv", csv.to_csv());
  out.write("summary.md", text);
  out.write("figures.json", Json{{"figures", figures}, {"labels", Json::object()}}.dump(2) + "\n");
  const std::string problem = detail::make_figures(out.staging(), log);
  if (!problem.empty()) {
    log.line("figures: " + problem);
    out.write("summary.md", text + "Figures were not made: " + problem + "\n");
  }
  out.commit();
  return req.out_dir;
}

}  // namespace tabletop::harness
