// Sharded runs: `run --shard K/N` runs every N-th trial into a shard directory, and `merge`
// turns the N shard directories back into the run directory an unsharded run writes.
//
// A shard directory <out>/<study>/<name>.shard-K-of-N/ holds trials/trial-<i>.json (every trial
// of the shard in the resume store's exact format, failed ones too: they are results of the
// run), config.resolved.yaml, log.txt and shard.json (the manifest below). It is committed only
// when all its trials are done, so a shard without shard.json does not exist; a task that died
// left its finished trials in the shard's resume store, and `run --shard K/N --resume` goes on.
#include <algorithm>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>

#include "checkpoint.hpp"
#include "manifest_file.hpp"
#include "run_steps.hpp"

#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"
#include "tabletop/core/interrupt.hpp"
#include "tabletop/core/progress.hpp"
#include "tabletop/core/provenance.hpp"
#include "tabletop/core/run_dir.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace tabletop::harness {
namespace {

constexpr const char* kShardFormat = "tabletop-shard-1";

// The plan restricted to some of its trials, in their order (local index k is trial idx[k]).
class TrialSubset final : public StudyPlan {
 public:
  TrialSubset(const StudyPlan& plan, std::vector<std::size_t> idx)
      : plan_(plan), idx_(std::move(idx)) {}
  std::size_t num_trials() const override { return idx_.size(); }
  std::vector<std::string> key_columns() const override { return plan_.key_columns(); }
  std::vector<Cell> trial_key(std::size_t k) const override { return plan_.trial_key(idx_[k]); }
  std::vector<std::string> inner_key_columns() const override { return plan_.inner_key_columns(); }
  std::vector<std::string> result_columns() const override { return plan_.result_columns(); }
  std::vector<std::string> curve_columns() const override { return plan_.curve_columns(); }
  std::vector<std::string> timing_columns() const override { return plan_.timing_columns(); }
  TrialOutput run_trial(std::size_t k) const override { return plan_.run_trial(idx_[k]); }
  bool thread_safe() const override { return plan_.thread_safe(); }
  std::optional<MemoryEstimate> memory_estimate() const override { return plan_.memory_estimate(); }
  std::size_t trial_number(std::size_t k) const override { return idx_[k]; }

 private:
  const StudyPlan& plan_;
  std::vector<std::size_t> idx_;
};

// A store seen through the subset's local indices.
class SubsetStore final : public TrialStore {
 public:
  SubsetStore(const TrialStore& store, const std::vector<std::size_t>& idx)
      : store_(store), idx_(idx) {}
  std::optional<TrialOutput> load(std::size_t k) const override { return store_.load(idx_[k]); }
  void save(std::size_t k, const TrialOutput& out) const override { store_.save(idx_[k], out); }
  std::string reused_line(std::size_t reused, std::size_t n) const override {
    return store_.reused_line(reused, n);
  }

 private:
  const TrialStore& store_;
  const std::vector<std::size_t>& idx_;
};

// Every trial of a run, read from its shards; each is handed over (moved) once, when the run
// takes it, not copied.
class MergedTrials final : public TrialStore {
 public:
  explicit MergedTrials(std::vector<TrialOutput> outputs) : outputs_(std::move(outputs)) {}
  std::optional<TrialOutput> load(std::size_t i) const override {
    return std::move(outputs_.at(i));
  }
  void save(std::size_t, const TrialOutput&) const override {}
  std::string reused_line(std::size_t reused, std::size_t) const override {
    return std::to_string(reused) + " trials read from the shards, none run";
  }

 private:
  mutable std::vector<TrialOutput> outputs_;
};

std::vector<std::size_t> shard_trials(std::size_t n, const ShardSpec& shard) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < n; ++i)
    if (shard.has(i)) idx.push_back(i);
  return idx;
}

Json inputs_json(const std::vector<InputFile>& inputs) {
  Json a = Json::array();
  for (const InputFile& f : inputs)
    a.push_back({{"path", f.path}, {"bytes", f.bytes}, {"sha256", f.sha256}});
  return a;
}

