// The `tabletop` command: run experiment configs (whole, as shards or as sweeps), merge shards,
// submit to Slurm, summarise runs, export and score outside methods, list and describe studies,
// re-derive reports, compare runs. Bad input prints one line and exits 2; `compare` exits 1 when
// runs differ. One struct per subcommand: its options, and what it does once parsed.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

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
  fs::path here = fs::current_path() / "experiments";
  if (fs::is_directory(here)) return here;
  return resources().experiments;  // beside the installed binary, or in its checkout
}

const char* const kDataRootHelp =
    "Recorded-data root (default: $TABLETOP_DATA, else ../shared/data)";

struct Command {
  virtual ~Command() = default;
  virtual int run(const std::string& command_line) = 0;
  CLI::App* cmd = nullptr;
};

// The options `run` and `slurm` share: what each trial of the run is.
void add_run_options(CLI::App* c, harness::RunRequest& r, std::string& data_root) {
  c->add_option("--set", r.overrides, "Override a config key: key=value (repeatable)");
  c->add_option("--out", r.out_dir, "Results root (default: results)");
  c->add_option("--name", r.name, "Run name (default: the config file's stem)");
  c->add_option("--data-root", data_root, kDataRootHelp);
  c->add_option("--sweep", r.sweeps,
                "Sweep a key: key=v1,v2,... (repeatable: the cartesian product), each combination "
                "its own run under <out>/<study>/<name>/ with index.csv");
  c->add_flag("--force", r.force,
              "Replace an existing run directory (and an interrupted run's trials)");
  c->add_option("--trial-timeout", r.limits.timeout_s,
                "Stop a trial after this many seconds (status timeout; trials then run in worker "
                "processes)")
      ->check(CLI::PositiveNumber);
  c->add_option("--trial-memory", r.limits.memory_mb,
                "Stop a trial whose allocations pass this many MiB beyond the loaded program "
                "(status memory_limit; trials then run in worker processes)")
      ->check(CLI::PositiveNumber);
  c->add_flag("--no-memory-check", r.no_memory_check,
              "Run even when the study's memory estimate exceeds this machine's memory");
}

struct RunCommand : Command {
  harness::RunRequest req;
  std::string config, data_root, shard;
  CLI::Option* shard_option = nullptr;
  explicit RunCommand(CLI::App& app) {
    cmd = app.add_subcommand("run", "Run an experiment config into results/<study>/<name>/");
    cmd->add_option("config", config, "Experiment config (YAML)")->required();
    add_run_options(cmd, req, data_root);
    cmd->add_option("--jobs,-j", req.jobs, "Trials run in parallel (default: 1)");
    cmd->add_flag("--resume", req.resume,
                  "Continue an interrupted run of the same config: reuse its finished trials");
    cmd->add_flag("--quiet,-q", req.quiet, "No progress or log lines on stderr");
    shard_option = cmd->add_option("--shard", shard,
                                   "Run only shard K of N (K/N; trial i is in shard i mod N + 1) "
                                   "into <out>/<study>/<name>.shard-K-of-N/, for `tabletop merge`");
  }
  int run(const std::string& command_line) override {
    req.config = config;
    req.data_root = data_root;
    req.command_line = command_line;
    if (shard_option->count() > 0) req.shard = harness::parse_shard(shard);
    const fs::path out = req.sweeps.empty() ? harness::run_config(studies::registry(), req)
                                            : harness::run_sweep(studies::registry(), req);
    std::cout << out.string() << "\n";
    return 0;
  }
};

struct MergeCommand : Command {
  harness::MergeRequest req;
  std::vector<std::string> shards;
  std::string out, data_root;
  explicit MergeCommand(CLI::App& app) {
    cmd = app.add_subcommand("merge",
                             "Merge the shard directories of one run into its run directory (the "
                             "same results as an unsharded run)");
    cmd->add_option("shards", shards, "Shard directories (<name>.shard-K-of-N)")->required();
    cmd->add_option("--out", out,
                    "Results root: the run goes to <out>/<study>/<name>/ (default: beside the "
                    "shards)");
    cmd->add_option("--name", req.name, "Run name (default: the shards' run name)");
    cmd->add_flag("--force", req.force, "Replace an existing run directory");
    cmd->add_option("--data-root", data_root, kDataRootHelp);
    cmd->add_flag("--quiet,-q", req.quiet, "No log lines on stderr");
  }
  int run(const std::string& command_line) override {
    req.shards.assign(shards.begin(), shards.end());
    req.out_dir = out;
    req.data_root = data_root;
    req.command_line = command_line;
    std::cout << harness::merge_shards(studies::registry(), req).string() << "\n";
    return 0;
  }
};

