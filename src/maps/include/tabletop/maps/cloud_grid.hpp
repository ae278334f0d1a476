#pragma once
// Projection of a recorded table-top cloud into a 2D evidence grid on the table plane: which cells
// hold objects, which show bare table, and which were hidden from the sensor by the objects (the
// real occlusions whose occupancy study 1 predicts).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tabletop::maps {

/// What the cloud says about one cell.
enum class CellEvidence : std::uint8_t {
  kUnknown = 0,   // no point and not behind an object: a hole, or table outside the sensor's view
  kFree = 1,      // table surface seen, no object point
  kOccupied = 2,  // at least one object point
  kOccluded = 3,  // no point, and the sensor's ray (projected on the table) crosses an object cell
};

struct CloudGridParams {
  double cell_size_m = 0.01;     // edge of one square cell
  double min_height_m = 0.01;    // points higher than this above the plane are object points
  double max_height_m = 0.40;    // points higher than this are ignored (clutter, people, shelves)
  double table_band_m = 0.01;    // points with |height| below this count as table surface
  int max_cells_per_side = 200;  // DataError if the table extent needs more columns or rows
};

struct CloudGrid {
  int cols = 0;              // cells along table x (index w)
  int rows = 0;              // cells along table y (index v)
  double cell_size_m = 0.0;  // edge of one square cell
  // Rigid transform from the sensor frame to the table frame. Table frame: z = plane normal (up,
  // towards the sensor), x = the sensor's x axis projected onto the plane (the sensor's y axis if x
  // is parallel to the normal), y = z cross x; origin on the plane at the grid's corner, i.e. the
  // lower corner of cell (0, 0). A table-frame point (x, y, z) [m] lies in cell
  // (w, v) = (floor(x / cell_size_m), floor(y / cell_size_m)) at height z above the table.
  Eigen::Isometry3d table_from_sensor = Eigen::Isometry3d::Identity();
  // The sensor position projected onto the table, in continuous cell units (w, v): cell (w, v)
  // spans [w, w + 1) x [v, v + 1). Usually outside the grid (the sensor is in front of the table).
  Eigen::Vector2d sensor_cell = Eigen::Vector2d::Zero();
  Eigen::Vector3d sensor_m = Eigen::Vector3d::Zero();  // the sensor in the table frame [m]
  std::vector<CellEvidence> evidence;                  // index = v * cols + w
  std::vector<int> object_points;                      // object points per cell, same indexing
  std::vector<int> table_points;     // table-surface points per cell, same indexing
  std::vector<double> top_height_m;  // highest object point per cell [m]; NaN: none

  int index(int w, int v) const { return v * cols + w; }
  CellEvidence at(int w, int v) const { return evidence[static_cast<std::size_t>(index(w, v))]; }
  /// Number of cells holding evidence `e`.
  int count(CellEvidence e) const;
};

/// Builds the evidence grid of one cloud.
///  * points [m], sensor frame; non-finite points are skipped. sensor_origin [m], same frame.
///  * plane_normal . x + plane_offset = 0 is the table plane (as from segment::fit_support_plane);
///    the normal must point up, towards the sensor; it is normalised here (offset scaled with it).
///  * table_inliers: indices into `points` of the plane's inliers. Grid extent: the bounding
///    rectangle, in the table frame, of the finite inliers, so the grid covers the table that was
///    seen: cols = floor(extent_x / cell_size_m) + 1, rows likewise.
///  * Each finite point is projected straight down onto the table (height = normal . p + offset);
///    points outside the grid are dropped. height in (min_height_m, max_height_m] -> object point;
///    otherwise |height| < table_band_m -> table point; anything else is ignored.
///  * Evidence per cell: >= 1 object point -> kOccupied; else >= 1 table point -> kFree; else
///    kOccluded when the straight 2D segment from sensor_cell to the cell centre passes through a
///    kOccupied cell before reaching the cell (cells walked exactly, Amanatides-Woo, after clipping
///    the segment to the grid; the sensor's own cell counts if it is in the grid); else kUnknown.
///    The 2D shadow ignores object heights: it runs to the grid edge, but cells in it whose table
///    surface was seen stay kFree.
/// Throws tabletop::DataError naming the field and value for: invalid params (cell_size_m <= 0,
/// max_height_m <= min_height_m, table_band_m < 0, max_cells_per_side < 1), a zero or non-finite
/// normal, offset or sensor_origin, an inlier index outside [0, points.size()), no finite inlier,
/// or an extent needing more than max_cells_per_side cells on a side.
CloudGrid project_cloud_to_grid(const std::vector<Eigen::Vector3f>& points,
                                const Eigen::Vector3f& sensor_origin,
                                const Eigen::Vector3d& plane_normal, double plane_offset,
                                const std::vector<int>& table_inliers,
                                const CloudGridParams& params);

}  // namespace tabletop::maps