// shard.json, as read back by merge.
struct ShardInfo {
  fs::path dir;
  int index = 0, count = 0;
  std::size_t num_trials = 0;
  std::vector<std::size_t> trials;
  std::string study, run_name, config, identity_sha256, build, host, start_time;
  // What chose the shard's rounding (absent in shards of older builds: empty): the CPU, OpenBLAS
  // and its kernels, the OPENBLAS_*/GOTO_*/OMP_* environment as "NAME=value ...".
  std::string cpu, blas, environment;
  double wall_s = 0;
  std::vector<InputFile> inputs;
};

// One field of shard.json; DataError naming the file and the field otherwise.
template <class T>
T field(const Json& j, const char* key, const fs::path& file) {
  try {
    return j.at(key).get<T>();
  } catch (const std::exception&) {
    throw DataError(file.string() + ": field '" + key + "' is missing or not a " +
                    (std::is_same_v<T, std::string> ? "string" : "number") +
                    " (not a shard manifest, or damaged)");
  }
}

ShardInfo read_shard(fs::path dir) {
  if (dir.filename().empty()) dir = dir.parent_path();  // a trailing '/'
  if (!fs::is_directory(dir)) throw DataError(dir.string() + ": no such shard directory");
  const fs::path file = dir / "shard.json";
  if (!fs::exists(file))
    throw DataError(dir.string() +
                    ": not a finished shard (no shard.json; a task that failed or was stopped "
                    "leaves none): rerun it with `tabletop run CONFIG --shard K/N --resume`");
  const Json j = detail::read_manifest(file, kShardFormat);
  ShardInfo s;
  s.dir = dir;
  s.index = field<int>(j, "shard", file);
  s.count = field<int>(j, "shards", file);
  s.num_trials = field<std::size_t>(j, "num_trials", file);
  s.study = field<std::string>(j, "study", file);
  s.run_name = field<std::string>(j, "run_name", file);
  s.config = field<std::string>(j, "config", file);
  s.identity_sha256 = field<std::string>(j, "identity_sha256", file);
  s.build = field<std::string>(j, "build", file);
  s.host = field<std::string>(j, "host", file);
  s.start_time = field<std::string>(j, "start_time", file);
  s.wall_s = field<double>(j, "wall_s", file);
  s.trials = field<std::vector<std::size_t>>(j, "trials", file);
  if (j.contains("cpu")) s.cpu = field<std::string>(j, "cpu", file);
  if (j.contains("blas")) s.blas = field<std::string>(j, "blas", file);
  if (j.contains("environment"))
    for (const auto& [name, value] :
         field<std::map<std::string, std::string>>(j, "environment", file))
      s.environment += (s.environment.empty() ? "" : " ") + name + "=" + value;
  if (j.contains("inputs"))
    for (const auto& f : j["inputs"])
      s.inputs.push_back({field<std::string>(f, "path", file),
                          field<std::uintmax_t>(f, "bytes", file),
                          field<std::string>(f, "sha256", file)});
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw DataError(file.string() + ": shard " + std::to_string(s.index) + " of " +
                    std::to_string(s.count) + " is not a shard number");
  if (s.trials != shard_trials(s.num_trials, {s.index, s.count}))
    throw DataError(file.string() + ": its trial list is not that of shard " +
                    std::to_string(s.index) + " of " + std::to_string(s.count) + " of " +
                    std::to_string(s.num_trials) + " trials");
  return s;
}

std::string shard_name(const ShardInfo& s) {
  return "shard " + std::to_string(s.index) + " of " + std::to_string(s.count);
}

// ", build B, cpu C, blas X, environment E" of a shard: what can change its trials' rounding
// (the parts an older shard did not record left out).
std::string making_of(const ShardInfo& s) {
  std::string m = ", build " + s.build;
  if (!s.cpu.empty()) m += ", cpu " + s.cpu;
  if (!s.blas.empty()) m += ", blas " + s.blas;
  if (!s.environment.empty()) m += ", environment " + s.environment;
  return m;
}

