#include "tabletop/core/provenance.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>
#include <thread>

namespace tabletop {
namespace {

std::string run_command(const std::string& cmd) {
  std::array<char, 256> buf{};
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return out;
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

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
  b.source_dir = TABLETOP_SOURCE_DIR;
  b.default_data_root = TABLETOP_DEFAULT_DATA_ROOT;
  b.libraries.emplace_back("eigen", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                        std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                        std::to_string(EIGEN_MINOR_VERSION));
  return b;
}

GitState git_state(const std::string& source_dir) {
  GitState g;
  const std::string base = "git -C '" + source_dir + "' ";
  g.commit = run_command(base + "rev-parse HEAD 2>/dev/null");
  if (!g.commit.empty())
    g.dirty = !run_command(base + "status --porcelain --untracked-files=no 2>/dev/null").empty();
  return g;
}

std::string host_name() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "";
  return buf;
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
  const GitState g = git_state(b.source_dir);
  nlohmann::ordered_json j;
  j["study"] = m.study;
  j["run_name"] = m.run_name;
  j["seed"] = m.seed;
  j["command_line"] = m.command_line;
  j["start_time"] = m.start_time;
  j["end_time"] = m.end_time;
  j["jobs"] = m.jobs;
  j["data_root"] = m.data_root;
  j["git"] = {{"commit", g.commit}, {"dirty", g.dirty}};
  nlohmann::ordered_json libs;
  for (const auto& [name, version] : b.libraries) libs[name] = version;
  for (const auto& [name, version] : m.libraries) libs[name] = version;
  j["build"] = {{"tabletop_version", b.version},
                {"build_type", b.build_type},
                {"cxx_flags", b.cxx_flags},
                {"compiler", b.compiler},
                {"libraries", libs}};
  j["host"] = {{"name", host_name()}, {"cores", std::thread::hardware_concurrency()}};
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
