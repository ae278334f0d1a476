#include "tabletop/synth/scene2d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "tabletop/core/rng.hpp"

namespace tabletop::synth {
namespace {

constexpr double kPi = std::numbers::pi;
// Range noise for the scan tests: negligible next to the march step.
constexpr double kTinyNoise = 1e-6;
// Ten noise standard deviations: with fixed seeds the bound is never reached in practice.
constexpr double kNoiseBound = 10 * kTinyNoise;
// simulate_scan's default march step.
constexpr double kStep = 0.05;
// Loose bound on the accumulated round-off of the march parameter t (hundreds of additions).
constexpr double kMarchRoundOff = 1e-9;

// World point of local coordinates (u, v) in the shape's frame.
void to_world(const Shape2D& s, double u, double v, double* x, double* y) {
  const double c = std::cos(s.angle_rad), sn = std::sin(s.angle_rad);
  *x = s.cx + c * u - sn * v;
  *y = s.cy + sn * u + c * v;
}

bool contains_local(const Shape2D& s, double u, double v) {
  double x = 0, y = 0;
  to_world(s, u, v, &x, &y);
  return s.contains(x, y);
}

TEST(Shape2DTest, RotatedRectangle) {
  Shape2D r;
  r.kind = ShapeKind::kRectangle;
  r.cx = 10, r.cy = 5, r.a = 3, r.b = 1, r.angle_rad = kPi / 6;
  EXPECT_TRUE(contains_local(r, 0.0, 0.0));
  EXPECT_TRUE(contains_local(r, 2.9, 0.9));
  EXPECT_TRUE(contains_local(r, -2.9, -0.9));
  EXPECT_TRUE(contains_local(r, 2.9, -0.9));  // a corner region, outside the inscribed ellipse
  EXPECT_FALSE(contains_local(r, 3.1, 0.0));
  EXPECT_FALSE(contains_local(r, 0.0, 1.1));
  EXPECT_FALSE(contains_local(r, -2.9, 1.1));
  // Offset (2.9, -0.9) from the centre is inside the unrotated rectangle; rotated by 30 degrees
  // it is at local (2.06, -2.23), outside.
  EXPECT_FALSE(r.contains(12.9, 4.1));
}

TEST(Shape2DTest, RotatedEllipse) {
  Shape2D e;
  e.kind = ShapeKind::kEllipse;
  e.cx = -2, e.cy = 4, e.a = 4, e.b = 2, e.angle_rad = kPi / 3;
  EXPECT_TRUE(contains_local(e, 3.9, 0.0));
  EXPECT_TRUE(contains_local(e, 0.0, -1.9));
  EXPECT_FALSE(contains_local(e, 4.1, 0.0));
  EXPECT_FALSE(contains_local(e, 0.0, 2.1));
  // The rectangle's corner (3, 1.9) is outside the ellipse: 9/16 + 3.61/4 > 1.
  EXPECT_FALSE(contains_local(e, 3.0, 1.9));
  for (int k = 0; k < 16; ++k) {
    const double t = 2 * kPi * k / 16;
    EXPECT_TRUE(contains_local(e, 0.99 * 4 * std::cos(t), 0.99 * 2 * std::sin(t))) << k;
    EXPECT_FALSE(contains_local(e, 1.01 * 4 * std::cos(t), 1.01 * 2 * std::sin(t))) << k;
  }
}

TEST(Shape2DTest, CircleIgnoresItsAngle) {
  Shape2D c;
  c.kind = ShapeKind::kCircle;
  c.cx = 1, c.cy = 1, c.a = 2, c.b = 2, c.angle_rad = 1.0;
  EXPECT_TRUE(c.contains(2.9, 1.0));
  EXPECT_TRUE(c.contains(1.0, -0.9));
  EXPECT_TRUE(c.contains(1 + 1.4, 1 + 1.4));     // radius 1.98
  EXPECT_FALSE(c.contains(1 + 1.42, 1 + 1.42));  // radius 2.008
}

Scene2DParams test_params() {
  Scene2DParams p;
  p.cols = 40;
  p.rows = 30;
  p.objects = 25;
  p.min_size_cells = 2.0;
  p.max_size_cells = 6.0;
  p.max_aspect = 2.5;
  return p;
}

TEST(GenerateScene2DTest, IsDeterministicForASeed) {
  Rng a(5), b(5);
  const Scene2D s = generate_scene2d(test_params(), a);
  const Scene2D t = generate_scene2d(test_params(), b);
  ASSERT_EQ(s.shapes.size(), t.shapes.size());
  for (std::size_t i = 0; i < s.shapes.size(); ++i) {
    EXPECT_EQ(s.shapes[i].kind, t.shapes[i].kind);
    EXPECT_EQ(s.shapes[i].cx, t.shapes[i].cx);
    EXPECT_EQ(s.shapes[i].cy, t.shapes[i].cy);
    EXPECT_EQ(s.shapes[i].a, t.shapes[i].a);
    EXPECT_EQ(s.shapes[i].b, t.shapes[i].b);
    EXPECT_EQ(s.shapes[i].angle_rad, t.shapes[i].angle_rad);
  }
  EXPECT_EQ(s.occupied, t.occupied);
  Rng c(6);
  EXPECT_NE(generate_scene2d(test_params(), c).occupied, s.occupied);
}

TEST(GenerateScene2DTest, ShapesFollowTheParameters) {
  const Scene2DParams p = test_params();
  int kinds[3] = {0, 0, 0};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    const Scene2D scene = generate_scene2d(p, rng);
    EXPECT_EQ(scene.cols, p.cols);
    EXPECT_EQ(scene.rows, p.rows);
    ASSERT_EQ(scene.shapes.size(), static_cast<std::size_t>(p.objects));
    for (const Shape2D& s : scene.shapes) {
      ++kinds[static_cast<int>(s.kind)];
      EXPECT_GE(s.a, p.min_size_cells);
      EXPECT_LT(s.a, p.max_size_cells);
      EXPECT_LE(s.b, s.a);
      EXPECT_GE(s.b, s.a / p.max_aspect);
      if (s.kind == ShapeKind::kCircle) {
        EXPECT_EQ(s.a, s.b);
      }
      EXPECT_GE(s.angle_rad, 0.0);
      EXPECT_LT(s.angle_rad, kPi);
      EXPECT_GE(s.cx, 0.0);
      EXPECT_LE(s.cx, p.cols - 1.0);
      EXPECT_GE(s.cy, 0.0);
      EXPECT_LE(s.cy, p.rows - 1.0);
    }
  }
  // 500 shapes: each kind appears.
  for (int k : kinds) EXPECT_GT(k, 0);
}

TEST(GenerateScene2DTest, OccupiedCellsAreTheUnionOfTheShapes) {
  const Scene2DParams p = test_params();
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    Rng rng(seed);
    const Scene2D scene = generate_scene2d(p, rng);
    ASSERT_EQ(scene.occupied.size(), static_cast<std::size_t>(p.cols) * p.rows);
    std::size_t filled = 0;
    for (int v = 0; v < p.rows; ++v) {
      for (int w = 0; w < p.cols; ++w) {
        bool inside = false;
        for (const Shape2D& s : scene.shapes) inside = inside || s.contains(w, v);
        const std::uint8_t cell = scene.occupied[static_cast<std::size_t>(v) * p.cols + w];
        EXPECT_EQ(cell, inside ? 1 : 0) << "seed " << seed << " cell " << w << ", " << v;
        filled += cell;
      }
    }
    EXPECT_GT(filled, 0u);
  }
}