struct SlurmCommand : Command {
  harness::SlurmRequest req;
  std::string config, data_root;
  explicit SlurmCommand(CLI::App& app) {
    cmd = app.add_subcommand(
        "slurm",
        "Submit a run to Slurm: a job array of --shards shards and a merge job after them");
    cmd->add_option("config", config, "Experiment config (YAML)")->required();
    cmd->add_option("--shards", req.shards, "Number of shards (array tasks)")->required();
    cmd->add_option("--partition", req.partition, "sbatch --partition (default: Slurm's)");
    cmd->add_option("--time", req.time, "sbatch --time per shard, e.g. 2:00:00");
    cmd->add_option("--cpus-per-task", req.cpus_per_task,
                    "sbatch --cpus-per-task per shard (default 1)");
    cmd->add_option("--mem", req.mem, "sbatch --mem per shard, e.g. 8G");
    cmd->add_flag("--dry-run", req.dry_run, "Print the job scripts; submit nothing");
    add_run_options(cmd, req.run, data_root);
    req.run.jobs = 0;
    cmd->add_option("--jobs,-j", req.run.jobs,
                    "Trials in parallel per shard (default: --cpus-per-task)");
  }
  int run(const std::string& command_line) override {
    req.run.config = config;
    req.run.data_root = data_root;
    req.run.command_line = command_line;
    harness::submit_slurm(studies::registry(), req, std::cout);
    return 0;
  }
};

struct SummarizeCommand : Command {
  harness::SummarizeRequest req;
  std::vector<std::string> inputs;
  std::string out = req.out_dir.string();
  explicit SummarizeCommand(CLI::App& app) {
    cmd = app.add_subcommand(
        "summarize",
        "One table and figure of the headline metric per method across runs and sweeps");
    cmd->add_option("runs", inputs, "Run directories and sweep folders")->required();
    cmd->add_option("--out", out, "Where to write (default: results/summary)");
    cmd->add_flag("--force", req.force, "Replace an existing summary");
    cmd->add_flag("--quiet,-q", req.quiet, "No log lines on stderr");
  }
  int run(const std::string&) override {
    req.inputs.assign(inputs.begin(), inputs.end());
    req.out_dir = out;
    std::cout << (harness::summarize_runs(studies::registry(), req) / "summary.md").string()
              << "\n";
    return 0;
  }
};

struct ExportCommand : Command {
  harness::ExportRequest req;
  std::string config, out, data_root;
  explicit ExportCommand(CLI::App& app) {
    cmd = app.add_subcommand(
        "export",
        "Write what an outside method may see of every trial (no ground truth): a bundle");
    cmd->add_option("config", config, "Experiment config (YAML)")->required();
    cmd->add_option("--out", out, "The bundle folder to write")->required();
    cmd->add_option("--set", req.run.overrides, "Override a config key: key=value");
    cmd->add_option("--predictions-of", req.predictions_of,
                    "Also write this built-in method's predictions in the format score reads, "
                    "under predictions/<method>/ (repeatable)");
    cmd->add_option("--data-root", data_root, kDataRootHelp);
    cmd->add_flag("--force", req.run.force, "Replace an existing bundle");
    cmd->add_flag("--quiet,-q", req.run.quiet, "No log lines on stderr");
  }
  int run(const std::string& command_line) override {
    req.run.config = config;
    req.run.data_root = data_root;
    req.run.command_line = command_line;
    req.out = out;
    std::cout << harness::export_bundle(studies::registry(), req).string() << "\n";
    return 0;
  }
};

struct ScoreCommand : Command {
  harness::RunRequest req;
  std::string config, data_root, method, predictions, bundle, agent;
  double agent_timeout_s = 60;
  explicit ScoreCommand(CLI::App& app) {
    cmd = app.add_subcommand(
        "score",
        "Run a config with an outside method (its predictions, or an agent) as one more method");
    cmd->add_option("config", config, "Experiment config (YAML) the bundle is of")->required();
    auto* b = cmd->add_option("--bundle", bundle, "The bundle (tabletop export) predicted from");
    auto* p = cmd->add_option("--predictions", predictions,
                              "The method's predictions: one folder per unit of the bundle");
    auto* a = cmd->add_option("--agent", agent,
                              "Instead of predictions, for a study whose methods act (haptic-"
                              "exploration): the command of an agent each trial starts and asks "
                              "(JSON lines on its stdin and stdout)");
    b->needs(p);
    p->needs(b);
    a->excludes(b);
    a->excludes(p);
    cmd->add_option("--agent-timeout", agent_timeout_s,
                    "Seconds the agent may take for each answer (default: 60)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--method", method, "The method's name in the tables")->required();
    cmd->add_option("--set", req.overrides, "Override a config key (as for the export)");
    cmd->add_option("--out", req.out_dir, "Results root (default: results)");
    cmd->add_option("--name", req.name, "Run name (default: <config stem>-<method>)");
    cmd->add_option("--jobs,-j", req.jobs, "Trials run in parallel (default: 1)");
    cmd->add_option("--data-root", data_root, kDataRootHelp);
    cmd->add_flag("--force", req.force, "Replace an existing run directory");
    cmd->add_flag("--quiet,-q", req.quiet, "No progress or log lines on stderr");
  }
  int run(const std::string& command_line) override {
    if (agent.empty() && predictions.empty())
      throw ConfigError(
          "score: pass --bundle and --predictions (predictions from files) or "
          "--agent (a study whose methods act)");
    req.config = config;
    req.data_root = data_root;
    req.command_line = command_line;
    req.external = harness::ExternalMethod{method, predictions, agent, agent_timeout_s};
    req.bundle = bundle;
    if (req.name.empty()) req.name = fs::path(config).stem().string() + "-" + method;
    std::cout << harness::run_config(studies::registry(), req).string() << "\n";
    return 0;
  }
};

