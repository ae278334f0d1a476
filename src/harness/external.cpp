// Outside methods: `tabletop export` writes what a method may see of every trial (a bundle), and
// `tabletop score` checks an outside method's predictions against it and runs the study with
// that method beside its own (the plan reads the predictions in its trials); an interactive
// study's outside method is an agent its trials ask instead (agent_process.hpp).
#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "manifest_file.hpp"
#include "run_steps.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"
#include "tabletop/core/interrupt.hpp"
#include "tabletop/core/provenance.hpp"
#include "tabletop/core/run_dir.hpp"
#include "tabletop/harness/agent_process.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace tabletop::harness {
namespace {

constexpr const char* kBundleFormat = "tabletop-bundle-1";

Json cell_json(const Cell& c) {
  if (const auto* i = std::get_if<std::int64_t>(&c)) return *i;
  if (const auto* d = std::get_if<double>(&c)) return *d;
  if (const auto* s = std::get_if<std::string>(&c)) return *s;
  return nullptr;
}

Json files_json(const UnitFiles& files) {
  Json a = Json::array();
  for (const auto& [path, content] : files)
    a.push_back({{"path", path}, {"bytes", content.size()}, {"sha256", sha256_hex(content)}});
  return a;
}

// The prediction files of one unit's folder, relative to it.
std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (it->is_regular_file()) out.insert(it->path().lexically_relative(dir).string());
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

fs::path export_bundle(const Registry& registry, const ExportRequest& req) {
  detail::RunLog log(req.run.quiet);
  const InterruptScope interrupts;
  RunRequest run = req.run;
  run.force = true;            // no run directory is written; `out` is checked below
  run.no_memory_check = true;  // nor are trials run (a built-in method's predictions: one unit
                               // at a time)
  detail::PreparedRun p = detail::prepare_run(registry, run, log);
  const std::vector<ExportUnit> units = p.plan->export_units();
  if (units.empty() && p.plan->interactive())
    throw ConfigError(req.run.config.string() + ": " + p.study->name() +
                      "'s methods act on what they found: nothing to export; score an agent "
                      "with `tabletop score CONFIG --agent CMD` (docs/external-methods.md)");
  if (units.empty())
    throw ConfigError(req.run.config.string() + ": " + p.study->name() +
                      " cannot be exported (with this source) yet; see docs/external-methods.md");
  if (fs::exists(req.out) && !req.run.force)
    throw IoError(req.out.string() + ": exists; choose another --out or pass --force");
  RunDirectory dir(req.out, req.run.force);
  log.line("exporting " + std::to_string(units.size()) + " units of " + p.study->name());
  const UnitFiles shared = p.plan->shared_files();
  for (const auto& [path, content] : shared) dir.write("shared/" + path, content);
  Json list = Json::array();
  for (std::size_t u = 0; u < units.size(); ++u) {
    check_interrupt();
    const UnitFiles files = p.plan->export_files(u);
    for (const auto& [path, content] : files)
      dir.write("units/" + units[u].id + "/" + path, content);
    Json key = Json::object();
    for (const auto& [column, value] : units[u].key) key[column] = cell_json(value);
    list.push_back({{"id", units[u].id}, {"key", key}, {"files", files_json(files)}});
    for (const std::string& m : req.predictions_of)
      for (const auto& [path, content] : p.plan->method_predictions(u, m))
        dir.write("predictions/" + m + "/" + units[u].id + "/" + path, content);
  }
  Json b;
  b["format"] = kBundleFormat;
  b["study"] = p.study->name();
  b["config"] = req.run.config.string();
  b["identity_sha256"] = sha256_hex(p.config_identity());
  b["seed"] = p.env.seed;
  b["build"] = build_code();
  b["created"] = utc_now();
  b["docs"] = "docs/external-methods.md#" + p.study->name();
  b["predictions_of"] = req.predictions_of;
  if (!shared.empty()) b["shared"] = files_json(shared);
  b["units"] = list;
  dir.write("bundle.json", b.dump(2) + "\n");
  dir.write("config.resolved.yaml", p.resolved_yaml);
  dir.commit();
  log.line("bundle in " + req.out.string());
  return req.out;
}

void serve_agent(const Registry& registry, const RunRequest& request, const std::string& method) {
  detail::RunLog log(true);
  RunRequest run = request;
  run.force = true;            // nothing is written
  run.no_memory_check = true;  // nor are trials run
  detail::PreparedRun p = detail::prepare_run(registry, run, log);
  if (!p.plan->interactive())
    throw ConfigError(request.config.string() + ": " + p.study->name() +
                      "'s methods do not act: there is no agent to serve");
  p.plan->serve_agent(method, std::cin, std::cout);
}

void StudyPlan::serve_agent(const std::string&, std::istream&, std::ostream&) const {
  throw ConfigError("this study's methods do not act: there is no agent to serve");
}

namespace detail {

void check_external(PreparedRun& p, const RunRequest& req) {
  const ExternalMethod& m = *req.external;
  if (m.name.empty() ||
      m.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                               "0123456789._-") != std::string::npos)
    throw ConfigError("--method '" + m.name +
                      "': must be a plain name (letters, digits, '.', '-', '_')");
  if (!m.agent.empty()) {
    if (!p.plan->interactive())
      throw ConfigError("--agent: " + p.study->name() +
                        "'s methods do not act; export a bundle and score predictions with "
                        "--bundle and --predictions (docs/external-methods.md)");
    check_agent_speaks_protocol(m.agent, m.agent_timeout_s, p.study->name());
    p.manifest.notes.emplace_back("external_method", m.name + ", agent " + m.agent);
    return;
  }
  if (p.plan->interactive())
    throw ConfigError("--predictions: " + p.study->name() +
                      "'s methods act on what they found, so they cannot be scored from files; "
                      "score an agent with --agent CMD (docs/external-methods.md)");
  const fs::path file = req.bundle / "bundle.json";
  if (!fs::is_regular_file(file))
    throw DataError(req.bundle.string() +
                    ": not a bundle (no bundle.json; tabletop export writes "
                    "one)");
  const Json b = read_manifest(file, kBundleFormat);
  if (!b.contains("units") || !b["units"].is_array())
    throw DataError(file.string() + ": field 'units' is missing or not a list");
  if (b.value("identity_sha256", "") != sha256_hex(p.config_identity()))
    throw DataError(file.string() + ": a bundle of another config (study " + b.value("study", "?") +
                    ", config " + b.value("config", "?") +
                    "): export this config, with the same --set values, and predict from that");
  const std::vector<ExportUnit> units = p.plan->export_units();
  if (b["units"].size() != units.size())
    throw DataError(file.string() + ": " + std::to_string(b["units"].size()) + " units, but the " +
                    "config has " + std::to_string(units.size()));
  if (!fs::is_directory(m.predictions))
    throw DataError(m.predictions.string() + ": no such predictions folder");
  std::set<std::string> read;
  for (std::size_t u = 0; u < units.size(); ++u) {
    if (b["units"][u].value("id", "") != units[u].id)
      throw DataError(file.string() + ": unit " + std::to_string(u) + " is not " + units[u].id);
    const fs::path dir = m.predictions / units[u].id;
    // A unit without input (it exported only status.json: no view, an exploration that had
    // stopped) expects no prediction; its folder may be absent.
    const Json& files = b["units"][u].contains("files") ? b["units"][u]["files"] : Json::array();
    if (files.size() == 1 && files[0].is_object() && files[0].value("path", "") == "status.json")
      continue;
    if (!fs::is_directory(dir))
      throw DataError(dir.string() + ": missing (the predictions of unit " + units[u].id + ")");
    for (const std::string& f : p.plan->check_predictions(u, dir))
      read.insert((fs::path(units[u].id) / f).string());
  }
  for (const std::string& f : files_under(m.predictions))
    if (!read.count(f)) {
      std::vector<std::string> expected;
      for (const std::string& r : read)
        if (r.rfind(units.front().id + "/", 0) == 0)
          expected.push_back(r.substr(units.front().id.size() + 1));
      throw DataError((m.predictions / f).string() + ": not a prediction file of " +
                      p.study->name() + " (each unit's folder holds " + joined(expected) + ")");
    }
  p.manifest.notes.emplace_back("external_method",
                                m.name + ", predictions " + fs::absolute(m.predictions).string());
  p.manifest.notes.emplace_back(
      "bundle", fs::absolute(req.bundle).string() + ", identity " + b.value("identity_sha256", ""));
}

}  // namespace detail
}  // namespace tabletop::harness
