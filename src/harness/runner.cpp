// Running a config: strict resolution, the trials (threads or worker processes, resumable), and
// the run directory assembled in staging and committed only when complete.
#include "tabletop/harness/runner.hpp"

#include "checkpoint.hpp"
#include "worker_processes.hpp"

#include "report.hpp"
#include "run_steps.hpp"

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
  if (reused && log) log(store->reused_line(reused, n));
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
      log("trial " + std::to_string(plan.trial_number(i)) + ": " + outputs[i].status + ": " +
          outputs[i].error);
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

namespace detail {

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

// The one line an interrupted run ends with: how far it got and how to continue.
std::string interrupted_message(int sig, std::size_t kept, std::size_t n, const RunRequest& req) {
  std::string again =
      req.command_line.empty() ? "tabletop run " + req.config.string() : req.command_line;
  if (again.find(" --resume") == std::string::npos) again += " --resume";
  return "interrupted by " + signal_name(sig) + ": " + std::to_string(kept) + " of " +
         std::to_string(n) + " trials finished and kept; continue with: " + again;
}

void PreparedRun::stage(const std::string& what, std::chrono::steady_clock::time_point since) {
  manifest.stage_seconds.emplace_back(
      what, std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count());
}

std::string shard_dir_name(const std::string& name, const ShardSpec& shard) {
  return name + ".shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
}

ResolvedConfig resolve_config(const Registry& registry, const fs::path& config,
                              const std::vector<std::string>& overrides) {
  if (!fs::exists(config)) throw ConfigError(config.string() + ": no such config file");
  ResolvedConfig r;
  r.study = &registry.find(read_config_study(config), config.string());
  r.schema = config_schema(*r.study);
  r.params = resolve_params(r.schema, config, overrides);
  r.study->validate(r.params);
  return r;
}

std::string run_name(const std::string& name, const std::string& default_name) {
  std::string n = name.empty() ? default_name : name;
  if (n.find('/') != std::string::npos || n.empty() || n[0] == '.')
    throw ConfigError("--name '" + n + "': must be a plain directory name");
  return n;
}

PreparedRun prepare_run(const Registry& registry, const RunRequest& req, RunLog& log) {
  PreparedRun p;
  p.t0 = std::chrono::steady_clock::now();
  p.manifest.start_time = utc_now();
  p.manifest.command_line = req.command_line;
  ResolvedConfig config = resolve_config(registry, req.config, req.overrides);
  p.study = config.study;
  p.schema = std::move(config.schema);
  p.params = std::move(config.params);
  if (req.jobs < 1) throw ConfigError("--jobs " + std::to_string(req.jobs) + ": must be >= 1");

  p.name = run_name(req.name, req.config.stem().string());
  p.dir_name = req.shard.any() ? shard_dir_name(p.name, req.shard) : p.name;
  p.root = req.root_dir.empty() ? req.out_dir / p.study->name() : req.root_dir;
  if (fs::exists(p.final_dir()) && !req.force)
    throw IoError(p.final_dir().string() + ": the " + (req.shard.any() ? "shard" : "run") +
                  " directory exists; choose another --name or pass --force");

  p.env.seed = static_cast<std::uint64_t>(p.params.get_int("seed"));
  p.env.data_root = resolve_data_root(req.data_root);
  p.env.external = req.external;
  p.manifest.study = p.study->name();
  p.manifest.run_name = p.name;
  p.manifest.seed = p.env.seed;
  p.manifest.jobs = req.jobs;
  p.manifest.data_root = p.env.data_root.string();
  registry.prepare_run(p.manifest);
  if (req.limits.any())
    p.manifest.notes.emplace_back(
        "trial_limits", "timeout " + std::to_string(req.limits.timeout_s) + " s, memory " +
                            std::to_string(req.limits.memory_mb) + " MiB (0: none)");
  clear_noted_inputs();  // the readers note every file from here on (manifest.inputs)

  const auto tp = std::chrono::steady_clock::now();
  p.plan = plan_with_heartbeat(*p.study, p.params, p.env, log);
  p.stage("plan", tp);
  check_interrupt();
  p.estimate = check_memory(*p.plan, p.params, req);
  p.resolved_yaml = p.params.to_yaml(p.schema);
  if (req.external) check_external(p, req);
  return p;
}

std::string write_run(PreparedRun& p, const RunDirectory& run, std::vector<TrialOutput>& outputs,
                      TrialTables& tables, RunLog& log, const std::string& config_shown) {
  run.write("config.resolved.yaml", p.resolved_yaml);
  for (const auto& o : outputs)
    for (const auto& [path, content] : o.artifacts) run.write(path, content);
  tables.dir = run.staging();
  tables.seed = p.env.seed;
  run.write("trials.csv", tables.trials.to_csv());
  if (!p.plan->curve_columns().empty()) run.write("curves.csv", tables.curves.to_csv());
  if (!p.plan->timing_columns().empty()) run.write("timings.csv", tables.timings.to_csv());

  const auto tp = std::chrono::steady_clock::now();
  std::string headline = write_report(
      *p.study, p.params, tables, run.staging(),
      [&](const std::string& rel, const std::string& content) { run.write(rel, content); }, log,
      "Run `" + p.name + "` of config `" + config_shown + "`, seed " + std::to_string(p.env.seed) +
          ".");
  p.stage("report", tp);
  p.stage("total", p.t0);
  p.manifest.end_time = utc_now();
  for (InputFile& f : inputs_read(p.env.data_root)) {
    const bool listed = std::any_of(p.manifest.inputs.begin(), p.manifest.inputs.end(),
                                    [&](const InputFile& g) { return g.path == f.path; });
    if (!listed) p.manifest.inputs.push_back(std::move(f));
  }
  p.manifest.plot_script = plot_script().string();
  run.write("manifest.json", manifest_json(p.manifest));
  log.line("results in " + p.final_dir().string());
  run.write("log.txt", log.text());
  return headline;
}

void print_summary(const RunRequest& req, const PreparedRun& p, const std::string& headline,
                   const RunLog& log) {
  if (req.quiet || headline.empty()) return;
  std::cerr << "\n"
            << headline << "\n"
            << p.study->name() << " " << p.name << ": " << format_duration(log.seconds())
            << "; report: " << (p.final_dir() / "report.md").string() << "\n";
}

}  // namespace detail

