#include "tabletop/synth/scene3d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/rng.hpp"

namespace tabletop::synth {
namespace {

constexpr double kPi = std::numbers::pi;
// Analytic intersections of metre-scale geometry: a handful of double roundings.
constexpr double kExact = 1e-12;
// Generated sizes and positions are checked against their ranges after a few roundings (the
// aspect division, the rotated half extents).
constexpr double kRangeRoundOff = 1e-12;
// Binomial count of cylinders: five standard deviations, never reached with the fixed seed.
constexpr double kBinomialSigmas = 5.0;
constexpr double kNoLimit = 10.0;  // a max range far beyond every test scene [m]

void expect_invalid_naming(const std::function<void()>& call, const std::string& field) {
  try {
    call();
    ADD_FAILURE() << "no std::invalid_argument; expected one naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

void expect_vector_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                        double tolerance) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance);
  EXPECT_NEAR(actual.y(), expected.y(), tolerance);
  EXPECT_NEAR(actual.z(), expected.z(), tolerance);
}

Ray make_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  Ray ray;
  ray.origin = origin;
  ray.direction = direction;
  return ray;
}

// Well-separated objects on a 1 m table, so that each test ray meets only the one it aims at.
constexpr double kBox1YawRad = kPi / 6;
Scene3D ray_test_scene() {
  Scene3D scene;
  Box3D box0;
  box0.center_xy = Eigen::Vector2d(0.25, 0.25);
  box0.yaw_rad = 0.3;
  box0.size_m = Eigen::Vector3d(0.1, 0.2, 0.15);
  Box3D box1;
  box1.center_xy = Eigen::Vector2d(0.5, 0.5);
  box1.yaw_rad = kBox1YawRad;
  box1.size_m = Eigen::Vector3d(0.2, 0.1, 0.3);
  Cylinder3D cylinder;
  cylinder.center_xy = Eigen::Vector2d(0.3, 0.8);
  cylinder.radius_m = 0.05;
  cylinder.height_m = 0.2;
  scene.objects = {Object3D::make_box(box0, 0), Object3D::make_box(box1, 1),
                   Object3D::make_cylinder(cylinder, 2)};
  return scene;
}

TEST(CastRayTest, StraightDownOntoBoxTop) {
  const Scene3D scene = ray_test_scene();
  // Not normalised on purpose: t must come out in metres.
  const RayHit hit = cast_ray(scene, make_ray({0.26, 0.27, 1.0}, {0, 0, -2}), kNoLimit);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object_id, 0);
  EXPECT_NEAR(hit.t, 1.0 - 0.15, kExact);
  expect_vector_near(hit.point, {0.26, 0.27, 0.15}, kExact);
  expect_vector_near(hit.normal, Eigen::Vector3d::UnitZ(), kExact);
}

TEST(CastRayTest, HorizontalOntoRotatedBoxSide) {
  const Scene3D scene = ray_test_scene();
  // Along +x through box 1's centre at mid height. Box 1's +y face has the outward normal
  // n = (-sin yaw, cos yaw, 0) and lies at n . (p - centre) = half_y; on the ray p = (t, 0.5),
  // so -sin(yaw) (t - 0.5) = 0.05 and t = 0.5 - 0.05 / sin(yaw) = 0.4. There the box-frame x
  // coordinate is cos(yaw) (t - 0.5) = -0.087, inside the face's half length 0.1: the ray crossed
  // the -x face's plane earlier (t = 0.5 - 0.1 / cos(yaw) = 0.385) but outside the face.
  const double s = std::sin(kBox1YawRad), c = std::cos(kBox1YawRad);
  const RayHit hit = cast_ray(scene, make_ray({0.0, 0.5, 0.1}, {1, 0, 0}), kNoLimit);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object_id, 1);
  EXPECT_NEAR(hit.t, 0.5 - 0.05 / s, kExact);
  expect_vector_near(hit.point, {0.5 - 0.05 / s, 0.5, 0.1}, kExact);
  expect_vector_near(hit.normal, {-s, c, 0}, kExact);
}

