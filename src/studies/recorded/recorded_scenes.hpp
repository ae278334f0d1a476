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
#include "tabletop/maps/virtual_shadow.hpp"
#include "tabletop/segment/support_plane.hpp"

namespace tabletop::studies::recorded {

/// The recorded clouds of a run.
/// The selection, in this order: the folder's .pcd files in natural order; those matching any
/// of `files` (names or shell globs, e.g. learn1*.pcd; empty: all), in natural order; every
/// `every`-th of them from the first; at most `max_scenes` of those.
struct Folder {
  std::string dir = "mosd/learn";  // relative: under the data root
  std::vector<std::string> files;  // names or globs of files in dir; empty: all
  int every = 1;                   // every n-th file of the selection
  int max_scenes = 0;              // the first N of the selection; 0: all
  std::string file;                // only this file of the folder (empty: every file)
};

/// recorded.dir, recorded.files, recorded.every and recorded.max_scenes, filling the Folder at
/// `path`.
template <class O, class... Path>
void add_folder_keys(OptionSchema<O>& s, Path... path) {
  s.add("recorded.dir", "Folder of PCD files (relative paths are under the data root).", path...,
        &Folder::dir);
  s.add("recorded.files",
        "Only the folder's files with these names or matching these shell globs (e.g. "
        "[learn1*.pcd, learn3.pcd]), in natural order; a name or glob matching nothing is an "
        "error. Empty: every file.",
        path..., &Folder::files);
  s.add("recorded.every", {1, 100000},
        "Every n-th file of the selection, from the first (e.g. 5 spreads a run over mOSD's "
        "categories, which its file order groups).",
        path..., &Folder::every);
  s.add("recorded.max_scenes", {0, 100000},
        "At most the first N files of the selection (after recorded.files and recorded.every); "
        "0: all.",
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

/// recorded.shadow.*: the virtual cameras of the occlusion-shaped hold-out, filling the
/// maps::VirtualViews at `path`.
template <class O, class... Path>
void add_shadow_keys(OptionSchema<O>& s, Path... path) {
  using V = maps::VirtualViews;
  s.add("recorded.shadow.azimuths_deg", {-180.0, 180.0},
        "Occlusion-shaped hold-out: a virtual camera for each of these turns [deg] about the "
        "vertical through the map's centre, from the direction straight opposite the real "
        "sensor; the observed cells it would not see behind the real objects are held out.",
        path..., &V::azimuths_deg);
  s.add("recorded.shadow.height_m", {0.0, 10.0},
        "Height of the virtual cameras above the table [m]; 0: the real sensor's (lower: "
        "longer shadows).",
        path..., &V::height_m);
  s.add("recorded.shadow.distance_m", {0.0, 100.0},
        "Horizontal distance of the virtual cameras from the map's centre [m]; 0: the real "
        "sensor's.",
        path..., &V::distance_m);
  s.add("recorded.shadow.min_blocker_height_m", {0.0, 1.0},
        "Only cells at least this high hide what is behind them [m] (above the table's noise).",
        path..., &V::min_blocker_height_m);
}

/// For each virtual view, the cells of a height field (NaN: unknown) it would not see.
std::vector<std::vector<std::uint8_t>> shadow_holdouts(const std::vector<double>& top_m, int cols,
                                                       int rows, double cell_m,
                                                       const Eigen::Vector3d& sensor_m,
                                                       const maps::VirtualViews& views);

/// The one rule for every path in a config (folders, files, meshes): an absolute path is used
/// as it is, a relative one is under the data root (Params::fail naming `key` when there is no
/// data root).
std::filesystem::path resolve_path(const std::string& dir, const std::string& key,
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