TEST(GenerateScene2DTest, NonPositiveGridIsRejected) {
  Scene2DParams p = test_params();
  p.cols = 0;
  Rng rng(1);
  EXPECT_THROW(generate_scene2d(p, rng), std::invalid_argument);
}

// A 6 x 6 box centred at (25.5, 10): cell centres 23..28 x 7..13 are inside, and its face
// x = 22.5 is exactly the left edge of cell 23, so the rasterised scene and the analytic box
// agree for beams that enter through that face.
Scene2D box_scene() {
  Scene2D scene;
  scene.cols = 40;
  scene.rows = 21;
  Shape2D box;
  box.kind = ShapeKind::kRectangle;
  box.cx = 25.5, box.cy = 10, box.a = 3, box.b = 3, box.angle_rad = 0;
  scene.shapes = {box};
  scene.occupied.assign(static_cast<std::size_t>(scene.cols) * scene.rows, 0);
  for (int v = 0; v < scene.rows; ++v)
    for (int w = 0; w < scene.cols; ++w)
      scene.occupied[static_cast<std::size_t>(v) * scene.cols + w] = box.contains(w, v) ? 1 : 0;
  return scene;
}

maps::BeamSensorParams quiet_sensor() {
  maps::BeamSensorParams p;
  p.range_noise_cells = kTinyNoise;
  return p;
}

