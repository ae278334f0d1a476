#pragma once
// The steps of a run that `tabletop run`, `run --shard` and `merge` share (internal to the
// harness): resolving the config into a plan, and turning the trials' outputs into the run
// directory.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "checkpoint.hpp"
#include "report.hpp"

#include "tabletop/core/params.hpp"
#include "tabletop/core/provenance.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/harness/registry.hpp"
#include "tabletop/harness/runner.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::harness::detail {

/// A config file resolved strictly (with `--set` overrides) and validated by its study.
struct ResolvedConfig {
  const Study* study = nullptr;
  ParamSchema schema;
  Params params;
};
/// ConfigError for a missing file, an unknown study, or any problem of the values.
ResolvedConfig resolve_config(const Registry& registry, const std::filesystem::path& config,
                              const std::vector<std::string>& overrides);
/// The run (or sweep) name, `name` or else `default_name`; ConfigError unless it is a plain
/// directory name.
std::string run_name(const std::string& name, const std::string& default_name);

/// A config resolved into its study's plan, before any trial runs.
struct PreparedRun {
  const Study* study = nullptr;
  ParamSchema schema;
  Params params;
  std::string name;            // the run's name (a shard's is the run it belongs to)
  std::string dir_name;        // name, or name.shard-K-of-N for a shard
  std::filesystem::path root;  // <out>/<study>
  std::string resolved_yaml;   // config.resolved.yaml
  RunEnv env;
  Manifest manifest;  // started: times, seed, data root, the registry's notes
  std::unique_ptr<StudyPlan> plan;
  std::string estimate;  // the log line's memory estimate ("" when none)
  std::chrono::steady_clock::time_point t0;

  std::filesystem::path final_dir() const { return root / dir_name; }
  /// What a bundle is tied to: the study and every resolved value.
  std::string config_identity() const { return "study: " + study->name() + "\n" + resolved_yaml; }
  /// What a resumable store and a shard are tied to: the config and an outside method scored.
  std::string identity() const {
    if (!env.external) return config_identity();
    return config_identity() + "external: " + env.external->name + " from " +
           env.external->predictions.string() + "\n";
  }
  void stage(const std::string& what, std::chrono::steady_clock::time_point since);
};

/// Resolves req.config (strictly) and builds the plan; checks the name and, unless req.force,
/// that the run directory does not exist; refuses a plan whose memory estimate exceeds the
/// machine's. Nothing is written.
PreparedRun prepare_run(const Registry& registry, const RunRequest& req, RunLog& log);

/// Writes the run directory from all trials' outputs and tables (artifacts, trials.csv,
/// curves.csv, timings.csv, tables, figures, report.md, manifest.json, log.txt) into `run`'s
/// staging directory; the caller commits. `config_shown` is the config named in the report.
/// Returns the headline table (write_report). Input files the manifest already lists are not
/// listed twice.
std::string write_run(PreparedRun& run_info, const RunDirectory& run,
                      std::vector<TrialOutput>& outputs, TrialTables& tables, RunLog& log,
                      const std::string& config_shown);
/// The end of a run on stderr: the headline table, the time, where the report is.
void print_summary(const RunRequest& req, const PreparedRun& p, const std::string& headline,
                   const RunLog& log);
/// A run none of whose trials succeeded is kept (its errors are in trials.csv) but is not a
/// success: DataError with the first error.
void refuse_all_failed(const std::vector<TrialOutput>& outputs,
                       const std::filesystem::path& final_dir);
/// The one line an interrupted run ends with: how far it got and how to continue.
std::string interrupted_message(int sig, std::size_t kept, std::size_t n, const RunRequest& req);
/// `run --shard`: runs the shard's trials (kept in `store` as they finish) and commits the shard
/// directory: trials/trial-<i>.json, config.resolved.yaml, shard.json, log.txt.
std::filesystem::path run_shard(PreparedRun& p, const RunRequest& req, const CheckpointStore& store,
                                RunLog& log);

/// `score`: checks the bundle (of this config, with the plan's units) and the predictions
/// (every unit's files read and checked by the plan, no file left over); DataError naming the
/// file otherwise. Adds the method and the bundle to the manifest's notes.
void check_external(PreparedRun& p, const RunRequest& req);

/// A sweep resolved: its axes, runs, name, study and folder.
struct SweepPlan {
  std::vector<SweepAxis> axes;
  std::vector<SweepRun> runs;
  std::string name, study;
  std::filesystem::path dir;
};
/// Parses and expands request.sweeps and resolves every run's config (ConfigError, naming the
/// sweep run, before anything runs or is written).
SweepPlan plan_sweep(const Registry& registry, const RunRequest& request);
/// index.csv: run, then one column per swept key.
std::string sweep_index_csv(const SweepPlan& plan);

/// "<name>.shard-K-of-N".
std::string shard_dir_name(const std::string& name, const ShardSpec& shard);

}  // namespace tabletop::harness::detail
