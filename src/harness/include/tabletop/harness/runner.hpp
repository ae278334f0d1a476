#pragma once
// The harness: run a config into a run directory, re-derive a run's report, compare two runs.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tabletop/harness/registry.hpp"
#include "tabletop/harness/study.hpp"

namespace tabletop::harness {

/// Optional limits per trial (as OMPL's benchmark has). With either, every trial runs in a
/// worker process: a trial over its time is killed (status "timeout"), one whose allocations
/// pass the memory limit stops (status "memory_limit"); neither is kept for --resume.
struct TrialLimits {
  double timeout_s = 0;       // wall time per trial [s]; 0: none
  std::size_t memory_mb = 0;  // address space a trial may add to the loaded program [MiB]; 0: none
  bool any() const { return timeout_s > 0 || memory_mb > 0; }
};

/// `--shard K/N` (1 <= K <= N): a run of only the trials of shard K of N. Trial i belongs to shard
/// (i mod N) + 1: interleaved, so each shard gets every N-th trial of each scene, method and
/// setting alike, and shards cost about the same when trials differ in cost.
struct ShardSpec {
  int index = 0, count = 0;  // K and N; count 0: the whole run
  bool any() const { return count > 0; }
  bool has(std::size_t trial) const {
    return !any() || static_cast<int>(trial % static_cast<std::size_t>(count)) + 1 == index;
  }
};
/// Parses "K/N"; ConfigError naming --shard and the text otherwise.
ShardSpec parse_shard(const std::string& text);

struct RunRequest {
  std::filesystem::path config;
  std::vector<std::string> overrides;  // key=value
  std::filesystem::path out_dir = "results";
  std::string name;  // default: the config file's stem
  int jobs = 1;
  bool force = false;   // replace an existing run directory; discard an interrupted run's trials
  bool resume = false;  // continue an interrupted run: reuse the trials it finished
  std::filesystem::path data_root;  // empty: $TABLETOP_DATA, else the default when it exists
  std::string command_line;
  bool quiet = false;  // no progress lines
  TrialLimits limits;
  bool no_memory_check = false;  // run even when the memory estimate exceeds the machine's
  ShardSpec shard;  // a shard: its trials into <out>/<study>/<name>.shard-K-of-N/, no tables
  std::vector<std::string> sweeps;  // --sweep key=v1,v2,...: run_sweep
  /// The folder the run directory goes in instead of <out_dir>/<study>: a sweep's runs, a merge
  /// beside its shards. Empty: <out_dir>/<study>.
  std::filesystem::path root_dir;
  /// `tabletop score`: the outside method, and the bundle its predictions were made from.
  std::optional<ExternalMethod> external;
  std::filesystem::path bundle;
};

/// One swept key and its values (YAML, as --set takes them), in the order given.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};
/// One run of a sweep: its name ("key=value+key2=value2", the values reduced to letters, digits,
/// '.', '-' and '_'), its overrides and its values in the axes' order.
struct SweepRun {
  std::string name;
  std::vector<std::string> overrides, values;
};
/// Parses --sweep key=v1,v2,... (commas inside [], {} or quotes do not split); ConfigError for
/// a malformed spec, a key swept twice or also given by --set, a value twice.
std::vector<SweepAxis> parse_sweeps(const std::vector<std::string>& specs,
                                    const std::vector<std::string>& overrides);
/// The cartesian product, the last axis varying fastest; ConfigError when two names collide.
std::vector<SweepRun> expand_sweep(const std::vector<SweepAxis>& axes);
/// Runs every combination of request.sweeps as its own run (with request.shard: its shard) in
/// <out>/<study>/<name>/ (name default: "<config stem>-sweep") and writes index.csv there (run
/// name, then one column per swept key). Every combination's config is resolved first: a bad
/// key or value is the usual one-line ConfigError and nothing runs. Existing runs are an
/// IoError unless --resume (they are skipped) or --force. Returns the sweep folder.
std::filesystem::path run_sweep(const Registry& registry, const RunRequest& request);

/// The memory this process may use: the smaller of the physical memory and the cgroup's limit
/// (memory.max), in bytes; 0 when unknown.
double machine_memory_bytes();

/// Runs the study; returns the final run directory (a shard's directory with request.shard). Bad
/// input throws tabletop::Error before anything is written.
std::filesystem::path run_config(const Registry& registry, const RunRequest& request);

/// `tabletop merge`: shard directories of one run into its ordinary run directory.
struct MergeRequest {
  std::vector<std::filesystem::path> shards;
  std::filesystem::path out_dir;  // empty: beside the shards; else <out_dir>/<study>/<name>
  std::string name;               // empty: the shards' run name
  bool force = false;
  std::filesystem::path data_root;
  std::string command_line;
  bool quiet = false;
};

/// Checks that the shards are of one config (study, resolved values, seed) and together hold
/// every trial exactly once, then writes the run directory an unsharded run of that config writes
/// (the same trials.csv, curves.csv, tables, figures and report; manifest.json lists every
/// shard's host and build). A missing, repeated, foreign, unfinished or damaged shard is a
/// DataError naming it, before anything is written. Returns the run directory.
std::filesystem::path merge_shards(const Registry& registry, const MergeRequest& request);

/// `tabletop slurm`: a run as a Slurm job array, one task per shard, and a merge job.
struct SlurmRequest {
  RunRequest run;  // config, overrides, out, name, data root, limits, force; jobs 0: cpus_per_task
  int shards = 0;
  std::string partition, time, mem;  // sbatch's --partition, --time, --mem (empty: its default)
  int cpus_per_task = 1;
  bool dry_run = false;  // print the scripts, submit nothing, write nothing
};
struct SlurmSubmission {
  std::string array_job, merge_job;  // the job ids (empty on a dry run)
  std::filesystem::path scripts_dir, run_dir;
  std::string array_script, merge_script;
};
/// Resolves the config (ConfigError before anything is queued), writes
/// <out>/<study>/<name>.slurm/{shards.sbatch,merge.sbatch} and submits them with sbatch, the merge
/// with --dependency=afterok on the array. Each task runs `tabletop run CONFIG --shard K/N
/// --resume` (a task whose shard is already finished exits 0), so resubmitting a failed task
/// (`sbatch --array=K shards.sbatch`) and then merge.sbatch completes the run. Prints the job
/// ids and where the run directory will be.
SlurmSubmission submit_slurm(const Registry& registry, const SlurmRequest& request,
                             std::ostream& out);

/// `tabletop summarize`: the headline metric of runs and sweeps side by side.
struct SummarizeRequest {
  std::vector<std::filesystem::path> inputs;  // run directories and sweep folders
  std::filesystem::path out_dir = "results/summary";
  bool force = false;  // replace an existing summary
  bool quiet = false;
};
/// For every run (a sweep folder stands for the runs of its index.csv that exist), the study's
/// headline metric per method: n, mean and 95% interval over the ok trials. Writes
/// summary.csv, summary.md and one figure per study and metric (figures/<study>-<metric>.png)
/// into out_dir, assembled in staging and committed whole. DataError for an argument that is
/// neither a run nor a sweep (a shard: merge it first). Returns out_dir.
std::filesystem::path summarize_runs(const Registry& registry, const SummarizeRequest& request);

/// `tabletop export`: what an outside method may see of every trial of a config.
struct ExportRequest {
  RunRequest run;  // config, overrides, data root, quiet, force (replace `out`)
  std::filesystem::path out;
  std::vector<std::string> predictions_of;  // built-in methods whose predictions to write too
};
/// Writes the bundle `out`: bundle.json (study, config identity, seed, build, every unit with
/// its key and its files' sizes and SHA-256), config.resolved.yaml, units/<id>/..., and with
/// predictions_of, predictions/<method>/<id>/... in the format `score` reads. Assembled in
/// staging and committed whole. ConfigError when the study cannot be exported. Returns `out`.
std::filesystem::path export_bundle(const Registry& registry, const ExportRequest& request);

/// `tabletop agent`: serves the protocol of an interactive study (`score --agent`) on standard
/// input and output with one of its built-in methods: a reference agent, and a check that the
/// protocol carries everything the built-in method uses.
void serve_agent(const Registry& registry, const RunRequest& request, const std::string& method);

/// Finished trials kept across an interrupted run (the harness keeps one per run, see --resume).
class TrialStore {
 public:
  virtual ~TrialStore() = default;
  virtual std::optional<TrialOutput> load(std::size_t trial) const = 0;
  virtual void save(std::size_t trial, const TrialOutput& out) const = 0;
  /// The log line of a run that took `reused` of its `n` trials from the store.
  virtual std::string reused_line(std::size_t reused, std::size_t n) const {
    return "resumed: " + std::to_string(reused) + " of " + std::to_string(n) +
           " trials taken from the interrupted run";
  }
};

/// Runs every trial of `plan` on `jobs` threads (progress on stderr unless quiet) and assembles
/// trials.csv, curves.csv and timings.csv in trial order. A trial that throws is recorded with
/// status "error" and its message; the others go on. `outputs` (optional) receives each trial's
/// output (for its artifacts). With a `store`, a trial it holds is taken from it instead of run,
/// and every trial run is saved to it as soon as it finishes. `limits` (optional): see
/// TrialLimits.
TrialTables run_trials(const StudyPlan& plan, int jobs, bool quiet, const std::string& label,
                       const std::function<void(const std::string&)>& log,
                       std::vector<TrialOutput>* outputs = nullptr,
                       const TrialStore* store = nullptr, const TrialLimits& limits = {});

/// Rewrites tables/, timing/, figures/ and report.md of a run from its trial tables.
void report_run(const Registry& registry, const std::filesystem::path& run_dir, bool quiet = false);

struct CompareOptions {
  double rtol = 1e-9, atol = 1e-12;
};
/// Prints the metrics of two runs side by side; returns the number of values that differ
/// beyond tolerance (or are missing on one side).
int compare_runs(const std::filesystem::path& a, const std::filesystem::path& b,
                 const CompareOptions& options, std::ostream& out);
/// `compare --summary`: the study's headline metric (Study::headline_metric) of two runs side by
/// side per method - trials, means, B - A - and, over the trials both runs share (same key
/// columns but the method's), the number where B is better and an exact Wilcoxon signed-rank
/// p-value. Both runs must be of one study with the same headline metric (DataError otherwise).
void compare_summary(const Registry& registry, const std::filesystem::path& a,
                     const std::filesystem::path& b, std::ostream& out);

/// The data root: explicit, else $TABLETOP_DATA, else the build's default when it exists.
std::filesystem::path resolve_data_root(const std::filesystem::path& explicit_root);

/// `tabletop list` and `tabletop describe` output.
void list_studies(const Registry& registry, const std::filesystem::path& experiments_dir,
                  std::ostream& out);
/// Plain text, or a Markdown table (the docs/config/ pages).
void describe_study(const Registry& registry, const std::string& name, std::ostream& out,
                    bool markdown = false);

}  // namespace tabletop::harness
