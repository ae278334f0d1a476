#include "tabletop/maps/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "tabletop/core/error.hpp"

namespace tabletop::maps {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> p) {
  const auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(p.begin(), p.end(), less);
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (const auto& q : p) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], q) <= 0) --k;
    hull[k++] = q;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

bool in_convex_polygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (cross(hull[i], hull[(i + 1) % hull.size()], q) < 0) return false;
  return hull.size() >= 3;
}

std::vector<std::uint8_t> object_footprints(const CloudGrid& grid,
                                            const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<int>& object, double max_height_m) {
  if (object.size() != points.size())
    throw DataError("object_footprints: " + std::to_string(object.size()) + " object ids for " +
                    std::to_string(points.size()) + " points");
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(grid.cols) * grid.rows, 0);
  std::map<int, std::vector<Eigen::Vector2d>> by_object;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (object[i] < 0 || !points[i].allFinite()) continue;
    const Eigen::Vector3d q = grid.table_from_sensor * points[i].cast<double>();
    if (q.z() > max_height_m) continue;
    const Eigen::Vector2d cell = q.head<2>() / grid.cell_size_m;
    by_object[object[i]].push_back(cell);
    const int w = static_cast<int>(std::floor(cell.x())),
              v = static_cast<int>(std::floor(cell.y()));
    if (w >= 0 && w < grid.cols && v >= 0 && v < grid.rows) occupied[grid.index(w, v)] = 1;
  }
  for (auto& [id, pts] : by_object) {
    const std::vector<Eigen::Vector2d> hull = convex_hull_2d(std::move(pts));
    if (hull.size() < 3) continue;
    Eigen::Vector2d lo = hull.front(), hi = hull.front();
    for (const auto& h : hull) lo = lo.cwiseMin(h), hi = hi.cwiseMax(h);
    const int w0 = std::max(0, static_cast<int>(std::floor(lo.x()))),
              w1 = std::min(grid.cols - 1, static_cast<int>(std::floor(hi.x())));
    const int v0 = std::max(0, static_cast<int>(std::floor(lo.y()))),
              v1 = std::min(grid.rows - 1, static_cast<int>(std::floor(hi.y())));
    for (int v = v0; v <= v1; ++v)
      for (int w = w0; w <= w1; ++w)
        if (in_convex_polygon(hull, Eigen::Vector2d(w + 0.5, v + 0.5)))
          occupied[grid.index(w, v)] = 1;
  }
  return occupied;
}

}  // namespace tabletop::maps
