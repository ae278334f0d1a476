#include "tabletop/studies/runner.hpp"

#include "checkpoint.hpp"
#include "worker_processes.hpp"

#include <sys/wait.h>

#include <boost/version.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/parallel.hpp"
#include "tabletop/core/progress.hpp"
#include "tabletop/core/provenance.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/gp/classifier.hpp"
#include "tabletop/gp/linalg.hpp"
#include "tabletop/io/pcd.hpp"
#include "tabletop/studies/study.hpp"

namespace fs = std::filesystem;

namespace tabletop::studies {
namespace {

// Run log: timestamped lines, echoed to stderr unless quiet, saved as log.txt.
class RunLog {
 public:
  explicit RunLog(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()) {}
  void line(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "[%8.2fs] ", seconds());
    text_ += stamp + text + "\n";
    if (!quiet_) std::cerr << "tabletop: " << text << "\n";
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  const std::string& text() const { return text_; }

 private:
  bool quiet_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::string text_;
};

std::string one_line(std::string s) {
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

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

// Tables, figures and report.md from the trial tables; `dir` is where plot.py draws.
void write_report(const Study& study, const Params& params, const TrialTables& tables,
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
}

Table make_table(const std::vector<std::string>& a, const std::vector<std::string>& b,
                 const std::vector<std::string>& c = {}) {
  std::vector<std::string> cols{"trial"};
  cols.insert(cols.end(), a.begin(), a.end());
  cols.insert(cols.end(), b.begin(), b.end());
  cols.insert(cols.end(), c.begin(), c.end());
  return Table(cols);
}

}  // namespace

TrialTables run_trials(const StudyPlan& plan, int jobs, bool quiet, const std::string& label,
                       const std::function<void(const std::string&)>& log,
                       std::vector<TrialOutput>* outputs_out, const TrialStore* store) {
  const std::size_t n = plan.num_trials();
  std::vector<TrialOutput> outputs(n);
  std::vector<char> done(n, 0);
  std::size_t reused = 0;
  if (store)
    for (std::size_t i = 0; i < n; ++i)
      if (auto saved = store->load(i)) {
        outputs[i] = std::move(*saved);
        done[i] = 1;
        ++reused;
      }
  if (reused && log)
    log("resumed: " + std::to_string(reused) + " of " + std::to_string(n) +
        " trials taken from the interrupted run");
  Progress progress = Progress::on_stderr(label, n, quiet);
  if (reused) progress.skip(reused);
  auto run_one = [&](std::size_t i) {
    TrialOutput out;
    try {
      out = plan.run_trial(i);
    } catch (const std::exception& e) {
      out = TrialOutput{};
      out.status = "error";
      out.error = one_line(e.what());
    }
    return out;
  };
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i)
    if (!done[i]) todo.push_back(i);
  if (plan.thread_safe()) {
    parallel_for(
        todo.size(), jobs,
        [&](std::size_t k) {
          outputs[todo[k]] = run_one(todo[k]);
          if (store) store->save(todo[k], outputs[todo[k]]);
        },
        &progress);
  } else {
    detail::run_in_worker_processes(todo, jobs, run_one, outputs, store, progress);
  }
  std::size_t failures = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (outputs[i].status == "ok") continue;
    ++failures;
    if (log && !done[i])
      log("trial " + std::to_string(i) + ": " + outputs[i].status + ": " + outputs[i].error);
  }
  progress.finish();

  const auto keys = plan.key_columns();
  TrialTables tables;
  std::vector<std::string> outer = keys;
  const auto inner = plan.inner_key_columns();
  outer.insert(outer.end(), inner.begin(), inner.end());
  tables.trials = make_table(outer, {"status", "error"}, plan.result_columns());
  tables.curves = make_table(keys, plan.curve_columns());
  tables.timings = make_table(keys, plan.timing_columns());
  const std::size_t n_results = plan.result_columns().size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<Cell> key = plan.trial_key(i);
    // [trial, key..., extra..., rest padded to `width`]: a failed trial's missing cells stay empty.
    auto row = [&](const std::vector<Cell>& extra, std::vector<Cell> rest, std::size_t width) {
      std::vector<Cell> r{static_cast<std::int64_t>(i)};
      r.insert(r.end(), key.begin(), key.end());
      r.insert(r.end(), extra.begin(), extra.end());
      rest.resize(width);
      r.insert(r.end(), rest.begin(), rest.end());
      return r;
    };
    const TrialOutput& out = outputs[i];
    if (out.rows.empty()) {
      std::vector<Cell> extra(inner.size());
      extra.emplace_back(out.status);
      extra.emplace_back(out.error);
      tables.trials.add_row(row(extra, out.results, n_results));
    }
    for (const auto& cells : out.rows) {
      if (cells.size() < inner.size())
        throw std::logic_error("a trial row is shorter than the inner key columns");
      std::vector<Cell> extra(cells.begin(),
                              cells.begin() + static_cast<std::ptrdiff_t>(inner.size()));
      extra.emplace_back(out.status);
      extra.emplace_back(out.error);
      tables.trials.add_row(row(
          extra,
          std::vector<Cell>(cells.begin() + static_cast<std::ptrdiff_t>(inner.size()), cells.end()),
          n_results));
    }
    for (const auto& c : out.curves) tables.curves.add_row(row({}, c, plan.curve_columns().size()));
    if (!out.timings.empty())
      tables.timings.add_row(row({}, out.timings, plan.timing_columns().size()));
    for (const auto& t : out.timing_rows)
      tables.timings.add_row(row({}, t, plan.timing_columns().size()));
  }
  if (log) log(std::to_string(n - failures) + " of " + std::to_string(n) + " trials ok");
  if (outputs_out) *outputs_out = std::move(outputs);
  return tables;
}

