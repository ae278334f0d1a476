#pragma once
// Provenance of a run: what built it, where it ran, with which seed and command line.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tabletop/core/inputs.hpp"

namespace tabletop {

struct BuildInfo {
  std::string version, build_type, cxx_flags, compiler;
  // The commit and dirty state of the checkout the binary was built from, recorded when it was
  // built (cmake/git_state.cmake): a later edit or a copy of the checkout does not change them.
  // The commit is empty when the source was not a git checkout.
  std::string git_commit;
  bool git_dirty = false;
  std::vector<std::pair<std::string, std::string>> libraries;  // name, version
};
BuildInfo build_info();
/// "<commit>" or "<commit> (dirty)", or the version when there is no commit: what a run's
/// trials were computed by.
std::string build_code();

/// Where the running binary finds what it ships with, relative to itself (never the path of
/// the checkout it was compiled in, which may have moved):
/// - installed (`cmake --install`): <prefix>/bin/tabletop with <prefix>/share/tabletop/plot.py,
///   experiments/ and docs/; default data root <prefix>/share/tabletop/data when it exists;
/// - in a checkout: the nearest folder above the binary holding scripts/plot.py and
///   CMakeLists.txt (build/ or any folder under the checkout); default data root ../shared/data
///   beside that checkout when it exists.
/// TABLETOP_PLOT_SCRIPT, TABLETOP_EXPERIMENTS and TABLETOP_DATA (or --data-root) override.
struct Resources {
  std::string layout;  // "installed", "checkout" or "none" (nothing found)
  std::string program, plot_script, experiments, default_data_root;  // empty when absent
};
Resources resources();

std::string host_name();
/// The first processor's model name, vendor, family and model from /proc/cpuinfo, e.g.
/// "AMD EPYC (AuthenticAMD family 26 model 2)"; empty where there is no /proc/cpuinfo. OpenBLAS
/// picks its kernels by it, and their rounding differs (README, "Speed").
std::string cpu_description();
/// The environment variables that choose OpenBLAS's kernels or any library's threads: every
/// OPENBLAS_*, GOTO_* and OMP_* that is set, sorted by name.
std::vector<std::pair<std::string, std::string>> numeric_environment();
/// ISO-8601 UTC time of now, e.g. 2026-12-13T11:26:11Z.
std::string utc_now();

struct Manifest {
  std::string study, run_name, command_line, start_time, end_time, data_root;
  std::string plot_script;  // the plot.py that drew the figures (empty: none was run)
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