// The shards must be one run's, each once, all of them; DataError naming the first that is not.
void check_shard_set(const std::vector<ShardInfo>& shards) {
  const ShardInfo& first = shards.front();
  std::map<int, const ShardInfo*> seen;
  for (const ShardInfo& s : shards) {
    if (s.study != first.study || s.identity_sha256 != first.identity_sha256 ||
        s.num_trials != first.num_trials)
      throw DataError(s.dir.string() + ": a shard of another config, seed or study (" + s.study +
                      ", config identity " + s.identity_sha256.substr(0, 12) + ") than " +
                      first.dir.string() + " (" + first.study + ", " +
                      first.identity_sha256.substr(0, 12) + ")");
    if (s.count != first.count)
      throw DataError(s.dir.string() + ": " + shard_name(s) + ", but " + first.dir.string() +
                      " is of " + std::to_string(first.count) + " shards");
    if (const auto it = seen.find(s.index); it != seen.end())
      throw DataError(s.dir.string() + ": " + shard_name(s) + " again (also " +
                      it->second->dir.string() + ")");
    seen[s.index] = &s;
  }
  std::string missing;
  for (int k = 1; k <= first.count; ++k)
    if (!seen.count(k))
      missing +=
          (missing.empty() ? "" : ", ") +
          (first.dir.parent_path() / detail::shard_dir_name(first.run_name, {k, first.count}))
              .string();
  if (!missing.empty())
    throw DataError("missing shard(s) of " + std::to_string(first.count) + " of run " +
                    first.run_name + ": " + missing);
}

}  // namespace

ShardSpec parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 9 ||
        part.find_first_not_of("0123456789") != std::string::npos)
      return -1;
    return std::stoi(part);
  };
  const int k = slash == std::string::npos ? -1 : number(text.substr(0, slash));
  const int n = slash == std::string::npos ? -1 : number(text.substr(slash + 1));
  if (k < 1 || n < 1 || k > n)
    throw ConfigError("--shard '" + text + "': must be K/N with 1 <= K <= N, e.g. 2/3");
  return {k, n};
}

namespace detail {

fs::path run_shard(PreparedRun& p, const RunRequest& req, const CheckpointStore& store,
                   RunLog& log) {
  RunDirectory dir(p.final_dir(), req.force);
  const std::size_t n = p.plan->num_trials();
  const std::vector<std::size_t> mine = shard_trials(n, req.shard);
  log.line("study " + p.study->name() + ", run " + p.name + ", shard " +
           std::to_string(req.shard.index) + " of " + std::to_string(req.shard.count) + ": " +
           std::to_string(mine.size()) + " of " + std::to_string(n) + " trials on " +
           std::to_string(req.jobs) + " job(s)" + p.estimate);
  const TrialSubset subset(*p.plan, mine);
  const SubsetStore subset_store(store, mine);
  const auto tp = std::chrono::steady_clock::now();
  std::vector<TrialOutput> outputs;
  const std::string label = p.study->name() + " " + std::to_string(req.shard.index) + "/" +
                            std::to_string(req.shard.count);
  try {
    run_trials(
        subset, req.jobs, req.quiet, label, [&](const std::string& l) { log.line(l); }, &outputs,
        &subset_store, req.limits);
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal(), interrupted_message(e.signal(), store.count(), mine.size(), req));
  }
  p.stage("trials", tp);
  for (std::size_t k = 0; k < mine.size(); ++k)
    dir.write("trials/" + trial_file_name(mine[k]), trial_file_text(outputs[k]));
  dir.write("config.resolved.yaml", p.resolved_yaml);
  const auto ok = std::count_if(outputs.begin(), outputs.end(),
                                [](const TrialOutput& o) { return o.status == "ok"; });
  Json j;
  j["format"] = kShardFormat;
  j["study"] = p.study->name();
  j["run_name"] = p.name;
  j["config"] = req.config.string();
  j["shard"] = req.shard.index;
  j["shards"] = req.shard.count;
  j["num_trials"] = n;
  j["trials"] = mine;
  j["trials_ok"] = ok;
  j["identity_sha256"] = sha256_hex(p.identity());
  j["seed"] = p.env.seed;
  j["build"] = build_code();
  j["host"] = host_name();
  j["cpu"] = cpu_description();
  for (const auto& [key, value] : p.manifest.notes)
    if (key == "blas") j["blas"] = value;
  j["environment"] = Json::object();
  for (const auto& [name, value] : numeric_environment()) j["environment"][name] = value;
  j["jobs"] = req.jobs;
  j["command_line"] = req.command_line;
  j["start_time"] = p.manifest.start_time;
  j["end_time"] = utc_now();
  j["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.t0).count();
  j["inputs"] = inputs_json(describe_noted_inputs());
  dir.write("shard.json", j.dump(2) + "\n");
  log.line("shard in " + p.final_dir().string() + "; merge all " + std::to_string(req.shard.count) +
           " with `tabletop merge`");
  dir.write("log.txt", log.text());
  if (const int sig = interrupt_signal())
    throw Interrupted(sig, interrupted_message(sig, store.count(), mine.size(), req));
  dir.commit();
  store.remove();
  return p.final_dir();
}

}  // namespace detail

