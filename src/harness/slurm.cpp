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
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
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
  const std::string id = sbatch_output.substr(0, sbatch_output.find(';'));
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

}  // namespace

SlurmSubmission submit_slurm(const Registry& registry, const SlurmRequest& in, std::ostream& out) {
  SlurmRequest req = in;
  RunRequest& run = req.run;
  if (req.shards < 1)
    throw ConfigError("--shards " + std::to_string(req.shards) + ": must be >= 1");
  if (req.cpus_per_task < 1)
    throw ConfigError("--cpus-per-task " + std::to_string(req.cpus_per_task) + ": must be >= 1");
  // The config must resolve here, before anything is queued.
  if (!fs::exists(run.config)) throw ConfigError(run.config.string() + ": no such config file");
  const Study& study = registry.find(read_config_study(run.config), run.config.string());
  const Params params = resolve_params(config_schema(study), run.config, run.overrides);
  study.validate(params);
  if (run.name.empty()) run.name = run.config.stem().string();
  if (run.name.find('/') != std::string::npos || run.name[0] == '.')
    throw ConfigError("--name '" + run.name + "': must be a plain directory name");
  const int jobs = run.jobs > 0 ? run.jobs : req.cpus_per_task;
  const fs::path root = fs::absolute(run.out_dir) / study.name();
  const fs::path run_dir = root / run.name;
  if (fs::exists(run_dir) && !run.force)
    throw IoError(run_dir.string() +
                  ": the run directory exists; choose another --name or pass --force");
  const fs::path data_root = resolve_data_root(run.data_root);
  if (!req.dry_run && !on_path("sbatch"))
    throw IoError(
        "sbatch: not found on PATH (is this a Slurm login node?); --dry-run prints the "
        "job scripts without submitting them");

  SlurmSubmission s;
  s.scripts_dir = root / (run.name + ".slurm");
  s.run_dir = run_dir;
  const std::string n = std::to_string(req.shards);
  const fs::path program = this_program();
  // As given: the jobs run in this directory (--chdir), and the report names the config so.
  const fs::path config = run.config;
  const std::string shard_dir =
      (root / run.name).string() + ".shard-${SLURM_ARRAY_TASK_ID}-of-" + n;

  s.array_script =
      sbatch_header(req, "tabletop-" + study.name() + "-" + run.name,
                    s.scripts_dir / "logs" / ("shard-%a-of-" + n + ".out"), req.cpus_per_task);
  s.array_script += "#SBATCH --array=1-" + n + "\n";
  s.array_script += "# Shard K of " + n + " of " + fs::absolute(config).string() +
                    " (trial i is in shard i mod " + n + " + 1). Rerun a failed one with\n" +
                    "#   sbatch --array=K " + (s.scripts_dir / "shards.sbatch").string() +
                    "\n# and then the merge: sbatch " + (s.scripts_dir / "merge.sbatch").string() +
                    "\nset -euo pipefail\n";
  if (run.force) {
    s.array_script += "exec " + quote(program) + " run " + quote(config) +
                      " --shard \"${SLURM_ARRAY_TASK_ID}/" + n + "\" --force" +
                      run_options(req, data_root, jobs) + "\n";
  } else {
    s.array_script += "if [ -f \"" + shard_dir + "/shard.json\" ]; then\n  echo \"" + shard_dir +
                      ": finished earlier\"\n  exit 0\nfi\n";
    s.array_script += "exec " + quote(program) + " run " + quote(config) +
                      " --shard \"${SLURM_ARRAY_TASK_ID}/" + n + "\" --resume" +
                      run_options(req, data_root, jobs) + "\n";
  }

  s.merge_script = sbatch_header(req, "tabletop-" + study.name() + "-" + run.name + "-merge",
                                 s.scripts_dir / "logs" / "merge.out", 1);
  s.merge_script += "# The run directory " + run_dir.string() + " from the " + n +
                    " shards, once every shard has succeeded.\nset -euo pipefail\n";
  s.merge_script += "exec " + quote(program) + " merge";
  for (int k = 1; k <= req.shards; ++k)
    s.merge_script.append(" ").append(
        quote(root / detail::shard_dir_name(run.name, {k, req.shards})));
  s.merge_script += " --out " + quote(run.out_dir) + " --name " + quote(run.name);
  if (!data_root.empty()) s.merge_script += " --data-root " + quote(data_root);
  if (run.force) s.merge_script += " --force";
  s.merge_script += "\n";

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
  out << "submitted: job array " << s.array_job << " (" << n << " shards of " << study.name() << " "
      << run.name << "), merge job " << s.merge_job << " (when all have succeeded)\n"
      << "scripts and logs: " << s.scripts_dir.string() << "\n"
      << "run directory (after the merge): " << run_dir.string() << "\n";
  return s;
}

}  // namespace tabletop::harness
