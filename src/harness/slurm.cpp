// `tabletop slurm`: a run as a Slurm job array of shards (`run --shard`) and a merge job that
// starts when every shard has succeeded (`--dependency=afterok`). tabletop schedules nothing
// itself: it writes two sbatch scripts and submits them.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/params.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/harness/runner.hpp"

#include "run_steps.hpp"

namespace fs = std::filesystem;

namespace tabletop::harness {
namespace {

// 'text' for bash, whatever it holds.
std::string quote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string quote(const fs::path& p) { return quote(p.string()); }

// The binary that is running, so that the jobs run the same build.
fs::path this_program() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw IoError("/proc/self/exe: cannot find the running tabletop: " + ec.message());
  return self;
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

// Runs `command` (a shell line), returning its standard output; IoError with its output when it
// fails.
std::string run_command(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw IoError("cannot run: " + command);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  if (status != 0)
    throw IoError(command + " failed (" +
                  (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                     : std::string("killed")) +
                  "): " + detail::one_line(out));
  return out;
}

// `sbatch --parsable` prints "<id>" or "<id>;<cluster>".
std::string job_id(const std::string& sbatch_output, const std::string& command) {
  std::string id = sbatch_output.substr(0, sbatch_output.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw IoError(command + ": expected a job id, got '" + detail::one_line(sbatch_output) + "'");
  return id;
}

std::string sbatch_header(const SlurmRequest& req, const std::string& job_name,
                          const fs::path& log_file, int cpus) {
  std::string h = "#!/bin/bash\n";
  h += "#SBATCH --job-name=" + job_name + "\n";
  h += "#SBATCH --output=" + log_file.string() + "\n";
  h += "#SBATCH --chdir=" + fs::current_path().string() + "\n";
  h += "#SBATCH --ntasks=1\n";
  h += "#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
  if (!req.partition.empty()) h += "#SBATCH --partition=" + req.partition + "\n";
  if (!req.time.empty()) h += "#SBATCH --time=" + req.time + "\n";
  if (!req.mem.empty()) h += "#SBATCH --mem=" + req.mem + "\n";
  return h;
}

// The options every shard passes on to `tabletop run` (the config's values, the data root).
std::string run_options(const SlurmRequest& req, const fs::path& data_root, int jobs) {
  const RunRequest& r = req.run;
  std::string o = " --out " + quote(r.out_dir) + " --name " + quote(r.name);
  o += " --jobs " + std::to_string(jobs);
  for (const std::string& s : r.overrides) o += " --set " + quote(s);
  if (!data_root.empty()) o += " --data-root " + quote(data_root);
  if (r.limits.timeout_s > 0) o += " --trial-timeout " + std::to_string(r.limits.timeout_s);
  if (r.limits.memory_mb > 0) o += " --trial-memory " + std::to_string(r.limits.memory_mb);
  if (r.no_memory_check) o += " --no-memory-check";
  return o;
}

// What the scripts are written from: the run (or the sweep's runs) and where they go.
struct Layout {
  std::string study, n;
  fs::path root;                   // where the shard and run directories go
  std::vector<std::string> names;  // the run, or every run of the sweep
  fs::path shown;                  // the run directory, or the sweep folder
  fs::path data_root, program;
  int jobs = 1;
};

// The job array: task K runs shard K (of every run of a sweep). Without --force a task whose
// shard has finished exits at once (a sweep skips its finished shards itself under --resume).
std::string array_script(const SlurmRequest& req, const Layout& l, const fs::path& scripts) {
  const RunRequest& run = req.run;
  std::string s =
      sbatch_header(req, "tabletop-" + l.study + "-" + run.name,
                    scripts / "logs" / ("shard-%a-of-" + l.n + ".out"), req.cpus_per_task);
  s += "#SBATCH --array=1-" + l.n + "\n";
  s += "# Shard K of " + l.n + " of " + fs::absolute(run.config).string() +
       " (trial i is in shard i mod " + l.n + " + 1). Rerun a failed one with\n" +
       "#   sbatch --array=K " + (scripts / "shards.sbatch").string() +
       "\n# and then the merge: sbatch " + (scripts / "merge.sbatch").string() +
       "\nset -euo pipefail\n";
  if (!run.force && run.sweeps.empty()) {
    const std::string dir =
        (l.root / l.names.front()).string() + ".shard-${SLURM_ARRAY_TASK_ID}-of-" + l.n;
    s += "if [ -f \"" + dir + "/shard.json\" ]; then\n  echo \"" + dir +
         ": finished earlier\"\n  exit 0\nfi\n";
  }
  // The config as given: the jobs run in this directory (--chdir), and the report names it so.
  s += "exec " + quote(l.program) + " run " + quote(run.config) +
       " --shard \"${SLURM_ARRAY_TASK_ID}/" + l.n + "\"" + (run.force ? " --force" : " --resume");
  for (const std::string& sweep : run.sweeps) s.append(" --sweep ").append(quote(sweep));
  return s + run_options(req, l.data_root, l.jobs) + "\n";
}

// The merge job: one `tabletop merge` per run, beside its shards.
std::string merge_script(const SlurmRequest& req, const Layout& l, const fs::path& scripts) {
  std::string s = sbatch_header(req, "tabletop-" + l.study + "-" + req.run.name + "-merge",
                                scripts / "logs" / "merge.out", 1);
  s += "# " + l.shown.string() + " from the " + l.n +
       " shards, once every shard has succeeded.\nset -euo pipefail\n";
  for (const std::string& name : l.names) {
    s += quote(l.program) + " merge";
    for (int k = 1; k <= req.shards; ++k)
      s.append(" ").append(quote(l.root / detail::shard_dir_name(name, {k, req.shards})));
    if (!l.data_root.empty()) s.append(" --data-root ").append(quote(l.data_root));
    if (req.run.force) s += " --force";
    s += "\n";
  }
  return s;
}

// Resolves the config (every run of a sweep) and lays out the runs; ConfigError or IoError
// before anything is written or queued.
Layout layout(const Registry& registry, SlurmRequest& req) {
  RunRequest& run = req.run;
  if (req.shards < 1)
    throw ConfigError("--shards " + std::to_string(req.shards) + ": must be >= 1");
  if (req.cpus_per_task < 1)
    throw ConfigError("--cpus-per-task " + std::to_string(req.cpus_per_task) + ": must be >= 1");
  Layout l;
  l.n = std::to_string(req.shards);
  run.out_dir = fs::absolute(run.out_dir);
  if (!run.sweeps.empty()) {
    const detail::SweepPlan plan = detail::plan_sweep(registry, run);
    run.name = plan.name;
    l.study = plan.study;
    l.root = l.shown = plan.dir;
    for (const SweepRun& r : plan.runs) l.names.push_back(r.name);
  } else {
    l.study = detail::resolve_config(registry, run.config, run.overrides).study->name();
    run.name = detail::run_name(run.name, run.config.stem().string());
    l.root = run.out_dir / l.study;
    l.names = {run.name};
    l.shown = l.root / run.name;
  }
  if (fs::exists(l.shown) && !run.force)
    throw IoError(l.shown.string() + ": the " + (run.sweeps.empty() ? "run directory" : "sweep") +
                  " exists; choose another --name or pass --force");
  l.jobs = run.jobs > 0 ? run.jobs : req.cpus_per_task;
  l.data_root = resolve_data_root(run.data_root);
  l.program = this_program();
  return l;
}

}  // namespace

SlurmSubmission submit_slurm(const Registry& registry, const SlurmRequest& in, std::ostream& out) {
  SlurmRequest req = in;
  const Layout l = layout(registry, req);
  if (!req.dry_run && !on_path("sbatch"))
    throw IoError(
        "sbatch: not found on PATH (is this a Slurm login node?); --dry-run prints the "
        "job scripts without submitting them");
  SlurmSubmission s;
  s.scripts_dir = (req.run.sweeps.empty() ? l.root / req.run.name : l.root).string() + ".slurm";
  s.run_dir = l.shown;
  s.array_script = array_script(req, l, s.scripts_dir);
  s.merge_script = merge_script(req, l, s.scripts_dir);
  const fs::path array_file = s.scripts_dir / "shards.sbatch";
  const fs::path merge_file = s.scripts_dir / "merge.sbatch";
  if (req.dry_run) {
    out << "# " << array_file.string() << "\n"
        << s.array_script << "\n# " << merge_file.string() << "\n"
        << s.merge_script << "\n# would submit:\n#   sbatch --parsable " << array_file.string()
        << "\n#   sbatch --parsable --dependency=afterok:<array job> " << merge_file.string()
        << "\n";
    return s;
  }
  std::error_code ec;
  fs::create_directories(s.scripts_dir / "logs", ec);
  if (ec) throw IoError((s.scripts_dir / "logs").string() + ": cannot create: " + ec.message());
  write_file_atomic(array_file, s.array_script);
  write_file_atomic(merge_file, s.merge_script);
  const std::string submit_array = "sbatch --parsable " + quote(array_file);
  s.array_job = job_id(run_command(submit_array), submit_array);
  const std::string submit_merge =
      "sbatch --parsable --dependency=afterok:" + s.array_job + " " + quote(merge_file);
  s.merge_job = job_id(run_command(submit_merge), submit_merge);
  out << "submitted: job array " << s.array_job << " (" << l.n << " shards of " << l.study << " "
      << req.run.name << "), merge job " << s.merge_job << " (when all have succeeded)\n"
      << "scripts and logs: " << s.scripts_dir.string() << "\n"
      << (req.run.sweeps.empty() ? "run directory" : "sweep folder")
      << " (after the merge): " << s.run_dir.string() << "\n";
  return s;
}

}  // namespace tabletop::harness
