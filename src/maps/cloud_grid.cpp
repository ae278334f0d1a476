#include "tabletop/maps/cloud_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "tabletop/core/error.hpp"

namespace tabletop::maps {
namespace {

constexpr const char* kFn = "project_cloud_to_grid";
// Points this close [m] outside the grid's edges still count in the edge cells: the inliers that
// define the extent must not fall out of the grid by rounding.
constexpr double kEdgeTolerance_m = 1e-9;

template <typename T>
[[noreturn]] void bad(const std::string& field, const std::string& rule, const T& value) {
  std::ostringstream s;
  s << kFn << ": " << field << " " << rule << ", got " << value;
  throw DataError(s.str());
}

// Axes of the table frame expressed in the sensor frame (rows of the rotation).
Eigen::Matrix3d table_rotation(const Eigen::Vector3d& up) {
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - up.x() * up;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - up.y() * up;  // sensor x parallel to normal
  x.normalize();
  const Eigen::Vector3d y = up.cross(x);
  Eigen::Matrix3d r;
  r.row(0) = x.transpose();
  r.row(1) = y.transpose();
  r.row(2) = up.transpose();
  return r;
}

// True when the 2D segment from `start` (cell units) to the centre of cell (tw, tv) passes through
// an occupied cell before reaching (tw, tv). Amanatides & Woo's exact traversal, parametrised by
// t in [0, 1] along the segment, started where the segment enters the grid.
bool ray_blocked(const Eigen::Vector2d& start, int tw, int tv, int cols, int rows,
                 const std::vector<CellEvidence>& evidence) {
  const Eigen::Vector2d target(tw + 0.5, tv + 0.5);
  const Eigen::Vector2d d = target - start;
  const double size[2] = {static_cast<double>(cols), static_cast<double>(rows)};

  // Clip to the grid box [0, cols] x [0, rows] (slab test); the target is inside, so only the
  // entry parameter matters.
  double t_enter = 0.0;
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) continue;  // start[a] is then target[a], inside the slab
    const double t0 = (0.0 - start[a]) / d[a];
    const double t1 = (size[a] - start[a]) / d[a];
    t_enter = std::max(t_enter, std::min(t0, t1));
  }
  const Eigen::Vector2d entry = start + t_enter * d;

  int cell[2];
  int step[2];
  double t_max[2];
  double t_delta[2];
  const int max_index[2] = {cols - 1, rows - 1};
  for (int a = 0; a < 2; ++a) {
    cell[a] = std::clamp(static_cast<int>(std::floor(entry[a])), 0, max_index[a]);
    if (d[a] > 0.0) {
      step[a] = 1;
      t_max[a] = (cell[a] + 1.0 - start[a]) / d[a];
      t_delta[a] = 1.0 / d[a];
    } else if (d[a] < 0.0) {
      step[a] = -1;
      t_max[a] = (cell[a] - start[a]) / d[a];
      t_delta[a] = -1.0 / d[a];
    } else {
      step[a] = 0;
      t_max[a] = std::numeric_limits<double>::infinity();
      t_delta[a] = std::numeric_limits<double>::infinity();
    }
  }

  // Each step moves one cell, so cols + rows steps cross the whole grid.
  for (int guard = 0; guard <= cols + rows + 2; ++guard) {
    if (cell[0] == tw && cell[1] == tv) return false;
    if (evidence[static_cast<std::size_t>(cell[1] * cols + cell[0])] == CellEvidence::kOccupied) {
      return true;
    }
    const int a = t_max[0] < t_max[1] ? 0 : 1;
    if (t_max[a] > 1.0) return false;  // rounding: the target cell was passed by a hair
    cell[a] += step[a];
    t_max[a] += t_delta[a];
    if (cell[a] < 0 || cell[a] > max_index[a]) return false;
  }
  return false;
}

}  // namespace

int CloudGrid::count(CellEvidence e) const {
  return static_cast<int>(std::count(evidence.begin(), evidence.end(), e));
}

