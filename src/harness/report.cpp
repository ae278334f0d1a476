// Tables, figures and report.md of a run, derived from its trial tables alone (so `tabletop
// report` redoes them): the study's aggregation, written as CSV and Markdown, the figure
// specifications drawn by scripts/plot.py, and the report with captions.
#include "report.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/progress.hpp"
#include "tabletop/core/provenance.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/harness/registry.hpp"
#include "tabletop/harness/runner.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness {
namespace detail {
namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string python_path() {
  const char* p = std::getenv("TABLETOP_PYTHON");
  return p && *p ? p : "/usr/bin/python3";
}

}  // namespace

fs::path plot_script() {
  const char* p = std::getenv("TABLETOP_PLOT_SCRIPT");
  if (p && *p) return p;
  return resources().plot_script;  // relative to the binary (installed or in its checkout)
}

std::string make_figures(const fs::path& dir, RunLog& log) {
  // One plotting process, on one thread: NumPy's OpenBLAS would otherwise start a thread per
  // core that spins beside the drawing (a third of the figures' CPU time, for no speed).
  const std::string python =
      "OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 " + shell_quote(python_path());
  const std::string probe = python + " -c 'import matplotlib' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0)
    return "matplotlib is not available to " + python_path() +
           " (install python3-matplotlib); tables were written, figures were not";
  if (!fs::exists(plot_script()))
    return plot_script().string() + " not found; figures were not made";
  const fs::path err = dir / ".plot-stderr";
  const std::string cmd = python + " " + shell_quote(plot_script().string()) + " " +
                          shell_quote(dir.string()) + " 2>" + shell_quote(err.string());
  const int rc = std::system(cmd.c_str());
  std::string message;
  if (rc != 0) {
    std::string text;
    try {
      text = read_file(err);
    } catch (const Error&) {
    }
    message = "plot.py failed (status " + std::to_string(WEXITSTATUS(rc)) + "): " + one_line(text);
  }
  std::error_code ec;
  fs::remove(err, ec);
  if (message.empty()) log.line("figures written");
  return message;
}

namespace {

using Writer = std::function<void(const std::string&, const std::string&)>;

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// How the tables' 95% intervals were made, and a warning when some rest on few values: the
// smallest `n` of a row that has an interval.
std::string interval_note(const Aggregation& agg) {
  bool any = false;
  std::optional<double> fewest;
  for (const auto& t : agg.tables) {
    std::vector<std::size_t> ci;
    for (std::size_t c = 0; c < t.table.columns().size(); ++c)
      if (ends_with(t.table.columns()[c], "ci95_low")) ci.push_back(c);
    if (ci.empty()) continue;
    any = true;
    if (!t.table.has_column("n")) continue;
    for (std::size_t r = 0; r < t.table.size(); ++r) {
      const auto n = t.table.number(r, "n");
      bool has_interval = false;
      for (auto c : ci)
        has_interval =
            has_interval || !std::holds_alternative<std::monostate>(t.table.rows()[r][c]);
      if (n && has_interval && (!fewest || *n < *fewest)) fewest = *n;
    }
  }
  if (!any) return "";
  std::string note =
      "Intervals (`ci95_low`, `ci95_high`) are 95% intervals of the mean that stay within the "
      "range of the values: the Wilson score interval for proportions (success rates), "
      "otherwise the expanded percentile bootstrap (Hesterberg 2015; exact for n <= 5, else 4,000 "
      "resamples with a fixed seed).";
  if (fewest && *fewest < static_cast<double>(kFewValuesForInterval)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  " **Some rest on few values (n = %.0f at the least):** with fewer than %zu "
                  "they are rough, and with 2 they are just the two values.",
                  *fewest, kFewValuesForInterval);
    note += buf;
  }
  return note + "\n\n";
}

// `t` with labelled column headers and key values, for a person (the CSV keeps the names).
Table labelled(const Table& t, const Labels& labels) {
  std::vector<std::string> names;
  for (const auto& c : t.columns()) names.push_back(label(labels, c));
  Table out(names);
  for (auto row : t.rows()) {
    for (auto& cell : row)
      if (const auto* text = std::get_if<std::string>(&cell)) {
        const auto it = labels.find(*text);
        if (it != labels.end()) cell = it->second;
      }
    out.add_row(std::move(row));
  }
  return out;
}

// Every name a figure may show, labelled: the tables' columns and key values, and the trial
// tables' columns (plot.py shows these; a value without an entry it shows as it is).
nlohmann::json figure_labels(const Aggregation& agg, const TrialTables& tables) {
  nlohmann::json out = nlohmann::json::object();
  auto add_columns = [&](const Table& t) {
    for (const auto& c : t.columns()) out[c] = label(agg.labels, c);
  };
  for (const auto& t : agg.tables) add_columns(t.table);
  add_columns(tables.trials);
  add_columns(tables.curves);
  for (const auto& [name, text] : agg.labels) out[name] = text;
  return out;
}

