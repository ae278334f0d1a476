#include "tabletop/synth/mesh_scene.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tabletop/synth/household_meshes.hpp"
#include "tabletop/synth/stereo_camera.hpp"

namespace tabletop::synth {
namespace {

// Ray-triangle intersections in double precision.
constexpr double kHitTolerance_m = 1e-12;

TEST(MeshRayCasterTest, RaysHitTheMeshOrTheTable) {
  const MeshRayCaster cast(box_mesh(0.2, 0.1, 0.1), /*with_table=*/true);
  // Straight down onto the box top.
  RayHit h = cast({{0.05, 0.02, 1.0}, {0, 0, -1}}, 5.0);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.object_id, kMeshObjectId);
  EXPECT_NEAR(h.t, 0.9, kHitTolerance_m);
  EXPECT_NEAR(h.normal.z(), 1.0, kHitTolerance_m);
  // Beside the box: the table.
  h = cast({{0.5, 0.0, 1.0}, {0, 0, -2}}, 5.0);
  ASSERT_TRUE(h.hit);
  EXPECT_EQ(h.object_id, kTableId);
  EXPECT_NEAR(h.t, 1.0, kHitTolerance_m);
  // Sideways into the box's -x face (x = -0.1), from x = -1.
  h = cast({{-1.0, 0.0, 0.05}, {1, 0, 0}}, 5.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 0.9, kHitTolerance_m);
  EXPECT_NEAR(h.normal.x(), -1.0, kHitTolerance_m);
  // Out of range, and off the table.
  EXPECT_FALSE(cast({{0.05, 0.02, 1.0}, {0, 0, -1}}, 0.5).hit);
  EXPECT_FALSE(cast({{3.0, 0.0, 1.0}, {0, 0, -1}}, 5.0).hit);
  EXPECT_FALSE(MeshRayCaster(box_mesh(0.2, 0.1, 0.1), false)({{0.5, 0, 1}, {0, 0, -1}}, 5).hit);
}

TEST(MeshRayCasterTest, TheMaskOfABoxSeenFromAboveIsItsProjection) {
  // Camera 1 m above the table looking straight down: the box top (0.2 x 0.1 m at depth 0.9 m)
  // projects to a rectangle of fx 0.2 / 0.9 x fy 0.1 / 0.9 pixels; the vertical sides are seen
  // edge-on. Pixels are counted by their centres, so the count can differ from the area by at
  // most the pixels the rectangle's perimeter crosses.
  const MeshRayCaster cast(box_mesh(0.2, 0.1, 0.1), true);
  StereoParams params;
  const CameraPose pose = look_at({0, 0, 1}, {0, 0, 0}, Eigen::Vector3d::UnitX());
  const DepthImage image = render_depth(cast, pose, params, nullptr);
  std::size_t box = 0;
  for (std::size_t i = 0; i < image.object_id.size(); ++i) {
    if (image.object_id[i] != kMeshObjectId) continue;
    ++box;
    EXPECT_NEAR(image.depth_m[i], 0.9f, 1e-6f);
  }
  const double w = params.intrinsics.fx * 0.2 / 0.9, h = params.intrinsics.fy * 0.1 / 0.9;
  EXPECT_NEAR(static_cast<double>(box), w * h, 2 * (w + h) + 4);
}

TEST(MeshRayCasterTest, BadInputsThrow) {
  EXPECT_THROW(MeshRayCaster(TriangleMesh{}, true), std::invalid_argument);
  const MeshRayCaster cast(box_mesh(0.2, 0.1, 0.1), true);
  EXPECT_THROW(cast({{0, 0, 1}, {0, 0, 0}}, 1.0), std::invalid_argument);
  EXPECT_THROW(cast({{0, 0, 1}, {0, 0, -1}}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::synth
