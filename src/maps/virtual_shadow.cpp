#include "tabletop/maps/virtual_shadow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tabletop::maps {
namespace {

// Whether the segment from `from` (the viewpoint) to the top centre of `target` passes through
// the column of another cell: the 2D segment is clipped to the grid and walked cell by cell.
bool hidden(const std::vector<double>& top, int cols, int rows, double cell,
            const Eigen::Vector3d& from, int target, double min_blocker) {
  const int tw = target % cols, tv = target / cols;
  const Eigen::Vector3d to((tw + 0.5) * cell, (tv + 0.5) * cell, top[target]);
  const Eigen::Vector3d d = to - from;
  // Liang-Barsky: the part of t in [0, 1] where the 2D segment is inside the grid.
  double t0 = 0, t1 = 1;
  const double lo[2] = {0, 0}, hi[2] = {cols * cell, rows * cell};
  for (int a = 0; a < 2; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (from[a] < lo[a] || from[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - from[a]) / d[a], tb = (hi[a] - from[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 >= t1) return false;
  // Amanatides-Woo from the entry point: the current cell, the t of the next x and y borders.
  const Eigen::Vector3d p = from + t0 * d;
  int w = std::clamp(static_cast<int>(std::floor(p.x() / cell)), 0, cols - 1);
  int v = std::clamp(static_cast<int>(std::floor(p.y() / cell)), 0, rows - 1);
  const int step_w = d.x() > 0 ? 1 : -1, step_v = d.y() > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double dt_w = std::abs(d.x()) > 1e-15 ? cell / std::abs(d.x()) : kInf;
  const double dt_v = std::abs(d.y()) > 1e-15 ? cell / std::abs(d.y()) : kInf;
  double next_w =
      std::abs(d.x()) > 1e-15 ? ((w + (step_w > 0 ? 1 : 0)) * cell - from.x()) / d.x() : kInf;
  double next_v =
      std::abs(d.y()) > 1e-15 ? ((v + (step_v > 0 ? 1 : 0)) * cell - from.y()) / d.y() : kInf;
  double t_in = t0;
  while (true) {
    const int c = v * cols + w;
    if (c == target) return false;
    const double t_out = std::min({next_w, next_v, 1.0});
    const double h = top[static_cast<std::size_t>(c)];
    if (std::isfinite(h) && h >= min_blocker) {
      const double z_low = std::min(from.z() + t_in * d.z(), from.z() + t_out * d.z());
      if (h > z_low) return true;
    }
    if (t_out >= 1.0) return false;
    if (next_w < next_v) {
      w += step_w;
      next_w += dt_w;
    } else {
      v += step_v;
      next_v += dt_v;
    }
    if (w < 0 || w >= cols || v < 0 || v >= rows) return false;
    t_in = t_out;
  }
}

}  // namespace

std::vector<std::uint8_t> virtual_shadow(const std::vector<double>& top_m, int cols, int rows,
                                         double cell_m, const Eigen::Vector3d& viewpoint,
                                         double min_blocker_height_m) {
  if (cols <= 0 || rows <= 0 || top_m.size() != static_cast<std::size_t>(cols) * rows)
    throw std::invalid_argument("virtual_shadow: " + std::to_string(top_m.size()) +
                                " heights for " + std::to_string(cols) + " x " +
                                std::to_string(rows) + " cells");
  if (!(cell_m > 0)) throw std::invalid_argument("virtual_shadow: cell size must be positive");
  std::vector<std::uint8_t> out(top_m.size(), 0);
  for (std::size_t c = 0; c < top_m.size(); ++c) {
    if (!std::isfinite(top_m[c])) continue;
    out[c] = hidden(top_m, cols, rows, cell_m, viewpoint, static_cast<int>(c), min_blocker_height_m)
                 ? 1
                 : 0;
  }
  return out;
}

std::vector<Eigen::Vector3d> virtual_viewpoints(int cols, int rows, double cell_m,
                                                const Eigen::Vector3d& sensor_m,
                                                const VirtualViews& views) {
  const Eigen::Vector2d centre(cols * cell_m / 2, rows * cell_m / 2);
  const Eigen::Vector2d away = centre - sensor_m.head<2>();  // from the sensor over the centre
  if (away.norm() < 1e-9)
    throw std::invalid_argument(
        "virtual_viewpoints: the sensor is straight above the map's centre: no opposite side");
  const double distance = views.distance_m > 0 ? views.distance_m : away.norm();
  const double base = std::atan2(away.y(), away.x());
  std::vector<Eigen::Vector3d> out;
  for (double a : views.azimuths_deg) {
    const double phi = base + a * std::numbers::pi / 180;
    out.emplace_back(centre.x() + distance * std::cos(phi), centre.y() + distance * std::sin(phi),
                     views.height_m > 0 ? views.height_m : sensor_m.z());
  }
  return out;
}

}  // namespace tabletop::maps
