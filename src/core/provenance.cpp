#include "tabletop/core/provenance.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "git_state.h"

namespace tabletop {

BuildInfo build_info() {
  BuildInfo b;
  b.version = TABLETOP_VERSION;
  b.build_type = TABLETOP_BUILD_TYPE;
  b.cxx_flags = TABLETOP_CXX_FLAGS;
#if defined(__clang__)
  b.compiler = std::string("clang++ ") + __clang_version__;
#else
  b.compiler = std::string("g++ ") + __VERSION__;
#endif
  b.git_commit = TABLETOP_GIT_COMMIT;
  b.git_dirty = TABLETOP_GIT_DIRTY;
  b.libraries.emplace_back("eigen", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                        std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                        std::to_string(EIGEN_MINOR_VERSION));
  return b;
}

std::string build_code() {
  const BuildInfo b = build_info();
  return b.git_commit.empty() ? b.version : b.git_commit + (b.git_dirty ? " (dirty)" : "");
}

Resources resources() {
  namespace fs = std::filesystem;
  Resources r;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return r;
  r.program = exe.string();
  const fs::path share = exe.parent_path().parent_path() / "share" / "tabletop";
  if (fs::is_regular_file(share / "plot.py", ec)) {
    r.layout = "installed";
    r.plot_script = (share / "plot.py").string();
    if (fs::is_directory(share / "experiments", ec))
      r.experiments = (share / "experiments").string();
    if (fs::is_directory(share / "data", ec)) r.default_data_root = (share / "data").string();
    return r;
  }
  r.layout = "none";
  for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / "scripts" / "plot.py", ec) &&
        fs::is_regular_file(dir / "CMakeLists.txt", ec)) {
      r.layout = "checkout";
      r.plot_script = (dir / "scripts" / "plot.py").string();
      r.experiments = (dir / "experiments").string();
      const fs::path data = (dir.parent_path() / "shared" / "data").lexically_normal();
      if (fs::is_directory(data, ec)) r.default_data_root = data.string();
      break;
    }
  }
  return r;
}

std::string host_name() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "";
  return buf;
}

std::string cpu_description() {
  std::ifstream in("/proc/cpuinfo");
  std::map<std::string, std::string> first;  // the first processor's fields
  for (std::string line; std::getline(in, line) && !line.empty();) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    key.erase(key.find_last_not_of(" \t") + 1);
    const auto start = line.find_first_not_of(' ', colon + 1);
    first.emplace(key, start == std::string::npos ? "" : line.substr(start));
  }
  const auto field = [&](const char* k) { return first.count(k) ? first.at(k) : std::string(); };
  std::string d = field("model name");
  if (!field("vendor_id").empty())
    d += (d.empty() ? "" : " ") + std::string("(") + field("vendor_id") + " family " +
         field("cpu family") + " model " + field("model") + ")";
  return d;
}

std::vector<std::pair<std::string, std::string>> numeric_environment() {
  std::vector<std::pair<std::string, std::string>> vars;
  for (char** e = environ; e && *e; ++e) {
    const std::string kv = *e;
    const auto eq = kv.find('=');
    if (eq == std::string::npos) continue;
    const std::string name = kv.substr(0, eq);
    for (const char* prefix : {"OPENBLAS_", "GOTO_", "OMP_"})
      if (name.rfind(prefix, 0) == 0) vars.emplace_back(name, kv.substr(eq + 1));
  }
  std::sort(vars.begin(), vars.end());
  return vars;
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string manifest_json(const Manifest& m) {
  const BuildInfo b = build_info();
  const Resources res = resources();
  nlohmann::ordered_json j;
  j["study"] = m.study;
  j["run_name"] = m.run_name;
  j["seed"] = m.seed;
  j["command_line"] = m.command_line;
  j["start_time"] = m.start_time;
  j["end_time"] = m.end_time;
  j["jobs"] = m.jobs;
  j["data_root"] = m.data_root;
  j["git"] = {{"commit", b.git_commit},
              {"dirty", b.git_dirty},
              {"recorded", "when the binary was built, from the checkout it was built from"}};
  j["program"] = {{"path", res.program},
                  {"layout", res.layout},
                  {"plot_script", m.plot_script},
                  {"experiments", res.experiments}};
  nlohmann::ordered_json libs;
  for (const auto& [name, version] : b.libraries) libs[name] = version;
  for (const auto& [name, version] : m.libraries) libs[name] = version;
  j["build"] = {{"tabletop_version", b.version},
                {"build_type", b.build_type},
                {"cxx_flags", b.cxx_flags},
                {"compiler", b.compiler},
                {"libraries", libs}};
  j["host"] = {{"name", host_name()},
               {"cores", std::thread::hardware_concurrency()},
               {"cpu", cpu_description()}};
  nlohmann::ordered_json environment = nlohmann::ordered_json::object();
  for (const auto& [name, value] : numeric_environment()) environment[name] = value;
  j["environment"] = environment;
  nlohmann::ordered_json stages;
  for (const auto& [name, s] : m.stage_seconds) stages[name] = s;
  j["stage_seconds"] = stages;
  nlohmann::ordered_json notes;
  for (const auto& [k, v] : m.notes) notes[k] = v;
  j["notes"] = notes;
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (const InputFile& f : m.inputs)
    inputs.push_back({{"path", f.path}, {"bytes", f.bytes}, {"sha256", f.sha256}});
  j["inputs"] = inputs;
  return j.dump(2) + "\n";
}

}  // namespace tabletop
