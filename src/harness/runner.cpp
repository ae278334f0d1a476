// Running a config: strict resolution, the trials (threads or worker processes, resumable), and
// the run directory assembled in staging and committed only when complete.
#include "tabletop/harness/runner.hpp"

#include "checkpoint.hpp"
#include "worker_processes.hpp"

#include "report.hpp"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <optional>

#include "tabletop/core/error.hpp"
#include "tabletop/core/interrupt.hpp"
#include "tabletop/core/parallel.hpp"
#include "tabletop/core/progress.hpp"
#include "tabletop/core/provenance.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/harness/registry.hpp"
#include "tabletop/harness/study.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness {
namespace {

// A slow stage (a plan that reads or makes data, a long trial, the figures) writes a line at
// least this often.
constexpr double kHeartbeatS = 30.0;

std::unique_ptr<StudyPlan> plan_with_heartbeat(const Study& study, const Params& params,
                                               const RunEnv& env, detail::RunLog& log) {
  const Heartbeat still(kHeartbeatS, [&](double s) {
    log.line("preparing the trials (reading data, making scenes): " + format_duration(s));
  });
  return study.plan(params, env);
}

using detail::one_line;
using detail::RunLog;

Table make_table(const std::vector<std::string>& a, const std::vector<std::string>& b,
                 const std::vector<std::string>& c = {}) {
  std::vector<std::string> cols{"trial"};
  cols.insert(cols.end(), a.begin(), a.end());
  cols.insert(cols.end(), b.begin(), b.end());
  cols.insert(cols.end(), c.begin(), c.end());
  return Table(cols);
}

// A run none of whose trials succeeded is kept (its errors are in trials.csv) but is not a
// success: exit status 2 with the first error.
void refuse_all_failed(const std::vector<TrialOutput>& outputs, const fs::path& final_dir) {
  const auto ok = std::count_if(outputs.begin(), outputs.end(),
                                [](const TrialOutput& o) { return o.status == "ok"; });
  if (outputs.empty() || ok > 0) return;
  const TrialOutput& first = outputs.front();
  throw DataError("all " + std::to_string(outputs.size()) +
                  " trials failed (trial 0: " + first.status + ": " + first.error +
                  "); their errors are in " + (final_dir / "trials.csv").string());
}

// Every input file the readers noted, with paths under the data root made relative to it.
std::vector<InputFile> inputs_read(const fs::path& data_root) {
  std::vector<InputFile> inputs = describe_noted_inputs();
  if (data_root.empty()) return inputs;
  const fs::path root = fs::absolute(data_root).lexically_normal();
  for (InputFile& f : inputs) {
    const fs::path rel = fs::path(f.path).lexically_relative(root);
    if (!rel.empty() && *rel.begin() != "..") f.path = rel.string();
  }
  return inputs;
}

std::string gib_text(double bytes) {
  char buf[32];
  if (bytes >= 1024.0 * 1024 * 1024)
    std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / (1024.0 * 1024 * 1024));
  else
    std::snprintf(buf, sizeof buf, "%.0f MiB", bytes / (1024.0 * 1024));
  return buf;
}

// The plan's memory estimate against the machine: refused (on the driving key) when the jobs
// running at once would need more than there is, unless --no-memory-check. Returns the log
// line's addition ("; estimated peak memory ... per trial").
std::string check_memory(const StudyPlan& plan, const Params& params, const RunRequest& req) {
  const std::optional<MemoryEstimate> e = plan.memory_estimate();
  if (!e) return "";
  const double at_once =
      e->bytes * static_cast<double>(std::min<std::size_t>(
                     static_cast<std::size_t>(std::max(1, req.jobs)), plan.num_trials()));
  const double machine = machine_memory_bytes();
  if (!req.no_memory_check && machine > 0 && at_once > machine)
    params.fail(e->key, "the estimated peak memory, " + gib_text(e->bytes) + " per trial x " +
                            std::to_string(req.jobs) + " job(s) (" + e->basis +
                            "), exceeds this machine's " + gib_text(machine) + "; lower " + e->key +
                            " or --jobs, or pass --no-memory-check to run anyway");
  return "; estimated peak memory " + gib_text(e->bytes) + " per trial (" + e->basis + ")";
}

// The one line an interrupted run ends with: how far it got and how to continue.
std::string interrupted_message(int sig, const detail::CheckpointStore& store, std::size_t n,
                                const RunRequest& req) {
  std::string again =
      req.command_line.empty() ? "tabletop run " + req.config.string() : req.command_line;
  if (again.find(" --resume") == std::string::npos) again += " --resume";
  return "interrupted by " + signal_name(sig) + ": " + std::to_string(store.count()) + " of " +
         std::to_string(n) + " trials finished and kept; continue with: " + again;
}

}  // namespace