// The headline table's name, caption and first rows as Markdown (a screen's worth).
std::string headline_text(const Aggregation& agg) {
  const ReportTable* head = nullptr;
  for (const auto& t : agg.tables)
    if (t.deterministic && (agg.headline.empty() || t.name == agg.headline)) {
      head = &t;
      break;
    }
  if (!head) return "";
  constexpr std::size_t kRows = 12;
  Table shown(head->table.columns());
  for (std::size_t r = 0; r < std::min(kRows, head->table.size()); ++r)
    shown.add_row(head->table.rows()[r]);
  std::string text = heading(agg.labels, head->name) + " (" + head->name + "): " + head->caption +
                     "\n" + labelled(shown, agg.labels).to_markdown();
  if (head->table.size() > kRows)
    text += "(" + std::to_string(head->table.size() - kRows) + " more rows in tables/" +
            head->name + ".csv)\n";
  return text;
}
}  // namespace

std::string write_report(const Study& study, const Params& params, const TrialTables& tables,
                         const fs::path& dir, const Writer& write, RunLog& log,
                         const std::string& run_title) {
  if (tables.seed != static_cast<std::uint64_t>(params.get_int("seed")))
    throw std::logic_error("write_report: the trial tables carry seed " +
                           std::to_string(tables.seed) + ", the config " +
                           std::to_string(params.get_int("seed")));
  const Aggregation agg = study.aggregate(params, tables);
  std::ostringstream md;
  md << "# " << study.title() << "\n\n" << run_title << "\n\n";
  // Trials, not rows: a trial that scores several methods has one row per method.
  std::set<std::string> all, ok;
  {
    const std::size_t c = tables.trials.column("status");
    const std::size_t id = tables.trials.column("trial");
    for (const auto& r : tables.trials.rows()) {
      all.insert(format_cell(r[id]));
      if (format_cell(r[c]) == "ok") ok.insert(format_cell(r[id]));
    }
  }
  md << "Trials: " << all.size() << " (" << ok.size() << " ok, " << all.size() - ok.size()
     << " not ok; see `trials.csv`, columns `status` and `error`; " << tables.trials.size()
     << " rows).\n\n";
  if (!agg.notes_markdown.empty()) md << agg.notes_markdown << "\n\n";
  md << interval_note(agg);
  for (const auto& t : agg.tables) {
    const std::string folder = t.deterministic ? "tables/" : "timing/";
    write(folder + t.name + ".csv", t.table.to_csv());
    // The Markdown copy is for a person: labelled like the report (the CSV keeps the names).
    write(folder + t.name + ".md", labelled(t.table, agg.labels).to_markdown());
    md << "## " << heading(agg.labels, t.name) << "\n\n"
       << t.caption << " (`" << folder << t.name << ".csv`)\n\n";
    if (t.table.size() <= 60)
      md << labelled(t.table, agg.labels).to_markdown() << "\n";
    else
      md << "(" << t.table.size() << " rows: see the CSV.)\n\n";
  }
  nlohmann::json figs = nlohmann::json::array();
  for (const auto& f : agg.figures) {
    nlohmann::json spec = nlohmann::json::parse(f.spec_json);
    spec["name"] = f.name;
    figs.push_back(spec);
  }
  write("figures.json",
        nlohmann::json{{"figures", figs}, {"labels", figure_labels(agg, tables)}}.dump(2) + "\n");
  std::string figure_problem;
  if (!agg.figures.empty()) {
    const Heartbeat still(30.0, [&](double s) {
      log.line("drawing " + std::to_string(agg.figures.size()) + " figures: " + format_duration(s));
    });
    figure_problem = make_figures(dir, log);
  }
  if (!agg.figures.empty()) {
    md << "## Figures\n\n";
    if (!figure_problem.empty()) {
      md << "Figures were not made: " << figure_problem << ".\n\n";
      log.line("figures: " + figure_problem);
    } else {
      for (const auto& f : agg.figures)
        md << "### " << heading(agg.labels, f.name) << "\n\n"
           << f.caption << "\n\n![" << f.name << "](figures/" << f.name << ".png)\n\n";
    }
  }
  write("report.md", md.str());
  return headline_text(agg);
}

std::string one_line(std::string s) {
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace detail

void report_run(const Registry& registry, const fs::path& run_dir, bool quiet) {
  detail::RunLog log(quiet);
  const fs::path config = run_dir / "config.resolved.yaml";
  if (!fs::exists(config))
    throw DataError(run_dir.string() + ": not a run directory (no config.resolved.yaml)");
  const Study& study = registry.find(read_config_study(config), config.string());
  const Params params = resolve_params(config_schema(study), config, {});
  TrialTables tables;
  tables.dir = run_dir;
  tables.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  tables.trials =
      Table::from_csv(read_file(run_dir / "trials.csv"), (run_dir / "trials.csv").string());
  if (fs::exists(run_dir / "curves.csv"))
    tables.curves =
        Table::from_csv(read_file(run_dir / "curves.csv"), (run_dir / "curves.csv").string());
  if (fs::exists(run_dir / "timings.csv"))
    tables.timings =
        Table::from_csv(read_file(run_dir / "timings.csv"), (run_dir / "timings.csv").string());
  detail::write_report(
      study, params, tables, run_dir,
      [&](const std::string& rel, const std::string& content) {
        write_file_atomic(run_dir / rel, content);
      },
      log, "Report re-derived from `" + run_dir.string() + "/trials.csv`.");
}

}  // namespace tabletop::harness