fs::path merge_shards(const Registry& registry, const MergeRequest& req) {
  if (req.shards.empty()) throw ConfigError("merge: no shard directories given");
  std::vector<ShardInfo> shards;
  for (const fs::path& d : req.shards) shards.push_back(read_shard(d));
  check_shard_set(shards);
  const ShardInfo& first = shards.front();
  // Every trial, checked (checksum) before anything is written.
  std::vector<TrialOutput> outputs(first.num_trials);
  for (const ShardInfo& s : shards)
    for (std::size_t i : s.trials)
      outputs[i] = detail::load_trial_file(s.dir / "trials" / detail::trial_file_name(i));

  detail::RunLog log(req.quiet);
  const InterruptScope interrupts;
  RunRequest run;
  run.config = first.dir / "config.resolved.yaml";
  run.name = req.name.empty() ? first.run_name : req.name;
  if (req.out_dir.empty())
    run.root_dir = first.dir.parent_path();  // beside the shards
  else
    run.out_dir = req.out_dir;
  run.force = req.force;
  run.data_root = req.data_root;
  run.command_line = req.command_line;
  run.quiet = req.quiet;
  run.no_memory_check = true;  // nothing runs
  detail::PreparedRun p = detail::prepare_run(registry, run, log);
  if (sha256_hex(p.identity()) != first.identity_sha256)
    throw DataError(run.config.string() +
                    ": does not resolve to the config the shards ran (edited, or read by a build "
                    "with other parameters)");
  if (p.plan->num_trials() != first.num_trials)
    throw DataError(run.config.string() + ": its plan has " + std::to_string(p.plan->num_trials()) +
                    " trials, the shards " + std::to_string(first.num_trials) +
                    " (is the data root the shards read?)");
  const RunLock lock(p.root / ("." + p.dir_name + ".lock"), p.final_dir());
  RunDirectory dir(p.final_dir(), req.force);
  std::string list;
  for (const ShardInfo& s : shards) {
    list += (list.empty() ? "" : ", ") + s.dir.string();
    p.manifest.notes.emplace_back(
        shard_name(s), "host " + s.host + making_of(s) + ", " + std::to_string(s.trials.size()) +
                           " trials, started " + s.start_time + ", " + format_duration(s.wall_s));
    for (const InputFile& f : s.inputs)
      if (std::none_of(p.manifest.inputs.begin(), p.manifest.inputs.end(),
                       [&](const InputFile& g) { return g.path == f.path; }))
        p.manifest.inputs.push_back(f);
  }
  p.manifest.notes.emplace_back("merged_from", std::to_string(shards.size()) + " shards: " + list);
  if (std::any_of(shards.begin(), shards.end(),
                  [&](const ShardInfo& s) { return making_of(s) != making_of(first); })) {
    const std::string why =
        "the shards were made by different builds, CPUs, OpenBLAS kernels or environments (see "
        "the shard notes): their trials can differ from an unsharded run's in the last digits";
    p.manifest.notes.emplace_back("shards_made_differently", why);
    log.line("note: " + why);
  }
  log.line("study " + p.study->name() + ", run " + p.name + ": merging " +
           std::to_string(first.num_trials) + " trials from " + std::to_string(shards.size()) +
           " shards");
  const MergedTrials merged(std::move(outputs));
  std::vector<TrialOutput> all;
  TrialTables tables = run_trials(
      *p.plan, 1, true, p.study->name(), [&](const std::string& l) { log.line(l); }, &all, &merged);
  const std::string headline = detail::write_run(p, dir, all, tables, log, first.config);
  if (const int sig = interrupt_signal()) throw Interrupted(sig, "interrupted; nothing written");
  dir.commit();
  detail::refuse_all_failed(all, p.final_dir());
  detail::print_summary(run, p, headline, log);
  return p.final_dir();
}

}  // namespace tabletop::harness
