// The `tabletop` command: run experiment configs (whole or as shards), merge shards, list and
// describe studies, re-derive reports, compare runs. Bad input prints one line and exits 2;
// `compare` exits 1 when runs differ.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/interrupt.hpp"
#include "tabletop/core/provenance.hpp"
#include "tabletop/harness/runner.hpp"
#include "tabletop/studies/registry.hpp"

namespace fs = std::filesystem;
using namespace tabletop;

namespace {

fs::path experiments_dir() {
  if (const char* e = std::getenv("TABLETOP_EXPERIMENTS"); e && *e) return e;
  const fs::path here = fs::current_path() / "experiments";
  if (fs::is_directory(here)) return here;
  return resources().experiments;  // beside the installed binary, or in its checkout
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tabletop: experiment and evaluation harness for table-top scene understanding"};
  app.require_subcommand(1);
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  harness::RunRequest run;
  std::string config, data_root;
  auto* run_cmd =
      app.add_subcommand("run", "Run an experiment config into results/<study>/<name>/");
  run_cmd->add_option("config", config, "Experiment config (YAML)")->required();
  run_cmd->add_option("--set", run.overrides, "Override a config key: key=value (repeatable)");
  run_cmd->add_option("--out", run.out_dir, "Results root (default: results)");
  run_cmd->add_option("--name", run.name, "Run name (default: the config file's stem)");
  run_cmd->add_option("--jobs,-j", run.jobs, "Trials run in parallel (default: 1)");
  run_cmd->add_flag("--force", run.force,
                    "Replace an existing run directory (and an interrupted run's trials)");
  run_cmd->add_flag("--resume", run.resume,
                    "Continue an interrupted run of the same config: reuse its finished trials");
  run_cmd->add_option("--data-root", data_root,
                      "Recorded-data root (default: $TABLETOP_DATA, else ../shared/data)");
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress or log lines on stderr");
  run_cmd
      ->add_option("--trial-timeout", run.limits.timeout_s,
                   "Stop a trial after this many seconds (status timeout; trials then run in "
                   "worker processes)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_flag("--no-memory-check", run.no_memory_check,
                    "Run even when the study's memory estimate exceeds this machine's memory");
  run_cmd
      ->add_option("--trial-memory", run.limits.memory_mb,
                   "Stop a trial whose allocations pass this many MiB beyond the loaded program "
                   "(status memory_limit; trials then run in worker processes)")
      ->check(CLI::PositiveNumber);

  run_cmd->add_option("--sweep", run.sweeps,
                      "Sweep a key: key=v1,v2,... (repeatable: the cartesian product), each "
                      "combination its own run under <out>/<study>/<name>/ with index.csv");
  std::string shard;
  auto* shard_option =
      run_cmd->add_option("--shard", shard,
                          "Run only shard K of N (K/N; trial i is in shard i mod N + 1) into "
                          "<out>/<study>/<name>.shard-K-of-N/, for `tabletop merge`");

  harness::MergeRequest merge;
  std::vector<std::string> shard_dirs;
  std::string merge_out, merge_data_root;
  auto* merge_cmd =
      app.add_subcommand("merge",
                         "Merge the shard directories of one run into its run directory (the same "
                         "results as an unsharded run)");
  merge_cmd->add_option("shards", shard_dirs, "Shard directories (<name>.shard-K-of-N)")
      ->required();
  merge_cmd->add_option("--out", merge_out, "Results root (default: the shards' results root)");
  merge_cmd->add_option("--name", merge.name, "Run name (default: the shards' run name)");
  merge_cmd->add_flag("--force", merge.force, "Replace an existing run directory");
  merge_cmd->add_option("--data-root", merge_data_root,
                        "Recorded-data root (default: $TABLETOP_DATA, else ../shared/data)");
  merge_cmd->add_flag("--quiet,-q", merge.quiet, "No log lines on stderr");

  harness::SlurmRequest slurm;
  std::string slurm_config, slurm_data_root;
  auto* slurm_cmd = app.add_subcommand(
      "slurm", "Submit a run to Slurm: a job array of --shards shards and a merge job after them");
  slurm_cmd->add_option("config", slurm_config, "Experiment config (YAML)")->required();
  slurm_cmd->add_option("--shards", slurm.shards, "Number of shards (array tasks)")->required();
  slurm_cmd->add_option("--partition", slurm.partition, "sbatch --partition (default: Slurm's)");
  slurm_cmd->add_option("--time", slurm.time, "sbatch --time per shard, e.g. 2:00:00");
  slurm_cmd->add_option("--cpus-per-task", slurm.cpus_per_task,
                        "sbatch --cpus-per-task per shard (default 1)");
  slurm_cmd->add_option("--mem", slurm.mem, "sbatch --mem per shard, e.g. 8G");
  slurm_cmd->add_flag("--dry-run", slurm.dry_run, "Print the job scripts; submit nothing");
  slurm_cmd->add_option("--set", slurm.run.overrides, "Override a config key: key=value");
  slurm_cmd->add_option("--sweep", slurm.run.sweeps,
                        "Sweep a key (as for run): every task runs its shard of every run");
  slurm_cmd->add_option("--out", slurm.run.out_dir, "Results root (default: results)");
  slurm_cmd->add_option("--name", slurm.run.name, "Run name (default: the config file's stem)");
  slurm.run.jobs = 0;
  slurm_cmd->add_option("--jobs,-j", slurm.run.jobs,
                        "Trials in parallel per shard (default: --cpus-per-task)");
  slurm_cmd->add_option("--data-root", slurm_data_root, "Recorded-data root (as for run)");
  slurm_cmd->add_flag("--force", slurm.run.force,
                      "Start over: replace the run directory and shards of an earlier submission");
  slurm_cmd->add_option("--trial-timeout", slurm.run.limits.timeout_s, "As for run")
      ->check(CLI::PositiveNumber);
  slurm_cmd->add_option("--trial-memory", slurm.run.limits.memory_mb, "As for run")
      ->check(CLI::PositiveNumber);
  slurm_cmd->add_flag("--no-memory-check", slurm.run.no_memory_check, "As for run");

  harness::SummarizeRequest summarize;
  std::vector<std::string> summarize_inputs;
  std::string summarize_out = summarize.out_dir.string();
  auto* summarize_cmd = app.add_subcommand(
      "summarize", "One table and figure of the headline metric per method across runs and sweeps");
  summarize_cmd->add_option("runs", summarize_inputs, "Run directories and sweep folders")
      ->required();
  summarize_cmd->add_option("--out", summarize_out, "Where to write (default: results/summary)");
  summarize_cmd->add_flag("--force", summarize.force, "Replace an existing summary");
  summarize_cmd->add_flag("--quiet,-q", summarize.quiet, "No log lines on stderr");

  harness::ExportRequest exporting;
  std::string export_config, export_out, export_data_root;
  auto* export_cmd = app.add_subcommand(
      "export", "Write what an outside method may see of every trial (no ground truth): a bundle");
  export_cmd->add_option("config", export_config, "Experiment config (YAML)")->required();
  export_cmd->add_option("--out", export_out, "The bundle folder to write")->required();
  export_cmd->add_option("--set", exporting.run.overrides, "Override a config key: key=value");
  export_cmd->add_option("--predictions-of", exporting.predictions_of,
                         "Also write this built-in method's predictions in the format score "
                         "reads, under predictions/<method>/ (repeatable)");
  export_cmd->add_option("--data-root", export_data_root, "Recorded-data root (as for run)");
  export_cmd->add_flag("--force", exporting.run.force, "Replace an existing bundle");
  export_cmd->add_flag("--quiet,-q", exporting.run.quiet, "No log lines on stderr");

  harness::RunRequest scoring;
  std::string score_config, score_data_root, score_method, score_predictions, score_bundle;
  auto* score_cmd = app.add_subcommand(
      "score", "Run a config with an outside method's predictions as one more method");
  score_cmd->add_option("config", score_config, "Experiment config (YAML) the bundle is of")
      ->required();
  score_cmd->add_option("--bundle", score_bundle, "The bundle (tabletop export) predicted from")
      ->required();
  score_cmd
      ->add_option("--predictions", score_predictions,
                   "The method's predictions: one folder per unit of the bundle")
      ->required();
  score_cmd->add_option("--method", score_method, "The method's name in the tables")->required();
  score_cmd->add_option("--set", scoring.overrides, "Override a config key (as for the export)");
  score_cmd->add_option("--out", scoring.out_dir, "Results root (default: results)");
  score_cmd->add_option("--name", scoring.name, "Run name (default: <config stem>-<method>)");
  score_cmd->add_option("--jobs,-j", scoring.jobs, "Trials run in parallel (default: 1)");
  score_cmd->add_option("--data-root", score_data_root, "Recorded-data root (as for run)");
  score_cmd->add_flag("--force", scoring.force, "Replace an existing run directory");
  score_cmd->add_flag("--quiet,-q", scoring.quiet, "No progress or log lines on stderr");

  auto* list_cmd = app.add_subcommand("list", "List studies and their shipped configs");
  std::string study;
  auto* describe_cmd =
      app.add_subcommand("describe", "Every parameter of a study: key, type, default, range, doc");
  describe_cmd->add_option("study", study, "Study name")->required();
  bool markdown = false;
  describe_cmd->add_flag("--markdown", markdown, "As a Markdown table (docs/config/<study>.md)");

  std::string run_dir;
  auto* report_cmd = app.add_subcommand(
      "report", "Re-derive tables, figures and report.md of a run from its trials");
  report_cmd->add_option("run_dir", run_dir, "Run directory")->required();

  std::string run_a, run_b;
  harness::CompareOptions cmp;
  auto* compare_cmd = app.add_subcommand(
      "compare", "Metrics of two runs side by side; exit 1 when any differs beyond tolerance");
  compare_cmd->add_option("run_a", run_a, "First run directory")->required();
  compare_cmd->add_option("run_b", run_b, "Second run directory (the reference)")->required();
  compare_cmd->add_option("--rtol", cmp.rtol, "Relative tolerance (default 1e-9)");
  compare_cmd->add_option("--atol", cmp.atol, "Absolute tolerance (default 1e-12)");
  bool summary = false;
  compare_cmd->add_flag("--summary", summary,
                        "The study's headline metric per method side by side, B - A and a paired "
                        "test over the shared trials (exit 0), instead of the exact diff");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    if (run_cmd->parsed()) {
      run.config = config;
      run.data_root = data_root;
      run.command_line = command_line;
      if (shard_option->count() > 0) run.shard = harness::parse_shard(shard);
      const fs::path out = run.sweeps.empty() ? harness::run_config(studies::registry(), run)
                                              : harness::run_sweep(studies::registry(), run);
      std::cout << out.string() << "\n";
    } else if (slurm_cmd->parsed()) {
      slurm.run.config = slurm_config;
      slurm.run.data_root = slurm_data_root;
      slurm.run.command_line = command_line;
      harness::submit_slurm(studies::registry(), slurm, std::cout);
    } else if (summarize_cmd->parsed()) {
      summarize.inputs.assign(summarize_inputs.begin(), summarize_inputs.end());
      summarize.out_dir = summarize_out;
      const fs::path out = harness::summarize_runs(studies::registry(), summarize);
      std::cout << (out / "summary.md").string() << "\n";
    } else if (export_cmd->parsed()) {
      exporting.run.config = export_config;
      exporting.run.data_root = export_data_root;
      exporting.run.command_line = command_line;
      exporting.out = export_out;
      std::cout << harness::export_bundle(studies::registry(), exporting).string() << "\n";
    } else if (score_cmd->parsed()) {
      scoring.config = score_config;
      scoring.data_root = score_data_root;
      scoring.command_line = command_line;
      scoring.external = harness::ExternalMethod{score_method, score_predictions};
      scoring.bundle = score_bundle;
      if (scoring.name.empty())
        scoring.name = fs::path(score_config).stem().string() + "-" + score_method;
      std::cout << harness::run_config(studies::registry(), scoring).string() << "\n";
    } else if (merge_cmd->parsed()) {
      merge.shards.assign(shard_dirs.begin(), shard_dirs.end());
      merge.out_dir = merge_out;
      merge.data_root = merge_data_root;
      merge.command_line = command_line;
      std::cout << harness::merge_shards(studies::registry(), merge).string() << "\n";
    } else if (list_cmd->parsed()) {
      harness::list_studies(studies::registry(), experiments_dir(), std::cout);
    } else if (describe_cmd->parsed()) {
      harness::describe_study(studies::registry(), study, std::cout, markdown);
    } else if (report_cmd->parsed()) {
      harness::report_run(studies::registry(), run_dir);
      std::cout << (fs::path(run_dir) / "report.md").string() << "\n";
    } else if (compare_cmd->parsed()) {
      if (summary) {
        harness::compare_summary(studies::registry(), run_a, run_b, std::cout);
        return 0;
      }
      return harness::compare_runs(run_a, run_b, cmp, std::cout) == 0 ? 0 : 1;
    }
  } catch (const Error& e) {
    std::cerr << "tabletop: error: " << e.what() << "\n";
    return 2;
  } catch (const Interrupted& e) {
    std::cerr << "tabletop: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::cerr << "tabletop: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
