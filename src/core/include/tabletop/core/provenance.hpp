#pragma once
// Provenance of a run: what built it, where it ran, with which seed and command line.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tabletop/core/inputs.hpp"

namespace tabletop {

struct BuildInfo {
  std::string version, build_type, cxx_flags, compiler, source_dir, default_data_root;
  std::vector<std::pair<std::string, std::string>> libraries;  // name, version
};
BuildInfo build_info();

struct GitState {
  std::string commit;  // empty when the source is not a git checkout
  bool dirty = false;
};
GitState git_state(const std::string& source_dir);

std::string host_name();
/// ISO-8601 UTC time of now, e.g. 2026-12-13T11:26:11Z.
std::string utc_now();

struct Manifest {
  std::string study, run_name, command_line, start_time, end_time, data_root;
  std::uint64_t seed = 0;
  int jobs = 1;
  std::vector<std::pair<std::string, double>> stage_seconds;
  std::vector<std::pair<std::string, std::string>> notes;      // free-form facts of the run
  std::vector<std::pair<std::string, std::string>> libraries;  // beyond build_info()'s
  std::vector<InputFile> inputs;  // every data file read (paths under data_root relative to it)
};
/// manifest.json: the Manifest plus build, git, host and core count.
std::string manifest_json(const Manifest& m);

}  // namespace tabletop
