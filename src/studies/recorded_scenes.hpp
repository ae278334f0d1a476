#pragma once
// What the recorded-data modes of the studies share: the PCD files a config names, and each
// cloud with its table plane.
#include <filesystem>
#include <vector>

#include "tabletop/core/params.hpp"
#include "tabletop/io/pcd.hpp"
#include "tabletop/segment/support_plane.hpp"
#include "tabletop/studies/study.hpp"

namespace tabletop::studies {

/// `recorded.dir` as a path: relative ones are under the data root (a ConfigError naming the key
/// when there is none).
std::filesystem::path recorded_dir(const Params& p, const RunEnv& env);

/// The files of `recorded.dir` (relative to the data root, or absolute), in natural order,
/// the first `recorded.max_scenes` (0: all); only `recorded.file` when the schema declares it
/// and it is set. Bad settings are ConfigErrors naming the key.
std::vector<std::filesystem::path> recorded_files(const Params& p, const RunEnv& env);

struct TableScene {
  io::PointCloud cloud;
  segment::PlaneFit plane;
};
/// Reads the cloud and fits its table plane (seeded by the master seed and the file name);
/// DataError naming the file when there is no plane.
TableScene load_table_scene(const std::filesystem::path& file, double inlier_distance_m,
                            std::uint64_t seed);

}  // namespace tabletop::studies