TEST(CastRayTest, AlongBoxAxisOntoItsEndFace) {
  const Scene3D scene = ray_test_scene();
  // From 0.6 m out along box 1's +x axis, back towards the centre: the +x face is 0.1 m out.
  const Eigen::Vector3d axis(std::cos(kBox1YawRad), std::sin(kBox1YawRad), 0);
  const Eigen::Vector3d centre(0.5, 0.5, 0.2);
  const RayHit hit = cast_ray(scene, make_ray(centre + 0.6 * axis, -axis), kNoLimit);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object_id, 1);
  EXPECT_NEAR(hit.t, 0.5, kExact);
  expect_vector_near(hit.point, centre + 0.1 * axis, kExact);
  expect_vector_near(hit.normal, axis, kExact);
}

TEST(CastRayTest, OntoCylinderSide) {
  const Scene3D scene = ray_test_scene();
  // Along +x at y offset 0.03 from the axis: (x - 0.3)^2 + 0.03^2 = 0.05^2 gives x = 0.26.
  const RayHit hit = cast_ray(scene, make_ray({-0.7, 0.83, 0.1}, {1, 0, 0}), kNoLimit);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object_id, 2);
  EXPECT_NEAR(hit.t, 0.96, kExact);
  expect_vector_near(hit.point, {0.26, 0.83, 0.1}, kExact);
  expect_vector_near(hit.normal, {-0.8, 0.6, 0.0}, kExact);  // (-0.04, 0.03) / 0.05
}

TEST(CastRayTest, OntoCylinderCap) {
  const Scene3D scene = ray_test_scene();
  // Descends 0.3 m to the cap while moving 0.03 m in x: inside the 0.05 m radius.
  const RayHit hit = cast_ray(scene, make_ray({0.3, 0.8, 0.5}, {0.1, 0, -1}), kNoLimit);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object_id, 2);
  EXPECT_NEAR(hit.t, 0.3 * std::sqrt(1.01), kExact);
  expect_vector_near(hit.point, {0.33, 0.8, 0.2}, kExact);
  expect_vector_near(hit.normal, Eigen::Vector3d::UnitZ(), kExact);
}

TEST(CastRayTest, OntoTablePlane) {
  const Scene3D scene = ray_test_scene();
  const RayHit hit = cast_ray(scene, make_ray({0.7, 0.2, 1.0}, {0.1, -0.05, -1}), kNoLimit);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object_id, kTableId);
  EXPECT_NEAR(hit.t, std::sqrt(0.01 + 0.0025 + 1.0), kExact);
  expect_vector_near(hit.point, {0.8, 0.15, 0.0}, kExact);
  expect_vector_near(hit.normal, Eigen::Vector3d::UnitZ(), kExact);
}

TEST(CastRayTest, TableSeenFromBelowHidesTheBoxBottom) {
  const Scene3D scene = ray_test_scene();
  const RayHit hit = cast_ray(scene, make_ray({0.5, 0.5, -0.5}, {0, 0, 1}), kNoLimit);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object_id, kTableId);
  EXPECT_NEAR(hit.t, 0.5, kExact);
  expect_vector_near(hit.normal, -Eigen::Vector3d::UnitZ(), kExact);
}

TEST(CastRayTest, Misses) {
  const Scene3D scene = ray_test_scene();
  // From free space above box 1, pointing up.
  EXPECT_FALSE(cast_ray(scene, make_ray({0.5, 0.5, 1.0}, {0, 0, 1}), kNoLimit).hit);
  // Horizontal, 5 cm above the cylinder's top: the cylinder is finite.
  EXPECT_FALSE(cast_ray(scene, make_ray({-0.5, 0.8, 0.25}, {1, 0, 0}), kNoLimit).hit);
  // Down at a shallow angle, reaching z = 0 at x = 5.9: past the table's edge.
  EXPECT_FALSE(cast_ray(scene, make_ray({0.9, 0.9, 0.5}, {1, 1, -0.1}), kNoLimit).hit);
  // Starting inside box 1, pointing up: an object is not seen from inside.
  EXPECT_FALSE(cast_ray(scene, make_ray({0.5, 0.5, 0.1}, {0, 0, 1}), kNoLimit).hit);
  // Box 0's top is 0.85 m away: beyond a 0.5 m range.
  EXPECT_FALSE(cast_ray(scene, make_ray({0.26, 0.27, 1.0}, {0, 0, -1}), 0.5).hit);
}

