#include "tabletop/synth/household_meshes.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace tabletop::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Volumes of polyhedra by the divergence theorem: rounding of sums of a few hundred terms.
constexpr double kVolumeRelTolerance = 1e-10;

// The area of a regular n-gon inscribed in the unit circle: the factor by which a polygonal
// solid of revolution's volume falls short of the smooth one (pi).
double polygon_factor(int n) { return 0.5 * n * std::sin(2 * kPi / n); }

void expect_closed_and_outward(const TriangleMesh& m, double volume) {
  EXPECT_EQ(boundary_or_nonmanifold_edges(m), 0u);
  EXPECT_NEAR(signed_volume(m), volume, kVolumeRelTolerance * volume);
  EXPECT_NEAR(bounding_box(m).min().z(), 0.0, 1e-15);  // stands on the table
}

TEST(HouseholdMeshesTest, Box) { expect_closed_and_outward(box_mesh(0.1, 0.2, 0.3), 0.006); }

TEST(HouseholdMeshesTest, Cylinder) {
  expect_closed_and_outward(cylinder_mesh(0.04, 0.12, 32), polygon_factor(32) * 0.04 * 0.04 * 0.12);
}

TEST(HouseholdMeshesTest, BottleIsABodyAFrustumAndANeck) {
  const double rb = 0.04, rn = 0.012, hb = 0.15, hs = 0.05, h = 0.25;
  const double smooth_over_pi =
      rb * rb * hb + hs * (rb * rb + rb * rn + rn * rn) / 3 + rn * rn * (h - hb - hs);
  expect_closed_and_outward(bottle_mesh(rb, rn, hb, hs, h, 40),
                            polygon_factor(40) * smooth_over_pi);
}

TEST(HouseholdMeshesTest, CupIsHollow) {
  const double r = 0.04, w = 0.004, b = 0.006, h = 0.1;
  const double ri = r - w;
  expect_closed_and_outward(cup_mesh(r, w, b, h, 36),
                            polygon_factor(36) * (r * r * h - ri * ri * (h - b)));
}

TEST(HouseholdMeshesTest, MugHandleIsAClosedHalfTorus) {
  const double r = 0.04, w = 0.005, b = 0.006, h = 0.1, rh = 0.025, rt = 0.006;
  const TriangleMesh cup = cup_mesh(r, w, b, h, 48);
  const TriangleMesh mug = mug_mesh(r, w, b, h, rh, rt, 48);
  EXPECT_EQ(boundary_or_nonmanifold_edges(mug), 0u);
  // Pappus: a half torus has volume (pi rt^2) (pi rh). The polygonal tube (12 sides) and centre
  // line (24 chords) fall short of it by the polygon factors, about 4.5% and 0.3%.
  const double handle = signed_volume(mug) - signed_volume(cup);
  const double smooth = kPi * rt * rt * kPi * rh;
  EXPECT_GT(handle, 0.9 * smooth);
  EXPECT_LT(handle, smooth);
  EXPECT_GT(bounding_box(mug).max().x(), r + rh - 0.5 * w);  // sticks out on +x
}

TEST(HouseholdMeshesTest, LyingTurnsTheObjectOntoItsSide) {
  const TriangleMesh m = lying(box_mesh(0.1, 0.2, 0.3));
  const Eigen::AlignedBox3d box = bounding_box(m);
  EXPECT_NEAR(box.sizes().z(), 0.2, 1e-12);
  EXPECT_NEAR(box.sizes().y(), 0.3, 1e-12);
  EXPECT_NEAR(box.min().z(), 0.0, 1e-15);
  EXPECT_NEAR(box.center().x(), 0.0, 1e-15);
  EXPECT_NEAR(box.center().y(), 0.0, 1e-15);
  EXPECT_NEAR(signed_volume(m), 0.006, kVolumeRelTolerance * 0.006);
}

TEST(HouseholdMeshesTest, BadDimensionsThrow) {
  EXPECT_THROW(box_mesh(0.0, 1, 1), std::invalid_argument);
  EXPECT_THROW(cylinder_mesh(0.1, 0.1, 2), std::invalid_argument);
  EXPECT_THROW(bottle_mesh(0.01, 0.02, 0.1, 0.05, 0.3), std::invalid_argument);  // neck > body
  EXPECT_THROW(cup_mesh(0.04, 0.05, 0.01, 0.1), std::invalid_argument);          // wall > radius
  EXPECT_THROW(revolved_mesh({{0, 0}, {0.1, 0}, {0.1, 0.1}}, 8), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::synth