fs::path resolve_data_root(const fs::path& explicit_root) {
  if (!explicit_root.empty()) {
    if (!fs::is_directory(explicit_root))
      throw DataError("--data-root " + explicit_root.string() + ": not a directory");
    return fs::absolute(explicit_root);
  }
  if (const char* env = std::getenv("TABLETOP_DATA"); env && *env) {
    if (!fs::is_directory(env))
      throw DataError("TABLETOP_DATA=" + std::string(env) + ": not a directory");
    return fs::absolute(env);
  }
  const fs::path def = build_info().default_data_root;
  if (fs::is_directory(def)) return def;
  return {};
}

fs::path run_config(const RunRequest& req) {
  RunLog log(req.quiet);
  Manifest manifest;
  manifest.start_time = utc_now();
  manifest.command_line = req.command_line;
  const auto t0 = std::chrono::steady_clock::now();
  auto stage = [&](const std::string& name, std::chrono::steady_clock::time_point since) {
    manifest.stage_seconds.emplace_back(
        name, std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count());
  };

  if (!fs::exists(req.config)) throw ConfigError(req.config.string() + ": no such config file");
  const std::string study_name = read_config_study(req.config);
  const Study& study = find_study(study_name, req.config.string());
  const ParamSchema schema = config_schema(study);
  const Params params = resolve_params(schema, req.config, req.overrides);
  study.validate(params);
  if (req.jobs < 1) throw ConfigError("--jobs " + std::to_string(req.jobs) + ": must be >= 1");

  const std::string name = req.name.empty() ? req.config.stem().string() : req.name;
  if (name.find('/') != std::string::npos || name.empty() || name[0] == '.')
    throw ConfigError("--name '" + name + "': must be a plain directory name");
  const fs::path final_dir = req.out_dir / study.name() / name;
  if (fs::exists(final_dir) && !req.force)
    throw IoError(final_dir.string() +
                  ": the run directory exists; choose another --name or pass --force");

  RunEnv env;
  env.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  env.data_root = resolve_data_root(req.data_root);
  manifest.study = study.name();
  manifest.run_name = name;
  manifest.seed = env.seed;
  manifest.jobs = req.jobs;
  manifest.data_root = env.data_root.string();
  gp::use_single_threaded_blas();
  manifest.notes.emplace_back("blas", gp::blas_config());
  manifest.libraries = {{"ceres", gp::ceres_version()},
                        {"pcl", io::pcl_version()},
                        {"boost", BOOST_LIB_VERSION},
                        {"openblas", gp::blas_config()}};

  auto tp = std::chrono::steady_clock::now();
  const std::unique_ptr<StudyPlan> plan = study.plan(params, env);
  stage("plan", tp);

  // The finished trials of this run, kept until the run directory is committed (--resume).
  const std::string resolved_yaml = params.to_yaml(schema);
  const detail::CheckpointStore store(req.out_dir / study.name() / ("." + name + ".trials"),
                                      "study: " + study.name() + "\n" + resolved_yaml, req.resume,
                                      req.force);
  const GitState git = git_state(build_info().source_dir);
  const std::string code =
      git.commit.empty() ? build_info().version : git.commit + (git.dirty ? " (dirty)" : "");
  if (store.found()) {
    const std::string earlier = store.code();
    manifest.notes.emplace_back("resumed", std::to_string(store.found()) +
                                               " trial(s) from an interrupted run of " + earlier);
    if (earlier != code && earlier.find(code) == std::string::npos)
      log.line("warning: the interrupted run was built from " + earlier + ", this one from " +
               code + "; manifest.json records both");
  }
  store.set_code(code);

  RunDirectory run(final_dir, req.force);
  run.write("config.resolved.yaml", resolved_yaml);
  const std::size_t n = plan->num_trials();
  log.line("study " + study.name() + ", run " + name + ": " + std::to_string(n) + " trials on " +
           std::to_string(req.jobs) + " job(s)");

  tp = std::chrono::steady_clock::now();
  std::vector<TrialOutput> outputs;
  const TrialTables tables = run_trials(
      *plan, req.jobs, req.quiet, study.name(), [&](const std::string& l) { log.line(l); },
      &outputs, &store);
  stage("trials", tp);
  for (const auto& o : outputs)
    for (const auto& [path, content] : o.artifacts) run.write(path, content);
  run.write("trials.csv", tables.trials.to_csv());
  if (!plan->curve_columns().empty()) run.write("curves.csv", tables.curves.to_csv());
  if (!plan->timing_columns().empty()) run.write("timings.csv", tables.timings.to_csv());

  tp = std::chrono::steady_clock::now();
  write_report(
      study, params, tables, run.staging(),
      [&](const std::string& rel, const std::string& content) { run.write(rel, content); }, log,
      "Run `" + name + "` of config `" + req.config.string() + "`, seed " +
          std::to_string(env.seed) + ".");
  stage("report", tp);
  stage("total", t0);
  manifest.end_time = utc_now();
  run.write("manifest.json", manifest_json(manifest));
  log.line("results in " + final_dir.string());
  run.write("log.txt", log.text());
  run.commit();
  store.remove();
  return final_dir;
}