TEST(CastRayTest, RejectsBadArguments) {
  const Scene3D scene = ray_test_scene();
  expect_invalid_naming(
      [&] {
        cast_ray(scene, make_ray({0, 0, 1}, {0, 0, 0}), 1.0);
      },
      "Ray.direction");
  expect_invalid_naming(
      [&] {
        cast_ray(scene, make_ray({0, 0, NAN}, {0, 0, -1}), 1.0);
      },
      "Ray.origin");
  expect_invalid_naming(
      [&] {
        cast_ray(scene, make_ray({0, 0, 1}, {0, 0, -1}), 0.0);
      },
      "max_range_m");
}

// A rotated box, a cylinder and a tall thin box overlapping the cylinder, placed so that no cell
// centre lies on a boundary.
Scene3D height_test_scene() {
  Scene3D scene;
  // Yawed by pi/2, the box's y side (0.26 m) runs along table x: footprint x in [0.12, 0.38],
  // y in [0.2, 0.3].
  Box3D rotated;
  rotated.center_xy = Eigen::Vector2d(0.25, 0.25);
  rotated.yaw_rad = kPi / 2;
  rotated.size_m = Eigen::Vector3d(0.1, 0.26, 0.15);
  Cylinder3D cylinder;
  cylinder.center_xy = Eigen::Vector2d(0.6, 0.6);
  cylinder.radius_m = 0.12;
  cylinder.height_m = 0.3;
  Box3D tall;
  tall.center_xy = Eigen::Vector2d(0.65, 0.65);
  tall.size_m = Eigen::Vector3d(0.04, 0.04, 0.4);
  scene.objects = {Object3D::make_box(rotated, 0), Object3D::make_cylinder(cylinder, 1),
                   Object3D::make_box(tall, 2)};
  return scene;
}

TEST(HeightTest, HeightAtPoints) {
  const Scene3D scene = height_test_scene();
  EXPECT_EQ(scene.height_at(0.25, 0.25), 0.15);
  EXPECT_EQ(scene.height_at(0.37, 0.29), 0.15);  // near a corner of the rotated box
  EXPECT_EQ(scene.height_at(0.25, 0.35), 0.0);   // beyond its short side
  EXPECT_EQ(scene.height_at(0.6, 0.6), 0.3);
  EXPECT_EQ(scene.height_at(0.71, 0.6), 0.3);
  EXPECT_EQ(scene.height_at(0.65, 0.65), 0.4);  // overlap: the higher top
  EXPECT_EQ(scene.height_at(0.9, 0.1), 0.0);
  EXPECT_EQ(scene.height_at(-1.0, 2.0), 0.0);  // off the table
}

TEST(HeightTest, HeightMapCells) {
  const Scene3D scene = height_test_scene();
  constexpr int kCols = 10, kRows = 10;  // cell centres at 0.05, 0.15, ..., 0.95
  const std::vector<double> map = height_map(scene, kCols, kRows);
  ASSERT_EQ(map.size(), static_cast<std::size_t>(kCols * kRows));
  std::vector<double> expected(map.size(), 0.0);
  auto at = [&](int w, int v) -> double& {
    return expected[static_cast<std::size_t>(v) * kCols + w];
  };
  // Box: centres x = 0.15, 0.25, 0.35 (w = 1..3) at y = 0.25 (v = 2).
  at(1, 2) = at(2, 2) = at(3, 2) = 0.15;
  // Cylinder: only the centres at (+-0.05, +-0.05) from its axis are within 0.12 m.
  at(5, 5) = at(6, 5) = at(5, 6) = 0.3;
  at(6, 6) = 0.4;  // the tall box over the cylinder
  for (int v = 0; v < kRows; ++v)
    for (int w = 0; w < kCols; ++w) EXPECT_EQ(map[v * kCols + w], at(w, v)) << w << ", " << v;
}