CloudGrid project_cloud_to_grid(const std::vector<Eigen::Vector3f>& points,
                                const Eigen::Vector3f& sensor_origin,
                                const Eigen::Vector3d& plane_normal, double plane_offset,
                                const std::vector<int>& table_inliers,
                                const CloudGridParams& params) {
  if (!(params.cell_size_m > 0.0) || !std::isfinite(params.cell_size_m)) {
    bad("cell_size_m", "must be > 0", params.cell_size_m);
  }
  if (!std::isfinite(params.min_height_m)) {
    bad("min_height_m", "must be finite", params.min_height_m);
  }
  if (!(params.max_height_m > params.min_height_m)) {
    bad("max_height_m", "must be > min_height_m = " + std::to_string(params.min_height_m),
        params.max_height_m);
  }
  if (!(params.table_band_m >= 0.0)) bad("table_band_m", "must be >= 0", params.table_band_m);
  if (params.max_cells_per_side < 1) {
    bad("max_cells_per_side", "must be >= 1", params.max_cells_per_side);
  }
  const double normal_norm = plane_normal.norm();
  if (!plane_normal.allFinite() || !(normal_norm > 0.0)) {
    bad("plane_normal", "must be finite and non-zero", plane_normal.transpose());
  }
  if (!std::isfinite(plane_offset)) bad("plane_offset", "must be finite", plane_offset);
  if (!sensor_origin.allFinite()) bad("sensor_origin", "must be finite", sensor_origin.transpose());

  const Eigen::Vector3d up = plane_normal / normal_norm;
  const double offset = plane_offset / normal_norm;
  const Eigen::Matrix3d rotation = table_rotation(up);

  // Extent of the seen table, in the table axes (before moving the origin to the corner).
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = min_x;
  double max_x = -min_x;
  double max_y = -min_x;
  for (int i : table_inliers) {
    if (i < 0 || static_cast<std::size_t>(i) >= points.size()) {
      bad("table_inliers", "index outside [0, " + std::to_string(points.size()) + ")", i);
    }
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = rotation * p.cast<double>();
    min_x = std::min(min_x, q.x());
    max_x = std::max(max_x, q.x());
    min_y = std::min(min_y, q.y());
    max_y = std::max(max_y, q.y());
  }
  if (!(min_x <= max_x)) {
    throw DataError(std::string(kFn) + ": table_inliers holds no finite point (size " +
                    std::to_string(table_inliers.size()) + ")");
  }

  const double cell = params.cell_size_m;
  const double cols_d = std::floor((max_x - min_x) / cell) + 1.0;
  const double rows_d = std::floor((max_y - min_y) / cell) + 1.0;
  if (cols_d > params.max_cells_per_side || rows_d > params.max_cells_per_side) {
    std::ostringstream s;
    s << kFn << ": max_cells_per_side = " << params.max_cells_per_side
      << " too small: table extent " << (max_x - min_x) << " x " << (max_y - min_y) << " m needs "
      << cols_d << " x " << rows_d << " cells at cell_size_m = " << cell;
    throw DataError(s.str());
  }

  CloudGrid grid;
  grid.cols = static_cast<int>(cols_d);
  grid.rows = static_cast<int>(rows_d);
  grid.cell_size_m = cell;
  grid.table_from_sensor.linear() = rotation;
  grid.table_from_sensor.translation() = Eigen::Vector3d(-min_x, -min_y, offset);
  const Eigen::Vector3d sensor_table = grid.table_from_sensor * sensor_origin.cast<double>();
  grid.sensor_cell = sensor_table.head<2>() / cell;
  grid.sensor_m = sensor_table;

  const std::size_t n_cells = static_cast<std::size_t>(grid.cols) * grid.rows;
  grid.evidence.assign(n_cells, CellEvidence::kUnknown);
  grid.object_points.assign(n_cells, 0);
  grid.table_points.assign(n_cells, 0);
  grid.top_height_m.assign(n_cells, std::numeric_limits<double>::quiet_NaN());

  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = grid.table_from_sensor * p.cast<double>();
    if (q.x() < -kEdgeTolerance_m || q.x() >= grid.cols * cell + kEdgeTolerance_m ||
        q.y() < -kEdgeTolerance_m || q.y() >= grid.rows * cell + kEdgeTolerance_m) {
      continue;  // outside the grid
    }
    const int w = std::clamp(static_cast<int>(std::floor(q.x() / cell)), 0, grid.cols - 1);
    const int v = std::clamp(static_cast<int>(std::floor(q.y() / cell)), 0, grid.rows - 1);
    const std::size_t k = static_cast<std::size_t>(grid.index(w, v));
    const double height = q.z();
    if (height > params.min_height_m && height <= params.max_height_m) {
      ++grid.object_points[k];
      if (!(grid.top_height_m[k] >= height)) grid.top_height_m[k] = height;
    } else if (std::abs(height) < params.table_band_m) {
      ++grid.table_points[k];
    }
  }

  for (std::size_t k = 0; k < n_cells; ++k) {
    if (grid.object_points[k] > 0) {
      grid.evidence[k] = CellEvidence::kOccupied;
    } else if (grid.table_points[k] > 0) {
      grid.evidence[k] = CellEvidence::kFree;
    }
  }
  // Occlusion is decided after all occupied cells are known.
  for (int v = 0; v < grid.rows; ++v) {
    for (int w = 0; w < grid.cols; ++w) {
      const std::size_t k = static_cast<std::size_t>(grid.index(w, v));
      if (grid.evidence[k] != CellEvidence::kUnknown) continue;
      if (ray_blocked(grid.sensor_cell, w, v, grid.cols, grid.rows, grid.evidence)) {
        grid.evidence[k] = CellEvidence::kOccluded;
      }
    }
  }
  return grid;
}

}  // namespace tabletop::maps