TEST(SimulateScanTest, BeamsAtABoxReadTheFaceDistance) {
  const Scene2D scene = box_scene();
  const maps::BeamSensorParams p = quiet_sensor();
  maps::CameraPose2D pose;
  pose.position = Eigen::Vector2d(2.0, 10.0);
  pose.heading_rad = 0.0;
  Rng rng(3);
  const maps::BeamScan scan = simulate_scan(scene, pose, p, rng);
  ASSERT_EQ(scan.beam_angles_rad, maps::beam_angles(p));
  ASSERT_EQ(scan.ranges_cells.size(), scan.beam_angles_rad.size());
  ASSERT_EQ(scan.hit.size(), scan.beam_angles_rad.size());
  const double face_distance = 22.5 - pose.position.x();
  int checked = 0;
  for (std::size_t k = 0; k < scan.beam_angles_rad.size(); ++k) {
    const double angle = scan.beam_angles_rad[k];
    // Beams within 8 degrees cross the face at |y - 10| <= 20.5 tan 8deg = 2.9 < 3, inside the
    // box's rows, and meet nothing before it (8.1: the 8 degree beam is kept despite round-off).
    if (std::fabs(angle) > 8.1 * kPi / 180.0) continue;
    ++checked;
    const double expected = face_distance / std::cos(angle);
    EXPECT_EQ(scan.hit[k], 1) << "beam " << k;
    EXPECT_GE(scan.ranges_cells[k], expected - kNoiseBound - kMarchRoundOff) << "beam " << k;
    EXPECT_LE(scan.ranges_cells[k], expected + kStep + kNoiseBound + kMarchRoundOff)
        << "beam " << k;
  }
  EXPECT_EQ(checked, 33);  // 16 beams either side of the axis at 0.5 degree spacing
}

TEST(SimulateScanTest, BeamThatMissesReadsMaxRangeWithoutHit) {
  const Scene2D scene = box_scene();
  const maps::BeamSensorParams p = quiet_sensor();
  Rng rng(4);
  // Along row 2, below the box (rows 7..13): the axis beam meets nothing.
  maps::CameraPose2D below;
  below.position = Eigen::Vector2d(2.0, 2.0);
  const maps::BeamScan scan = simulate_scan(scene, below, p, rng);
  const std::size_t axis = scan.beam_angles_rad.size() / 2;
  ASSERT_EQ(scan.beam_angles_rad[axis], 0.0);
  EXPECT_EQ(scan.hit[axis], 0);
  EXPECT_EQ(scan.ranges_cells[axis], p.max_range_cells);
  // Facing away from the box, every beam misses.
  maps::CameraPose2D away;
  away.position = Eigen::Vector2d(2.0, 10.0);
  away.heading_rad = kPi;
  const maps::BeamScan back = simulate_scan(scene, away, p, rng);
  for (std::size_t k = 0; k < back.hit.size(); ++k) {
    EXPECT_EQ(back.hit[k], 0) << k;
    EXPECT_EQ(back.ranges_cells[k], p.max_range_cells) << k;
  }
}

TEST(SimulateScanTest, BoxBeyondMaxRangeIsAMiss) {
  const Scene2D scene = box_scene();
  maps::BeamSensorParams p = quiet_sensor();
  p.max_range_cells = 10.0;
  maps::CameraPose2D pose;
  pose.position = Eigen::Vector2d(2.0, 10.0);
  Rng rng(5);
  const maps::BeamScan scan = simulate_scan(scene, pose, p, rng);
  for (std::size_t k = 0; k < scan.hit.size(); ++k) {
    EXPECT_EQ(scan.hit[k], 0) << k;
    EXPECT_EQ(scan.ranges_cells[k], 10.0) << k;
  }
}

}  // namespace
}  // namespace tabletop::synth