TEST(HeightTest, HeightMapScalesCellsToTheTable) {
  Scene3D scene = height_test_scene();
  scene.table_size_x_m = 2.0;  // cells 0.2 m wide: centres x = 0.1, 0.3, 0.5, ...
  const std::vector<double> map = height_map(scene, 10, 10);
  EXPECT_EQ(map[2 * 10 + 0], 0.0);   // x = 0.1: left of the box
  EXPECT_EQ(map[2 * 10 + 1], 0.15);  // x = 0.3
  EXPECT_EQ(map[6 * 10 + 3], 0.3);   // x = 0.7, y = 0.65: the cylinder
}

TEST(HeightTest, HeightMapRejectsEmptyGrid) {
  const Scene3D scene = height_test_scene();
  expect_invalid_naming([&] { height_map(scene, 0, 10); }, "cols");
  expect_invalid_naming([&] { height_map(scene, 10, -1); }, "rows");
}

void expect_same_scene(const Scene3D& a, const Scene3D& b) {
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const Object3D& x = a.objects[i];
    const Object3D& y = b.objects[i];
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.box.center_xy, y.box.center_xy);
    EXPECT_EQ(x.box.yaw_rad, y.box.yaw_rad);
    EXPECT_EQ(x.box.size_m, y.box.size_m);
    EXPECT_EQ(x.cylinder.center_xy, y.cylinder.center_xy);
    EXPECT_EQ(x.cylinder.radius_m, y.cylinder.radius_m);
    EXPECT_EQ(x.cylinder.height_m, y.cylinder.height_m);
  }
}

TEST(GenerateScene3DTest, DeterministicForASeed) {
  const Scene3DParams params;
  Rng a(42), b(42), c(43);
  const Scene3D first = generate_scene3d(params, a);
  const Scene3D second = generate_scene3d(params, b);
  expect_same_scene(first, second);
  ASSERT_EQ(first.objects.size(), 10u);
  const Scene3D other = generate_scene3d(params, c);
  EXPECT_NE(first.objects[0].kind == Object3D::Kind::kBox ? first.objects[0].box.center_xy
                                                          : first.objects[0].cylinder.center_xy,
            other.objects[0].kind == Object3D::Kind::kBox ? other.objects[0].box.center_xy
                                                          : other.objects[0].cylinder.center_xy);
}