fs::path run_config(const Registry& registry, const RunRequest& req) {
  RunLog log(req.quiet);
  const InterruptScope interrupts;  // SIGINT / SIGTERM: stop cleanly, keep finished trials
  detail::PreparedRun p = detail::prepare_run(registry, req, log);
  // One run of this name at a time: the lock is held until this process (and its workers) end.
  const RunLock lock(p.root / ("." + p.dir_name + ".lock"), p.final_dir());

  // The finished trials of this run, kept until the run directory is committed (--resume).
  const detail::CheckpointStore store(p.root / ("." + p.dir_name + ".trials"), p.identity(),
                                      req.resume, req.force);
  const std::string code = build_code();
  if (store.found()) {
    const std::string earlier = store.code();
    p.manifest.notes.emplace_back("resumed", std::to_string(store.found()) +
                                                 " trial(s) from an interrupted run of " + earlier);
    if (earlier != code && earlier.find(code) == std::string::npos)
      log.line("warning: the interrupted run was built from " + earlier + ", this one from " +
               code + "; manifest.json records both");
  }
  store.set_code(code);
  if (req.shard.any()) return detail::run_shard(p, req, store, log);

  RunDirectory run(p.final_dir(), req.force);
  const std::size_t n = p.plan->num_trials();
  log.line("study " + p.study->name() + ", run " + p.name + ": " + std::to_string(n) +
           " trials on " + std::to_string(req.jobs) + " job(s)" + p.estimate);
  const auto tp = std::chrono::steady_clock::now();
  std::vector<TrialOutput> outputs;
  TrialTables tables;
  try {
    tables = run_trials(
        *p.plan, req.jobs, req.quiet, p.study->name(), [&](const std::string& l) { log.line(l); },
        &outputs, &store, req.limits);
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal(), detail::interrupted_message(e.signal(), store.count(), n, req));
  }
  p.stage("trials", tp);
  const std::string headline = detail::write_run(p, run, outputs, tables, log, req.config.string());
  if (const int sig = interrupt_signal())  // during the report: the trials are all kept
    throw Interrupted(sig, detail::interrupted_message(sig, store.count(), n, req));
  run.commit();
  store.remove();
  detail::refuse_all_failed(outputs, p.final_dir());
  detail::print_summary(req, p, headline, log);  // the headline table, the time, the report
  return p.final_dir();
}

}  // namespace tabletop::harness
