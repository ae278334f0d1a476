#include "tabletop/synth/coloured_scene.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tabletop/core/rng.hpp"

namespace tabletop::synth {
namespace {

double hue_gap(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

TEST(ColouredScene, PlacementsHoldTheirGeometry) {
  ColouredSceneParams p;
  int stacked = 0, beside = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    const ColouredScene s = generate_coloured_scene(p, rng);
    const auto& objs = s.scene.objects;
    ASSERT_GE(objs.size(), 1u);
    ASSERT_LE(static_cast<int>(objs.size()), s.requested_objects);
    ASSERT_EQ(s.colours.size(), objs.size());
    ASSERT_EQ(s.relations.size() + 1, objs.size());
    std::set<std::pair<int, int>> related;
    for (const Relation& r : s.relations) {
      related.insert({std::min(r.a, r.b), std::max(r.a, r.b)});
      const Object3D& a = objs[r.a];
      const Object3D& b = objs[r.b];
      if (r.placement == Placement::kOnTopOf) {
        EXPECT_DOUBLE_EQ(b.base_m, a.top_height_m());
        EXPECT_LE(b.top_height_m(), p.max_stack_height_m);
        ++stacked;
      } else {
        EXPECT_EQ(b.base_m, 0.0);
        EXPECT_EQ(a.base_m, 0.0);
        EXPECT_NEAR(footprint_distance(a, b), r.gap_m, 1e-6) << "seed " << seed;
        EXPECT_LE(r.gap_m, p.max_gap_m);
        const Eigen::Vector2d d = b.center_xy() - a.center_xy();
        if (r.placement == Placement::kInFrontOf) {
          EXPECT_LT(d.x(), 0.0);
        }
        ++beside;
      }
    }
    // Objects standing on the table and not placed against each other do not overlap.
    for (std::size_t i = 0; i < objs.size(); ++i) {
      for (std::size_t j = i + 1; j < objs.size(); ++j) {
        if (objs[i].base_m != 0 || objs[j].base_m != 0) continue;
        if (related.count({static_cast<int>(i), static_cast<int>(j)})) continue;
        EXPECT_GT(footprint_distance(objs[i], objs[j]), 0.0) << "seed " << seed;
      }
    }
  }
  EXPECT_GT(stacked, 5);
  EXPECT_GT(beside, 20);
}

TEST(ColouredScene, IsReproducibleAndSimilarColoursStayClose) {
  ColouredSceneParams p;
  p.similar_colours = true;
  Rng a(7), b(7);
  const ColouredScene sa = generate_coloured_scene(p, a);
  const ColouredScene sb = generate_coloured_scene(p, b);
  ASSERT_EQ(sa.scene.objects.size(), sb.scene.objects.size());
  for (std::size_t k = 0; k < sa.colours.size(); ++k) {
    EXPECT_EQ(sa.colours[k].hue_deg, sb.colours[k].hue_deg);
    EXPECT_EQ(sa.scene.objects[k].center_xy(), sb.scene.objects[k].center_xy());
    EXPECT_LE(hue_gap(sa.colours[k].hue_deg, sa.colours[0].hue_deg), p.similar_hue_deg + 1e-9);
  }
}

TEST(ColouredScene, StackedObjectIsSeenOnTop) {
  Scene3D scene;
  Box3D base;
  base.center_xy = {0.5, 0.5};
  base.size_m = {0.2, 0.2, 0.1};
  Box3D top = base;
  top.size_m = {0.1, 0.1, 0.05};
  scene.objects = {Object3D::make_box(base, 0), Object3D::make_box(top, 1)};
  scene.objects[1].base_m = 0.1;
  Ray down;
  down.origin = {0.5, 0.5, 1.0};
  const RayHit hit = cast_ray(scene, down, 10);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.object_id, 1);
  EXPECT_NEAR(hit.point.z(), 0.15, 1e-12);
  EXPECT_NEAR(scene.height_at(0.5, 0.5), 0.15, 1e-12);
  // Beside the small box, the big one's top.
  down.origin = {0.58, 0.5, 1.0};
  EXPECT_EQ(cast_ray(scene, down, 10).object_id, 0);
  // A horizontal ray at 12 cm passes above the base and hits the stacked box's side.
  Ray side;
  side.origin = {0.0, 0.5, 0.12};
  side.direction = {1, 0, 0};
  const RayHit s = cast_ray(scene, side, 10);
  EXPECT_EQ(s.object_id, 1);
  EXPECT_NEAR(s.point.x(), 0.45, 1e-12);
}

TEST(ColouredScene, HsvToRgbKnownValues) {
  EXPECT_EQ(hsv_to_rgb(0, 1, 1), (Rgb{255, 0, 0}));
  EXPECT_EQ(hsv_to_rgb(120, 1, 1), (Rgb{0, 255, 0}));
  EXPECT_EQ(hsv_to_rgb(240, 1, 0.5), (Rgb{0, 0, 128}));
  EXPECT_EQ(hsv_to_rgb(60, 1, 1), (Rgb{255, 255, 0}));
  EXPECT_EQ(hsv_to_rgb(-60, 1, 1), (Rgb{255, 0, 255}));
  EXPECT_EQ(hsv_to_rgb(77, 0, 0.2), (Rgb{51, 51, 51}));
}

TEST(ColouredScene, SingleObjectSceneIsCentredAndTurned) {
  Rng rng(3);
  const ColouredScene s = generate_coloured_scene(ColouredSceneParams{}, rng);
  const ColouredScene one = single_object_scene(s, 0, 0.5);
  ASSERT_EQ(one.scene.objects.size(), 1u);
  EXPECT_EQ(one.scene.objects[0].base_m, 0.0);
  EXPECT_EQ(one.scene.objects[0].center_xy(), Eigen::Vector2d(0.5, 0.5));
  if (one.scene.objects[0].kind == Object3D::Kind::kBox) {
    EXPECT_NEAR(one.scene.objects[0].box.yaw_rad, s.scene.objects[0].box.yaw_rad + 0.5, 1e-15);
  }
  EXPECT_THROW(single_object_scene(s, 99, 0), std::invalid_argument);
}

TEST(ColouredScene, PointColoursFollowTheObjectsHue) {
  Rng rng(11);
  ColouredSceneParams p;
  p.texture_deg = 0;
  p.hue_noise_deg = 0;
  p.value_noise = 0;
  const ColouredScene s = generate_coloured_scene(p, rng);
  std::vector<Eigen::Vector3f> pts = {{0.5f, 0.5f, 0.01f}, {0.1f, 0.1f, 0.0f}};
  const std::vector<Rgb> c = point_colours(s, p, pts, {0, kTableId}, rng);
  EXPECT_EQ(c[0], hsv_to_rgb(s.colours[0].hue_deg, s.colours[0].saturation, s.colours[0].value));
  EXPECT_EQ(c[1], hsv_to_rgb(p.table.hue_deg, p.table.saturation, p.table.value));
}

TEST(ColouredScene, BadParamsThrow) {
  ColouredSceneParams p;
  p.max_objects = 1;
  Rng rng(1);
  EXPECT_THROW(generate_coloured_scene(p, rng), std::invalid_argument);
  p = ColouredSceneParams{};
  p.placements.clear();
  EXPECT_THROW(generate_coloured_scene(p, rng), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::synth
