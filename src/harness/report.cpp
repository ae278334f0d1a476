// Tables, figures and report.md of a run, derived from its trial tables alone (so `tabletop
// report` redoes them): the study's aggregation, written as CSV and Markdown, the figure
// specifications drawn by scripts/plot.py, and the report with captions.
#include "report.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/run_dir.hpp"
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

fs::path plot_script() {
  const char* p = std::getenv("TABLETOP_PLOT_SCRIPT");
  if (p && *p) return p;
  return fs::path(TABLETOP_SOURCE_DIR) / "scripts" / "plot.py";
}

// Makes the figures with scripts/plot.py; returns "" on success, else why not.
std::string make_figures(const fs::path& dir, RunLog& log) {
  const std::string py = python_path();
  const std::string probe = shell_quote(py) + " -c 'import matplotlib' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0)
    return "matplotlib is not available to " + py +
           " (install python3-matplotlib); tables were written, figures were not";
  if (!fs::exists(plot_script()))
    return plot_script().string() + " not found; figures were not made";
  const fs::path err = dir / ".plot-stderr";
  const std::string cmd = shell_quote(py) + " " + shell_quote(plot_script().string()) + " " +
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

using Writer = std::function<void(const std::string&, const std::string&)>;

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
  std::string text = head->name + ": " + head->caption + "\n" + shown.to_markdown();
  if (head->table.size() > kRows)
    text += "(" + std::to_string(head->table.size() - kRows) + " more rows in tables/" +
            head->name + ".csv)\n";
  return text;
}
}  // namespace

std::string write_report(const Study& study, const Params& params, const TrialTables& tables,
                         const fs::path& dir, const Writer& write, RunLog& log,
                         const std::string& run_title) {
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
  for (const auto& t : agg.tables) {
    const std::string folder = t.deterministic ? "tables/" : "timing/";
    write(folder + t.name + ".csv", t.table.to_csv());
    write(folder + t.name + ".md", t.table.to_markdown());
    md << "## " << t.name << "\n\n" << t.caption << " (`" << folder << t.name << ".csv`)\n\n";
    if (t.table.size() <= 60)
      md << t.table.to_markdown() << "\n";
    else
      md << "(" << t.table.size() << " rows: see the CSV.)\n\n";
  }
  nlohmann::json figs = nlohmann::json::array();
  for (const auto& f : agg.figures) {
    nlohmann::json spec = nlohmann::json::parse(f.spec_json);
    spec["name"] = f.name;
    figs.push_back(spec);
  }
  write("figures.json", nlohmann::json{{"figures", figs}}.dump(2) + "\n");
  const std::string figure_problem = agg.figures.empty() ? "" : make_figures(dir, log);
  if (!agg.figures.empty()) {
    md << "## Figures\n\n";
    if (!figure_problem.empty()) {
      md << "Figures were not made: " << figure_problem << ".\n\n";
      log.line("figures: " + figure_problem);
    } else {
      for (const auto& f : agg.figures)
        md << "### " << f.name << "\n\n"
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
