#pragma once
// Occlusion-shaped hold-outs for real scenes: the cells of a map that a second, virtual camera
// would not see behind the real objects. On a recorded cloud there is no truth behind the real
// occluders, so predicting random held-out observed cells (k-fold) measures interpolation; the
// cells inside a virtual camera's shadows are observed (so they can be scored) but lie where
// an occluder hides them from another viewpoint, as the cells the real camera missed do.
//
// The map is a 2.5D height field over a grid in its own frame [m]: cell (w, v) spans
// [w, w + 1) x [v, v + 1) cell edges, index v * cols + w, origin at the corner of cell (0, 0),
// z up from the table.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace tabletop::maps {

/// 1 for each cell with a finite top (its observed height: 0 for table, the object's top for an
/// occupied cell) whose line of sight from `viewpoint` [m] to the centre of its top passes
/// through the column of another cell: one whose top is at least `min_blocker_height_m` and
/// above the line inside that cell's footprint. Cells with a non-finite top are unknown: they
/// neither block nor are hidden (0). The line is traversed cell by cell (Amanatides and Woo
/// 1987), exactly: the column is entered where the line is lowest inside the footprint.
/// Throws std::invalid_argument for sizes that do not match or a non-positive cell size.
std::vector<std::uint8_t> virtual_shadow(const std::vector<double>& top_m, int cols, int rows,
                                         double cell_m, const Eigen::Vector3d& viewpoint,
                                         double min_blocker_height_m);

/// Where the virtual cameras stand: on the side of the map opposite the real sensor, at
/// `distance_m` from the map's centre horizontally (0: as far as the real sensor) and
/// `height_m` above the table (0: as high as the real sensor), turned by each of `azimuths_deg`
/// about the vertical through the centre from the direction straight opposite the sensor. The
/// defaults are the real camera mirrored to the far side and turned 45 degrees either way: its
/// shadows are as long as the real occlusions and fall on cells the real camera saw.
struct VirtualViews {
  std::vector<double> azimuths_deg{-45.0, 0.0, 45.0};
  double height_m = 0.0;
  double distance_m = 0.0;
  double min_blocker_height_m = 0.02;
};
/// The viewpoints [m, map frame] for a map of cols x rows cells whose real sensor is at
/// `sensor_m` (map frame). Throws std::invalid_argument for a sensor straight above the centre
/// (no opposite side) with distance_m = 0.
std::vector<Eigen::Vector3d> virtual_viewpoints(int cols, int rows, double cell_m,
                                                const Eigen::Vector3d& sensor_m,
                                                const VirtualViews& views);

}  // namespace tabletop::maps