void report_run(const fs::path& run_dir, bool quiet) {
  RunLog log(quiet);
  const fs::path config = run_dir / "config.resolved.yaml";
  if (!fs::exists(config))
    throw DataError(run_dir.string() + ": not a run directory (no config.resolved.yaml)");
  const Study& study = find_study(read_config_study(config), config.string());
  const Params params = resolve_params(config_schema(study), config, {});
  TrialTables tables;
  tables.trials =
      Table::from_csv(read_file(run_dir / "trials.csv"), (run_dir / "trials.csv").string());
  if (fs::exists(run_dir / "curves.csv"))
    tables.curves =
        Table::from_csv(read_file(run_dir / "curves.csv"), (run_dir / "curves.csv").string());
  if (fs::exists(run_dir / "timings.csv"))
    tables.timings =
        Table::from_csv(read_file(run_dir / "timings.csv"), (run_dir / "timings.csv").string());
  write_report(
      study, params, tables, run_dir,
      [&](const std::string& rel, const std::string& content) {
        write_file_atomic(run_dir / rel, content);
      },
      log, "Report re-derived from `" + run_dir.string() + "/trials.csv`.");
}

int compare_runs(const fs::path& a, const fs::path& b, const CompareOptions& options,
                 std::ostream& out) {
  for (const auto& dir : {a, b})
    if (!fs::is_directory(dir / "tables"))
      throw DataError(dir.string() + ": not a run directory (no tables/)");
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

void list_studies(const fs::path& experiments_dir, std::ostream& out) {
  for (const auto& s : registry()) {
    out << s->name() << "  " << s->title() << "\n";
    const fs::path dir = experiments_dir / s->name();
    std::vector<std::string> configs;
    if (fs::is_directory(dir))
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".yaml") configs.push_back(e.path().string());
    std::sort(configs.begin(), configs.end());
    for (const auto& c : configs) out << "  " << c << "\n";
  }
}

void describe_study(const std::string& name, std::ostream& out, bool markdown) {
  const Study& s = find_study(name, "describe");
  const ParamSchema schema = config_schema(s);
  if (markdown) {
    out << "# Configuration of `" << s.name() << "`\n\n"
        << s.title() << "\n\nGenerated by `tabletop describe " << s.name()
        << " --markdown`; every key of a config, with its type, default and allowed values.\n\n"
        << "| key | type | default | allowed | applies when | description |\n"
        << "|---|---|---|---|---|---|\n";
    for (const auto& spec : schema.specs()) {
      out << "| `" << spec.key << "` | " << to_string(spec.type) << " | `"
          << format_value(spec.default_value) << "` | " << spec.constraint() << " | "
          << (spec.active_if_key.empty()
                  ? ""
                  : "`" + spec.active_if_key + ": " + spec.active_if_value + "`")
          << " | " << spec.doc << " |\n";
    }
    return;
  }
  out << s.name() << ": " << s.title() << "\n\n";
  for (const auto& spec : schema.specs()) {
    out << spec.key << "  (" << to_string(spec.type) << ", default "
        << format_value(spec.default_value);
    const std::string c = spec.constraint();
    if (!c.empty()) out << ", " << c;
    if (!spec.active_if_key.empty())
      out << ", only when " << spec.active_if_key << " is " << spec.active_if_value;
    out << ")\n    " << spec.doc << "\n";
  }
}

}  // namespace tabletop::studies
