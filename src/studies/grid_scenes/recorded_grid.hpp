#pragma once
// Studies 1 and 2 on recorded table tops: a cloud's table plane, its evidence grid on the table
// (maps::CloudGrid) and its keys, the evidence of the points as log-odds per cell, and, for the
// exploration study, the grid as a GridScene whose truth is the labelled objects' footprints.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "grid_scenes/grid_scenes.hpp"
#include "recorded/recorded_scenes.hpp"
#include "tabletop/core/options.hpp"
#include "tabletop/maps/cloud_grid.hpp"

namespace tabletop::studies::grid_scenes {

/// recorded.dir, recorded.max_scenes and the grid keys (cell size, heights, table band, plane
/// inlier distance, largest side) of the recorded options R at `path`: R has the members
/// folder, grid (maps::CloudGridParams) and plane_inlier_distance_m.
template <class R, class O, class... Path>
void add_cloud_grid_keys(OptionSchema<O>& s, Path... path) {
  using Grid = maps::CloudGridParams;
  recorded::add_folder_keys(s, path..., &R::folder);
  s.add("recorded.cell_size_m", {0.001, 1.0}, "Grid cell edge [m].", path..., &R::grid,
        &Grid::cell_size_m);
  s.add("recorded.min_height_m", {0.0, 1.0},
        "Points higher than this above the table are object points [m].", path..., &R::grid,
        &Grid::min_height_m);
  s.add("recorded.max_height_m", {0.01, 5.0}, "Points higher than this are ignored [m].", path...,
        &R::grid, &Grid::max_height_m);
  s.add("recorded.table_band_m", {0.0, 0.2},
        "Points within this of the plane are table surface [m].", path..., &R::grid,
        &Grid::table_band_m);
  recorded::add_plane_key(s, path..., &R::plane_inlier_distance_m);
  s.add("recorded.max_cells_per_side", {8, 5000}, "Refuse grids larger than this per side.",
        path..., &R::grid, &Grid::max_cells_per_side);
}

/// recorded.p_point_occupied and recorded.p_point_free of R (members of those names).
template <class R, class O, class... Path>
void add_point_evidence_keys(OptionSchema<O>& s, Path... path) {
  s.add("recorded.p_point_occupied", {0.5001, 0.999},
        "Evidence of one object point for its cell's occupancy.", path..., &R::p_point_occupied);
  s.add("recorded.p_point_free", {0.001, 0.4999}, "Evidence of one table point (p(occ) < 0.5).",
        path..., &R::p_point_free);
}

/// The points' evidence per cell as log-odds: an occupied cell's object points times
/// logit(p_point_occupied), a free cell's table points times logit(p_point_free) (independent
/// measurements), 0 for occluded and unknown cells.
std::vector<double> point_log_odds(const maps::CloudGrid& g, double p_point_occupied,
                                   double p_point_free);

/// A recorded table top for exploration.
struct RecordedGridScene {
  std::string name;  // the file's name
  GridScene scene;   // truth: the objects' footprints; camera: the points' evidence
  std::size_t objects = 0;
};

/// Reads a labelled cloud, fits its table, projects it to the grid (DataError naming the file
/// when it has no `label` field or no labelled object), and makes the scene: the camera's map
/// from the points' evidence, the truth from the objects' footprints (maps::object_footprints),
/// the arm's anchor at the sensor's projection on the table.
RecordedGridScene load_recorded_grid_scene(const std::filesystem::path& file,
                                           const maps::CloudGridParams& grid,
                                           double plane_inlier_distance_m, double p_point_occupied,
                                           double p_point_free, std::uint64_t seed);

}  // namespace tabletop::studies::grid_scenes