struct AgentCommand : Command {
  harness::RunRequest req;
  std::string config, data_root, strategy;
  explicit AgentCommand(CLI::App& app) {
    cmd = app.add_subcommand(
        "agent",
        "Answer an interactive study's agent requests (stdin, stdout) with a built-in method: "
        "the reference agent for `score --agent`");
    cmd->add_option("config", config, "Experiment config (YAML) of the run that asks")->required();
    cmd->add_option("--method", strategy, "The built-in method that answers")->required();
    cmd->add_option("--set", req.overrides, "Override a config key (as for the run)");
    cmd->add_option("--data-root", data_root, kDataRootHelp);
  }
  int run(const std::string& command_line) override {
    req.config = config;
    req.data_root = data_root;
    req.command_line = command_line;
    req.quiet = true;
    harness::serve_agent(studies::registry(), req, strategy);
    return 0;
  }
};

struct ListCommand : Command {
  explicit ListCommand(CLI::App& app) {
    cmd = app.add_subcommand("list", "List studies and their shipped configs");
  }
  int run(const std::string&) override {
    harness::list_studies(studies::registry(), experiments_dir(), std::cout);
    return 0;
  }
};

struct DescribeCommand : Command {
  std::string study;
  bool markdown = false;
  explicit DescribeCommand(CLI::App& app) {
    cmd = app.add_subcommand("describe",
                             "Every parameter of a study: key, type, default, range, doc");
    cmd->add_option("study", study, "Study name")->required();
    cmd->add_flag("--markdown", markdown, "As a Markdown table (docs/config/<study>.md)");
  }
  int run(const std::string&) override {
    harness::describe_study(studies::registry(), study, std::cout, markdown);
    return 0;
  }
};

struct ReportCommand : Command {
  std::string run_dir;
  explicit ReportCommand(CLI::App& app) {
    cmd = app.add_subcommand("report",
                             "Re-derive tables, figures and report.md of a run from its trials");
    cmd->add_option("run_dir", run_dir, "Run directory")->required();
  }
  int run(const std::string&) override {
    harness::report_run(studies::registry(), run_dir);
    std::cout << (fs::path(run_dir) / "report.md").string() << "\n";
    return 0;
  }
};

struct CompareCommand : Command {
  std::string run_a, run_b;
  harness::CompareOptions options;
  bool summary = false;
  explicit CompareCommand(CLI::App& app) {
    cmd = app.add_subcommand(
        "compare", "Metrics of two runs side by side; exit 1 when any differs beyond tolerance");
    cmd->add_option("run_a", run_a, "First run directory")->required();
    cmd->add_option("run_b", run_b, "Second run directory (the reference)")->required();
    cmd->add_option("--rtol", options.rtol, "Relative tolerance (default 1e-9)");
    cmd->add_option("--atol", options.atol, "Absolute tolerance (default 1e-12)");
    cmd->add_flag("--summary", summary,
                  "The study's headline metric per method side by side, B - A and a paired test "
                  "over the shared trials (exit 0), instead of the exact diff");
  }
  int run(const std::string&) override {
    if (summary) {
      harness::compare_summary(studies::registry(), run_a, run_b, std::cout);
      return 0;
    }
    return harness::compare_runs(run_a, run_b, options, std::cout) == 0 ? 0 : 1;
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tabletop: experiment and evaluation harness for table-top scene understanding"};
  app.require_subcommand(1);
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(std::make_unique<RunCommand>(app));
  commands.push_back(std::make_unique<MergeCommand>(app));
  commands.push_back(std::make_unique<SlurmCommand>(app));
  commands.push_back(std::make_unique<SummarizeCommand>(app));
  commands.push_back(std::make_unique<ExportCommand>(app));
  commands.push_back(std::make_unique<ScoreCommand>(app));
  commands.push_back(std::make_unique<AgentCommand>(app));
  commands.push_back(std::make_unique<ListCommand>(app));
  commands.push_back(std::make_unique<DescribeCommand>(app));
  commands.push_back(std::make_unique<ReportCommand>(app));
  commands.push_back(std::make_unique<CompareCommand>(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (const auto& c : commands)
      if (c->cmd->parsed()) return c->run(command_line);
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