TrialTables run_trials(const StudyPlan& plan, int jobs, bool quiet, const std::string& label,
                       const std::function<void(const std::string&)>& log,
                       std::vector<TrialOutput>* outputs_out, const TrialStore* store,
                       const TrialLimits& limits) {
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
  // Trials that take minutes: the progress line still moves (elapsed time) while none finishes.
  const Heartbeat still(kHeartbeatS, [&](double) { progress.beat(kHeartbeatS); });
  auto run_one = [&](std::size_t i) {
    TrialOutput out;
    try {
      out = plan.run_trial(i);
    } catch (const Interrupted&) {
      throw;  // not the trial's failure: the run stops, the trial reruns on --resume
    } catch (const std::bad_alloc&) {
      out = TrialOutput{};
      out.status = limits.memory_mb ? "memory_limit" : "error";
      out.error = limits.memory_mb ? "needed more than --trial-memory " +
                                         std::to_string(limits.memory_mb) + " MiB"
                                   : "out of memory (std::bad_alloc)";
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
  if (plan.thread_safe() && !limits.any()) {
    parallel_for(
        todo.size(), jobs,
        [&](std::size_t k) {
          check_interrupt();
          outputs[todo[k]] = run_one(todo[k]);
          if (store) store->save(todo[k], outputs[todo[k]]);
        },
        &progress);
  } else {
    detail::run_in_worker_processes(todo, jobs, run_one, outputs, store, progress, limits);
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
    if (!out.row_status.empty() && out.row_status.size() != out.rows.size())
      throw std::logic_error("a trial's row_status does not match its rows");
    for (std::size_t k = 0; k < out.rows.size(); ++k) {
      const auto& cells = out.rows[k];
      if (cells.size() < inner.size())
        throw std::logic_error("a trial row is shorter than the inner key columns");
      std::vector<Cell> extra(cells.begin(),
                              cells.begin() + static_cast<std::ptrdiff_t>(inner.size()));
      const bool own = out.status == "ok" && !out.row_status.empty();
      extra.emplace_back(own ? out.row_status[k].first : out.status);
      extra.emplace_back(own ? out.row_status[k].second : out.error);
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

double machine_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  double bytes = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0;
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (cgroup >> limit && !limit.empty() &&
      limit.find_first_not_of("0123456789") == std::string::npos) {
    const double c = std::stod(limit);
    if (c > 0 && (bytes == 0 || c < bytes)) bytes = c;
  }
  return bytes;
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
  return resources().default_data_root;  // empty when none is found
}

fs::path run_config(const Registry& registry, const RunRequest& req) {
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
  const Study& study = registry.find(study_name, req.config.string());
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
  registry.prepare_run(manifest);
  if (req.limits.any())
    manifest.notes.emplace_back("trial_limits",
                                "timeout " + std::to_string(req.limits.timeout_s) + " s, memory " +
                                    std::to_string(req.limits.memory_mb) + " MiB (0: none)");
  clear_noted_inputs();  // the readers note every file from here on (manifest.inputs)

  const InterruptScope interrupts;  // SIGINT / SIGTERM: stop cleanly, keep finished trials
  auto tp = std::chrono::steady_clock::now();
  const std::unique_ptr<StudyPlan> plan = plan_with_heartbeat(study, params, env, log);
  stage("plan", tp);
  check_interrupt();
  const std::string estimate = check_memory(*plan, params, req);
  // One run of this name at a time: the lock is held until this process (and its workers) end.
  const RunLock lock(req.out_dir / study.name() / ("." + name + ".lock"), final_dir);

  // The finished trials of this run, kept until the run directory is committed (--resume).
  const std::string resolved_yaml = params.to_yaml(schema);
  const detail::CheckpointStore store(req.out_dir / study.name() / ("." + name + ".trials"),
                                      "study: " + study.name() + "\n" + resolved_yaml, req.resume,
                                      req.force);
  const std::string code = build_code();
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
           std::to_string(req.jobs) + " job(s)" + estimate);

  tp = std::chrono::steady_clock::now();
  std::vector<TrialOutput> outputs;
  TrialTables tables;
  try {
    tables = run_trials(
        *plan, req.jobs, req.quiet, study.name(), [&](const std::string& l) { log.line(l); },
        &outputs, &store, req.limits);
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal(), interrupted_message(e.signal(), store, n, req));
  }
  stage("trials", tp);
  for (const auto& o : outputs)
    for (const auto& [path, content] : o.artifacts) run.write(path, content);
  tables.dir = run.staging();
  run.write("trials.csv", tables.trials.to_csv());
  if (!plan->curve_columns().empty()) run.write("curves.csv", tables.curves.to_csv());
  if (!plan->timing_columns().empty()) run.write("timings.csv", tables.timings.to_csv());

  tp = std::chrono::steady_clock::now();
  const std::string headline = detail::write_report(
      study, params, tables, run.staging(),
      [&](const std::string& rel, const std::string& content) { run.write(rel, content); }, log,
      "Run `" + name + "` of config `" + req.config.string() + "`, seed " +
          std::to_string(env.seed) + ".");
  stage("report", tp);
  stage("total", t0);
  manifest.end_time = utc_now();
  manifest.inputs = inputs_read(env.data_root);
  manifest.plot_script = detail::plot_script().string();
  run.write("manifest.json", manifest_json(manifest));
  log.line("results in " + final_dir.string());
  run.write("log.txt", log.text());
  if (const int sig = interrupt_signal())  // during the report: the trials are all kept
    throw Interrupted(sig, interrupted_message(sig, store, n, req));
  run.commit();
  store.remove();
  refuse_all_failed(outputs, final_dir);
  // The one-screen summary: the headline table, the time, where the report is.
  if (!req.quiet && !headline.empty())
    std::cerr << "\n"
              << headline << "\n"
              << study.name() << " " << name << ": " << format_duration(log.seconds())
              << "; report: " << (final_dir / "report.md").string() << "\n";
  return final_dir;
}

}  // namespace tabletop::harness
