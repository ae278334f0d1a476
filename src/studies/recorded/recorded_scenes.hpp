#pragma once
// What the recorded-data modes of the studies share: the folder of PCD files a config names and
// its keys, each cloud with its table plane, and the k-fold split of observed cells that scores
// a real scene (there is no ground truth behind real occluders).
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tabletop/core/options.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/harness/study.hpp"
#include "tabletop/io/pcd.hpp"
#include "tabletop/segment/support_plane.hpp"

namespace tabletop::studies::recorded {

/// The recorded clouds of a run.
struct Folder {
  std::string dir = "mosd/learn";  // relative: under the data root
  int max_scenes = 0;              // the first N files in natural order; 0: all
  std::string file;                // only this file of the folder (empty: every file)
};

/// recorded.dir and recorded.max_scenes, filling the Folder at `path`.
template <class O, class... Path>
void add_folder_keys(OptionSchema<O>& s, Path... path) {
  s.add("recorded.dir", "Folder of PCD files (relative paths are under the data root).", path...,
        &Folder::dir);
  s.add("recorded.max_scenes", {0, 100000}, "Use only the first N files (natural order); 0: all.",
        path..., &Folder::max_scenes);
}
/// recorded.file.
template <class O, class... Path>
void add_file_key(OptionSchema<O>& s, Path... path) {
  s.add("recorded.file", "Use only this file of the folder (empty: every file).", path...,
        &Folder::file);
}
/// recorded.plane_inlier_distance_m, filling the double at `path`.
template <class O, class... Path>
void add_plane_key(OptionSchema<O>& s, Path... path) {
  s.add("recorded.plane_inlier_distance_m", {1e-4, 0.2},
        "RANSAC inlier distance of the table plane [m].", path...);
}
/// recorded.folds, filling the int at `path`.
template <class O, class... Path>
void add_folds_key(OptionSchema<O>& s, Path... path) {
  s.add("recorded.folds", {2, 50}, "k of the k-fold evaluation over the observed cells.", path...);
}

/// A folder named by a config key: relative ones are under the data root (Params::fail naming
/// `key` when there is none).
std::filesystem::path resolve_dir(const std::string& dir, const std::string& key,
                                  const harness::RunEnv& env, const Params& p);

/// The files of the folder (natural order), limited as it says; bad settings are ConfigErrors
/// naming the key.
std::vector<std::filesystem::path> files(const Folder& folder, const harness::RunEnv& env,
                                         const Params& p);

struct TableScene {
  io::PointCloud cloud;
  segment::PlaneFit plane;
};
/// Reads the cloud and fits its table plane (seeded by the master seed and the file name);
/// DataError naming the file when there is no plane.
TableScene load_table_scene(const std::filesystem::path& file, double inlier_distance_m,
                            std::uint64_t seed);

/// The table frame of a fitted plane: z = the plane's normal (towards the camera), x = the
/// camera's x axis projected on the plane (its y when x is along the normal), the origin `point`
/// dropped onto the plane. Maps camera-frame points to the table frame.
Eigen::Isometry3d table_from_camera(const segment::PlaneFit& plane, const Eigen::Vector3d& point);

/// The mOSD labelling: label 0 invalid, 1-9 table parts, 10 k + j part j of object k (k >= 2).
/// The object of a label, or -1 (table, invalid, or unlabelled).
int mosd_object(std::uint32_t label);

/// The fold (0 .. folds - 1) of each of n observed cells: a seeded shuffle dealt round-robin, so
/// the folds differ in size by at most one.
std::vector<int> fold_assignment(std::size_t n, int folds, Rng& rng);

}  // namespace tabletop::studies::recorded
