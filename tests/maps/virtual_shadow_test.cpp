// The virtual camera's shadow against the analytic one: a box on a flat table seen from a point
// at height H_v casts a shadow on the table that ends where the line over the box's far top edge
// meets the table, x_s = x_far + h (x_far - x_v) / (H_v - h).
#include "tabletop/maps/virtual_shadow.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace tabletop::maps {
namespace {

constexpr int kCols = 40, kRows = 40;
constexpr double kCell = 0.01;

// A 5 x 5-cell box of height h on cells w, v in [10, 14]; every other cell is table (0).
std::vector<double> box_scene(double h) {
  std::vector<double> top(kCols * kRows, 0.0);
  for (int v = 10; v <= 14; ++v)
    for (int w = 10; w <= 14; ++w) top[v * kCols + w] = h;
  return top;
}

TEST(VirtualShadow, EndsWhereTheLineOverTheFarEdgeMeetsTheTable) {
  const double h = 0.1, hv = 0.5, xv = -0.6;
  const Eigen::Vector3d view(xv, 0.125, hv);  // in line with the box's middle row
  const std::vector<std::uint8_t> s = virtual_shadow(box_scene(h), kCols, kRows, kCell, view, 0.02);
  const double x_far = 0.15;
  const double x_s = x_far + h * (x_far - xv) / (hv - h);  // 0.3375 m
  for (int w = 0; w < kCols; ++w) {
    const double x = (w + 0.5) * kCell;
    const bool expect = x > x_far && x < x_s;
    EXPECT_EQ(s[12 * kCols + w], expect ? 1 : 0) << "w = " << w << ", x = " << x;
  }
  // The box's own top and the cells beside the shadow's wedge are seen.
  for (int w = 10; w <= 14; ++w) EXPECT_EQ(s[12 * kCols + w], 0);
  for (int w = 0; w < kCols; ++w) EXPECT_EQ(s[30 * kCols + w], 0);
  EXPECT_EQ(s[5 * kCols + 20], 0);
}

TEST(VirtualShadow, LowBlockersAndUnknownCellsDoNotHide) {
  std::vector<double> top = box_scene(0.01);  // below a 2 cm blocker height
  const Eigen::Vector3d view(-0.6, 0.125, 0.3);
  for (std::uint8_t x : virtual_shadow(top, kCols, kRows, kCell, view, 0.02)) EXPECT_EQ(x, 0);
  top = box_scene(0.1);
  top[12 * kCols + 20] = NAN;  // unknown: neither hidden nor blocking
  const std::vector<std::uint8_t> s = virtual_shadow(top, kCols, kRows, kCell, view, 0.02);
  EXPECT_EQ(s[12 * kCols + 20], 0);
  EXPECT_EQ(s[12 * kCols + 21], 1);
  EXPECT_THROW(virtual_shadow(top, kCols, kRows - 1, kCell, view, 0.02), std::invalid_argument);
}

TEST(VirtualShadow, ADiagonalLineIsWalkedThroughEveryCellItCrosses) {
  // A one-cell pillar on the diagonal between the viewpoint and a far corner hides the corner.
  std::vector<double> top(kCols * kRows, 0.0);
  top[20 * kCols + 20] = 0.2;
  const Eigen::Vector3d view(0.005, 0.005, 0.25);  // above cell (0, 0)
  const std::vector<std::uint8_t> s = virtual_shadow(top, kCols, kRows, kCell, view, 0.02);
  EXPECT_EQ(s[25 * kCols + 25], 1);
  EXPECT_EQ(s[25 * kCols + 15], 0);
  EXPECT_EQ(s[15 * kCols + 15], 0);  // in front of the pillar
}

TEST(VirtualViewpoints, StandOppositeTheSensorAtItsDistance) {
  const Eigen::Vector3d sensor(0.2, -0.8, 1.0);  // in front of the map's near edge
  VirtualViews views;
  views.azimuths_deg = {0.0, 90.0};
  views.height_m = 0.3;
  const auto vp = virtual_viewpoints(kCols, kRows, kCell, sensor, views);
  ASSERT_EQ(vp.size(), 2u);
  // Centre (0.2, 0.2); the sensor is 1.0 m away along -y, so the view straight opposite is at
  // (0.2, 1.2), the one turned by 90 degrees at (-0.8, 0.2).
  EXPECT_NEAR(vp[0].x(), 0.2, 1e-12);
  EXPECT_NEAR(vp[0].y(), 1.2, 1e-12);
  EXPECT_NEAR(vp[0].z(), 0.3, 1e-12);
  EXPECT_NEAR(vp[1].x(), -0.8, 1e-12);
  EXPECT_NEAR(vp[1].y(), 0.2, 1e-12);
  views.distance_m = 0.5;
  EXPECT_NEAR(virtual_viewpoints(kCols, kRows, kCell, sensor, views)[0].y(), 0.7, 1e-12);
  views.height_m = 0;  // the real sensor's height
  EXPECT_NEAR(virtual_viewpoints(kCols, kRows, kCell, sensor, views)[0].z(), 1.0, 1e-12);
  EXPECT_THROW(virtual_viewpoints(kCols, kRows, kCell, Eigen::Vector3d(0.2, 0.2, 1), views),
               std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::maps