TEST(GenerateScene3DTest, RespectsRangesAndMargins) {
  Scene3DParams p;
  p.table_size_x_m = 0.8;  // non-square, to catch a swapped axis
  p.table_size_y_m = 1.2;
  p.objects = 500;
  Rng rng(7);
  const Scene3D scene = generate_scene3d(p, rng);
  EXPECT_EQ(scene.table_size_x_m, p.table_size_x_m);
  EXPECT_EQ(scene.table_size_y_m, p.table_size_y_m);
  ASSERT_EQ(scene.objects.size(), static_cast<std::size_t>(p.objects));
  const double lo_x = p.margin_m - kRangeRoundOff, hi_x = p.table_size_x_m - lo_x;
  const double lo_y = p.margin_m - kRangeRoundOff, hi_y = p.table_size_y_m - lo_y;
  int cylinders = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object3D& o = scene.objects[i];
    EXPECT_EQ(o.id, static_cast<int>(i));
    EXPECT_GE(o.top_height_m(), p.min_height_m);
    EXPECT_LE(o.top_height_m(), p.max_height_m);
    if (o.kind == Object3D::Kind::kCylinder) {
      ++cylinders;
      const Cylinder3D& c = o.cylinder;
      EXPECT_GE(c.radius_m, p.min_radius_m);
      EXPECT_LE(c.radius_m, p.max_radius_m);
      EXPECT_GE(c.center_xy.x() - c.radius_m, lo_x);
      EXPECT_LE(c.center_xy.x() + c.radius_m, hi_x);
      EXPECT_GE(c.center_xy.y() - c.radius_m, lo_y);
      EXPECT_LE(c.center_xy.y() + c.radius_m, hi_y);
      continue;
    }
    const Box3D& b = o.box;
    EXPECT_EQ(b.size_m.z(), o.top_height_m());
    EXPECT_LE(b.size_m.x(), p.max_side_m);
    EXPECT_GE(b.size_m.y(), p.min_side_m);
    EXPECT_GE(b.size_m.x(), b.size_m.y());  // the longer side is the box's x
    EXPECT_LE(b.size_m.x() / b.size_m.y(), p.max_aspect * (1 + kRangeRoundOff));
    EXPECT_GE(b.yaw_rad, 0.0);
    EXPECT_LT(b.yaw_rad, kPi);
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    for (int corner = 0; corner < 4; ++corner) {
      const double u = (corner & 1 ? 0.5 : -0.5) * b.size_m.x();
      const double v = (corner & 2 ? 0.5 : -0.5) * b.size_m.y();
      const double x = b.center_xy.x() + c * u - s * v, y = b.center_xy.y() + s * u + c * v;
      EXPECT_GE(x, lo_x) << i;
      EXPECT_LE(x, hi_x) << i;
      EXPECT_GE(y, lo_y) << i;
      EXPECT_LE(y, hi_y) << i;
    }
  }
  // Each object is a cylinder with probability p_cylinder.
  const double mean = p.objects * p.p_cylinder;
  const double sd = std::sqrt(p.objects * p.p_cylinder * (1 - p.p_cylinder));
  EXPECT_NEAR(cylinders, mean, kBinomialSigmas * sd);
}

TEST(GenerateScene3DTest, KindProbabilityExtremes) {
  Scene3DParams p;
  p.objects = 50;
  p.p_cylinder = 0.0;
  Rng rng(3);
  for (const auto& o : generate_scene3d(p, rng).objects) EXPECT_EQ(o.kind, Object3D::Kind::kBox);
  p.p_cylinder = 1.0;
  for (const auto& o : generate_scene3d(p, rng).objects)
    EXPECT_EQ(o.kind, Object3D::Kind::kCylinder);
}

TEST(GenerateScene3DTest, RejectsBadParams) {
  Rng rng(1);
  auto generate_with = [&](const std::function<void(Scene3DParams&)>& edit) {
    return [&rng, edit] {
      Scene3DParams p;
      edit(p);
      generate_scene3d(p, rng);
    };
  };
  expect_invalid_naming(generate_with([](Scene3DParams& p) { p.min_height_m = -0.1; }),
                        "Scene3DParams.min_height_m");
  expect_invalid_naming(generate_with([](Scene3DParams& p) { p.max_radius_m = 0.01; }),
                        "Scene3DParams.max_radius_m");
  expect_invalid_naming(generate_with([](Scene3DParams& p) { p.p_cylinder = 1.5; }),
                        "Scene3DParams.p_cylinder");
  expect_invalid_naming(generate_with([](Scene3DParams& p) { p.max_aspect = 0.5; }),
                        "Scene3DParams.max_aspect");
  expect_invalid_naming(generate_with([](Scene3DParams& p) { p.objects = -1; }),
                        "Scene3DParams.objects");
  expect_invalid_naming(generate_with([](Scene3DParams& p) { p.margin_m = -0.01; }),
                        "Scene3DParams.margin_m");
  // A 0.2 m side at 45 degrees plus two 5 cm margins needs 0.383 m.
  expect_invalid_naming(generate_with([](Scene3DParams& p) { p.table_size_y_m = 0.3; }),
                        "Scene3DParams.table_size_y_m");
}

}  // namespace
}  // namespace tabletop::synth
