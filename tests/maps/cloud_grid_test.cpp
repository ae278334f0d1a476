#include "tabletop/maps/cloud_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/core/error.hpp"

namespace tabletop::maps {
namespace {

// Hand-built table top. World frame W [m]: the table is z = 0, seen over
// [0, 0.5] x [0, 0.4]; it is exactly the table frame the grid must find (see below), so with 1 cm
// cells world (x, y) lies in cell (floor(100 x), floor(100 y)).
//  * Table points on a 1 cm lattice at cell centres (0.005 + 0.01 i, 0.005 + 0.01 j), one per
//    cell, plus one point at the corner (0, 0) that fixes the grid origin; points the camera
//    cannot see (under or behind the box) are left out, as in a real capture.
//  * A box [0.20, 0.25] x [0.20, 0.25] x [0, 0.10] sampled strictly inside cells 20..24 x 20..24.
//  * A hole (cell 45, 10) and an unseen corner (cells 45..49 x 35..39) without any point.
//  * One clutter point 0.5 m above cell (40, 5), above max_height_m.
// The camera sits at (0.225, -0.30, 0.50), looks at (0.225, 0.20, 0) and its x axis is world x, so
// the table frame's x (camera x projected on the table) is world x. Points are given to
// project_cloud_to_grid in the camera frame.
constexpr double kBoxMin = 0.20;
constexpr double kBoxMax = 0.25;
constexpr double kBoxHeight = 0.10;

struct Scene {
  Eigen::Isometry3d world_from_sensor = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3f> points;  // sensor frame
  std::vector<Eigen::Vector3d> world;   // the same points in W
  std::vector<int> table_inliers;       // indices of the z = 0 points
  int box_points = 0;
  Eigen::Vector3d plane_normal = Eigen::Vector3d::Zero();  // sensor frame, up
  double plane_offset = 0.0;
};

bool in_cell_set(int w, int v, int w0, int w1, int v0, int v1) {
  return w >= w0 && w <= w1 && v >= v0 && v <= v1;
}

// True when the segment from `from` to `to` crosses the box (slab test), i.e. `to` is hidden.
bool box_blocks(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d lo(kBoxMin, kBoxMin, 0.0);
  const Eigen::Vector3d hi(kBoxMax, kBoxMax, kBoxHeight);
  const Eigen::Vector3d d = to - from;
  double t0 = 0.0;
  double t1 = 1.0 - 1e-9;  // the end point itself (on the table) does not block
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (from[a] < lo[a] || from[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - from[a]) / d[a];
    double tb = (hi[a] - from[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

Scene make_scene() {
  Scene s;
  const Eigen::Vector3d camera(0.225, -0.30, 0.50);
  const Eigen::Vector3d forward = (Eigen::Vector3d(0.225, 0.20, 0.0) - camera).normalized();
  const Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y_axis = forward.cross(x_axis);  // camera y: down and away
  Eigen::Matrix3d r;
  r.col(0) = x_axis;
  r.col(1) = y_axis;
  r.col(2) = forward;
  s.world_from_sensor.linear() = r;
  s.world_from_sensor.translation() = camera;
  const Eigen::Isometry3d sensor_from_world = s.world_from_sensor.inverse();

  auto add = [&](const Eigen::Vector3d& p_world, bool table) {
    if (table) s.table_inliers.push_back(static_cast<int>(s.points.size()));
    s.world.push_back(p_world);
    s.points.push_back((sensor_from_world * p_world).cast<float>());
  };

  add(Eigen::Vector3d::Zero(), true);
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 50; ++i) {
      if (i == 45 && j == 10) continue;  // hole
      if (i >= 45 && j >= 35) continue;  // unseen corner
      const Eigen::Vector3d p(0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.0);
      if (box_blocks(camera, p)) continue;  // under or behind the box
      add(p, true);
    }
  }
  for (int a = 0; a < 10; ++a) {
    for (int b = 0; b < 10; ++b) {
      for (double z : {0.03, 0.06, 0.0975}) {
        add(Eigen::Vector3d(kBoxMin + 0.0025 + 0.005 * a, kBoxMin + 0.0025 + 0.005 * b, z), false);
        ++s.box_points;
      }
    }
  }
  add(Eigen::Vector3d(0.405, 0.055, 0.5), false);  // clutter above max_height_m

  // n . p + offset = world z for p in the sensor frame.
  s.plane_normal = sensor_from_world.linear() * Eigen::Vector3d::UnitZ();
  s.plane_offset = camera.z();
  return s;
}

CloudGrid project(const Scene& s, const CloudGridParams& params) {
  return project_cloud_to_grid(s.points, Eigen::Vector3f::Zero(), s.plane_normal, s.plane_offset,
                               s.table_inliers, params);
}

TEST(ProjectCloudToGridTest, FindsTheTableFrame) {
  const Scene s = make_scene();
  const CloudGrid grid = project(s, CloudGridParams{});
  EXPECT_EQ(grid.cols, 50);
  EXPECT_EQ(grid.rows, 40);
  EXPECT_DOUBLE_EQ(grid.cell_size_m, 0.01);
  EXPECT_TRUE(grid.table_from_sensor.isApprox(s.world_from_sensor, 1e-5))
      << grid.table_from_sensor.matrix() << "\nexpected\n"
      << s.world_from_sensor.matrix();
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Eigen::Vector3d q = grid.table_from_sensor * s.points[i].cast<double>();
    ASSERT_LT((q - s.world[i]).norm(), 1e-5) << "point " << i;
  }
  EXPECT_NEAR(grid.sensor_cell.x(), 22.5, 1e-4);
  EXPECT_NEAR(grid.sensor_cell.y(), -30.0, 1e-4);
}

TEST(ProjectCloudToGridTest, ClassifiesOccupiedFreeOccludedAndUnknown) {
  const Scene s = make_scene();
  const CloudGrid grid = project(s, CloudGridParams{});
  ASSERT_EQ(grid.cols, 50);
  ASSERT_EQ(grid.rows, 40);
  const std::size_t n = static_cast<std::size_t>(grid.cols * grid.rows);
  ASSERT_EQ(grid.evidence.size(), n);
  ASSERT_EQ(grid.object_points.size(), n);
  ASSERT_EQ(grid.table_points.size(), n);

  for (int v = 0; v < grid.rows; ++v) {
    for (int w = 0; w < grid.cols; ++w) {
      const CellEvidence e = grid.at(w, v);
      SCOPED_TRACE("cell w=" + std::to_string(w) + " v=" + std::to_string(v));
      // The box footprint, and nothing else, is occupied.
      EXPECT_EQ(e == CellEvidence::kOccupied, in_cell_set(w, v, 20, 24, 20, 24));
      // The shadow lies behind the box (away from the sensor), about as wide as the box.
      if (e == CellEvidence::kOccluded) {
        EXPECT_GE(v, 25);
        EXPECT_GE(w, 18);
        EXPECT_LE(w, 26);
      }
      // Right behind the box nothing was seen: all occluded.
      if (in_cell_set(w, v, 20, 24, 25, 37)) {
        EXPECT_EQ(e, CellEvidence::kOccluded);
      }
      // Unknown: only the hole and the unseen corner, which no ray through the box reaches.
      EXPECT_EQ(e == CellEvidence::kUnknown,
                (w == 45 && v == 10) || in_cell_set(w, v, 45, 49, 35, 39));
      // In front of the box and beyond the 3D shadow the table was seen.
      if ((v < 20 || v == 39) && e != CellEvidence::kUnknown) {
        EXPECT_EQ(e, CellEvidence::kFree);
      }
    }
  }
  // The clutter point above its cell is ignored; the cell shows table.
  EXPECT_EQ(grid.at(40, 5), CellEvidence::kFree);
  EXPECT_EQ(grid.object_points[static_cast<std::size_t>(grid.index(40, 5))], 0);

  EXPECT_EQ(grid.count(CellEvidence::kOccupied), 25);
  EXPECT_EQ(grid.count(CellEvidence::kUnknown), 1 + 25);
  EXPECT_GE(grid.count(CellEvidence::kOccluded), 5 * 13);
  EXPECT_EQ(grid.count(CellEvidence::kUnknown) + grid.count(CellEvidence::kFree) +
                grid.count(CellEvidence::kOccupied) + grid.count(CellEvidence::kOccluded),
            grid.cols * grid.rows);
  EXPECT_EQ(std::accumulate(grid.object_points.begin(), grid.object_points.end(), 0), s.box_points);
  EXPECT_EQ(std::accumulate(grid.table_points.begin(), grid.table_points.end(), 0),
            static_cast<int>(s.table_inliers.size()));
  for (int w = 20; w <= 24; ++w) {
    for (int v = 20; v <= 24; ++v) {
      EXPECT_EQ(grid.object_points[static_cast<std::size_t>(grid.index(w, v))], 12);
    }
  }
}

TEST(ProjectCloudToGridTest, CoarserCellsCoverTheSameTable) {
  const Scene s = make_scene();
  CloudGridParams params;
  params.cell_size_m = 0.05;
  const CloudGrid grid = project(s, params);
  EXPECT_EQ(grid.cols, 10);
  EXPECT_EQ(grid.rows, 8);
  EXPECT_EQ(grid.at(4, 4), CellEvidence::kOccupied);  // the box is exactly cell (4, 4)
  EXPECT_EQ(grid.count(CellEvidence::kOccupied), 1);
  EXPECT_EQ(grid.at(4, 0), CellEvidence::kFree);
}

TEST(ProjectCloudToGridTest, TooManyCellsThrowsNamingTheField) {
  const Scene s = make_scene();
  CloudGridParams params;
  params.cell_size_m = 0.001;  // 496 x 395 cells
  try {
    project(s, params);
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("max_cells_per_side"), std::string::npos) << what;
    EXPECT_NE(what.find("200"), std::string::npos) << what;
  }
  params = CloudGridParams{};
  params.max_cells_per_side = 49;  // one short of the 50 columns
  EXPECT_THROW(project(s, params), DataError);
  params.max_cells_per_side = 50;
  EXPECT_NO_THROW(project(s, params));
}

TEST(ProjectCloudToGridTest, BadInputThrows) {
  const Scene s = make_scene();
  CloudGridParams params;
  params.cell_size_m = 0.0;
  try {
    project(s, params);
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("cell_size_m"), std::string::npos) << e.what();
  }
  params = CloudGridParams{};
  params.max_height_m = params.min_height_m;
  EXPECT_THROW(project(s, params), DataError);

  const Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  EXPECT_THROW(project_cloud_to_grid(s.points, origin, Eigen::Vector3d::Zero(), s.plane_offset,
                                     s.table_inliers, CloudGridParams{}),
               DataError);
  EXPECT_THROW(project_cloud_to_grid(s.points, origin, s.plane_normal, s.plane_offset, {},
                                     CloudGridParams{}),
               DataError);
  const std::vector<int> bad_index = {0, static_cast<int>(s.points.size())};
  try {
    project_cloud_to_grid(s.points, origin, s.plane_normal, s.plane_offset, bad_index,
                          CloudGridParams{});
    FAIL() << "expected DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("table_inliers"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tabletop::maps
