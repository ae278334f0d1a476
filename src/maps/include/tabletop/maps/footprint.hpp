#pragma once
// Object footprints on a cloud's grid: the table cells an object stands on, from its labelled
// points. A recorded scene has no ground truth behind its occluders; a labelled object's points
// projected onto the table and closed by their convex hull are the best stand-in (the hull
// covers the object's own hidden underside and back as far as its visible top and front reach).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "tabletop/maps/cloud_grid.hpp"

namespace tabletop::maps {

/// The convex hull of 2-D points, counter-clockwise from the lowest-x (then lowest-y) point,
/// without collinear points (Andrew's monotone chain). Fewer than three distinct points: those
/// points.
std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> points);

/// Whether `q` lies inside or on the counter-clockwise convex polygon `hull` (three or more
/// vertices).
bool in_convex_polygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q);

/// Per cell of `grid` (index v * cols + w): 1 where an object stands. `object[i]` is point i's
/// object (-1: none); the points [m] are in the sensor frame of the grid. Each object's points
/// with height at most `max_height_m` above the table are projected onto the table (cell units);
/// a cell is occupied when it holds one of them or its centre lies in their convex hull.
/// Points outside the grid still shape their object's hull; non-finite points are skipped.
std::vector<std::uint8_t> object_footprints(const CloudGrid& grid,
                                            const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<int>& object, double max_height_m);

}  // namespace tabletop::maps
