#include "tabletop/shape/symmetry.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tabletop/synth/household_meshes.hpp"
#include "tabletop/synth/mesh_scene.hpp"
#include "tabletop/synth/stereo_camera.hpp"

namespace tabletop::shape {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(MirrorTest, ReflectsAcrossAVerticalPlane) {
  const SymmetryPlane plane{{0.1, 0.0}, Eigen::Vector2d(1, 1).normalized(), 0, 0};
  const Eigen::Vector3d q(0.3, 0.05, 0.2);
  const Eigen::Vector3d m = mirror(q, plane);
  EXPECT_NEAR(m.z(), 0.2, 1e-15);
  // The midpoint lies on the plane and the segment is along the normal.
  EXPECT_NEAR(((q + m).head<2>() / 2 - plane.point).dot(plane.normal), 0.0, 1e-15);
  const Eigen::Vector2d dm = (q - m).head<2>().normalized();
  EXPECT_NEAR(dm.x() * plane.normal.y() - dm.y() * plane.normal.x(), 0.0, 1e-12);
  EXPECT_LT((mirror(m, plane) - q).norm(), 1e-15);  // an involution
}

// A 21 x 21 camera 1 m above the table looking straight down (camera x = table x, y = -y,
// z = 1 - z), seeing a square of the object at depth 0.8 (table z = 0.2) in pixels 7..13.
ViewGeometry square_view() {
  ViewGeometry v;
  v.width = v.height = 21;
  v.fx = v.fy = 10;
  v.cx = v.cy = 10;
  Eigen::Matrix3d r = Eigen::Vector3d(1, -1, -1).asDiagonal();
  v.camera_from_table.linear() = r;
  v.camera_from_table.translation() << 0, 0, 1;
  v.depth_m.assign(441, 1.0f);  // the table elsewhere
  v.mask.assign(441, 0);
  for (int y = 7; y <= 13; ++y)
    for (int x = 7; x <= 13; ++x) {
      v.depth_m[static_cast<std::size_t>(y) * 21 + x] = 0.8f;
      v.mask[static_cast<std::size_t>(y) * 21 + x] = 1;
    }
  return v;
}

TEST(PlausibilityTest, TheFourVisibilityCasesOfFigure63) {
  const ViewGeometry view = square_view();
  const std::vector<int> nearest = nearest_mask_pixel(view);
  SymmetryParams p;
  p.plaus_max = 0.9;
  p.delta_max_m = 0.2;
  const auto at = [&](double x, double y, double z) {
    return point_plausibility({x, y, z}, view, nearest, p);
  };
  // Behind the seen surface (0.1 m): eq. 6.3, 0.9 - 0.4 * (0.1 / 0.2) = 0.7.
  Plausibility r = at(0, 0, 0.1);
  EXPECT_EQ(r.visibility, Visibility::kOccluded);
  EXPECT_NEAR(r.delta_m, 0.1, 1e-7);
  EXPECT_NEAR(r.value, 0.7, 1e-6);
  // In front of it: eq. 6.4, 0.9 * (1 - 0.5) = 0.45.
  r = at(0, 0, 0.3);
  EXPECT_EQ(r.visibility, Visibility::kInFrontOfSurface);
  EXPECT_NEAR(r.value, 0.45, 1e-6);
  // On it: plaus_max.
  r = at(0, 0, 0.2);
  EXPECT_EQ(r.visibility, Visibility::kOnSurface);
  EXPECT_NEAR(r.value, 0.9, 1e-6);
  // Outside the mask (pixel 18, 10), depth 0.9 against the nearest masked pixel's 0.8: eq. 6.4.
  r = at(0.72, 0, 0.1);
  EXPECT_EQ(r.visibility, Visibility::kOutsideMask);
  EXPECT_NEAR(r.value, 0.45, 1e-6);
  // Farther than delta_max from the surface: the floors 0.5 (unseen) and 0 (seen free).
  EXPECT_NEAR(at(0, 0, -0.5).value, 0.5, 1e-12);
  EXPECT_NEAR(at(0, 0, 0.7).value, 0.0, 1e-12);
  // Outside the image and behind the camera: nothing observed, 0.5.
  EXPECT_EQ(at(5, 0, 0.2).visibility, Visibility::kOutsideImage);
  EXPECT_EQ(at(5, 0, 0.2).value, 0.5);
  EXPECT_EQ(at(0, 0, 2.0).visibility, Visibility::kOutsideImage);
}

TEST(NearestMaskPixelTest, IsTheExactEuclideanNearest) {
  ViewGeometry v;
  v.width = 23;
  v.height = 17;
  v.fx = v.fy = 1;
  v.depth_m.assign(23 * 17, 1.0f);
  v.mask.assign(23 * 17, 0);
  std::mt19937 gen(11);
  for (int k = 0; k < 12; ++k) v.mask[gen() % (23 * 17)] = 1;
  v.depth_m[5] = std::nanf("");  // a masked pixel without depth is not a site
  v.mask[5] = 1;
  const std::vector<int> nearest = nearest_mask_pixel(v);
  for (int i = 0; i < 23 * 17; ++i) {
    long best = -1;
    for (int j = 0; j < 23 * 17; ++j) {
      if (!v.mask[static_cast<std::size_t>(j)] ||
          std::isnan(v.depth_m[static_cast<std::size_t>(j)]))
        continue;
      const long d = (i % 23 - j % 23) * (i % 23 - j % 23) + (i / 23 - j / 23) * (i / 23 - j / 23);
      if (best < 0 || d < best) best = d;
    }
    const int j = nearest[static_cast<std::size_t>(i)];
    ASSERT_GE(j, 0);
    EXPECT_EQ((i % 23 - j % 23) * (i % 23 - j % 23) + (i / 23 - j / 23) * (i / 23 - j / 23), best)
        << i;
  }
}

// A box on the table seen by a camera in front of it (from -x): the view and its cloud.
struct BoxView {
  ViewGeometry view;
  std::vector<Eigen::Vector3d> cloud;
};

BoxView box_view(double yaw_rad) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const TriangleMesh box = transformed(synth::box_mesh(0.1, 0.06, 0.08), pose);
  const synth::MeshRayCaster cast(box, true);
  synth::StereoParams params;
  const synth::CameraPose cam = synth::look_at({-0.6, 0.0, 0.45}, {0, 0, 0.04});
  const synth::DepthImage image = synth::render_depth(cast, cam, params, nullptr);
  BoxView out;
  const auto& in = params.intrinsics;
  out.view = {in.width,      in.height, in.fx, in.fy, in.cx, in.cy, cam.table_from_camera.inverse(),
              image.depth_m, {}};
  out.view.mask.resize(image.object_id.size());
  for (std::size_t i = 0; i < image.object_id.size(); ++i)
    out.view.mask[i] = image.object_id[i] == synth::kMeshObjectId;
  const synth::Cloud3D cloud = synth::to_table_cloud(image, cam, in, 2);
  for (std::size_t k = 0; k < cloud.points.size(); ++k)
    if (cloud.object_id[k] == synth::kMeshObjectId)
      out.cloud.push_back(cloud.points[k].cast<double>());
  return out;
}

TEST(SearchSymmetryTest, FindsTheTruePlaneOfABoxSeenFromOneSide) {
  // The camera sees the -x face and the top; the plane x = 0 is the symmetry that completes it.
  const BoxView bv = box_view(0.0);
  ASSERT_GT(bv.cloud.size(), 500u);
  SymmetryParams p;
  p.max_shift_m = 0.05;
  p.shifts = 41;  // 2.5 mm steps
  const SymmetryResult r = search_symmetry(bv.cloud, bv.view, p);
  ASSERT_EQ(r.status, "ok");
  const SymmetryPlane& best = r.hypotheses[r.best].plane;
  EXPECT_GT(std::abs(best.normal.x()), std::cos(5 * kPi / 180));
  EXPECT_LT(std::abs(best.point.dot(best.normal)), 0.0051);  // within two shift steps of x = 0
}

TEST(SearchSymmetryTest, FollowsTheBoxWhenItIsTurned) {
  // Turned by 15 degrees about z: the plane through the box's centre with normal (cos 15, sin 15).
  const double yaw = 15 * kPi / 180;
  const BoxView bv = box_view(yaw);
  SymmetryParams p;
  p.shifts = 41;
  const SymmetryResult r = search_symmetry(bv.cloud, bv.view, p);
  ASSERT_EQ(r.status, "ok");
  const SymmetryPlane& best = r.hypotheses[r.best].plane;
  const Eigen::Vector2d truth(std::cos(yaw), std::sin(yaw));
  EXPECT_GT(std::abs(best.normal.dot(truth)), std::cos(5 * kPi / 180));
  EXPECT_LT(std::abs(best.point.dot(best.normal)), 0.0051);
}

// Restricted to planes through the seen footprint: every hypothesis beyond the footprint's
// extent along its normal is flagged and never chosen; the box's true plane (inside) still is.
TEST(SearchSymmetryTest, WithinFootprintKeepsOnlyPlanesThatCutWhatWasSeen) {
  const BoxView bv = box_view(0.0);
  SymmetryParams p;
  p.max_shift_m = 0.2;  // far beyond the 10 cm box
  p.shifts = 81;        // 5 mm steps
  p.orientations = 3;
  p.within_footprint = true;
  const SymmetryResult r = search_symmetry(bv.cloud, bv.view, p);
  ASSERT_EQ(r.status, "ok");
  std::size_t flagged = 0;
  for (const Hypothesis& h : r.hypotheses) {
    double lo = 0, hi = 0;
    for (const auto& q : bv.cloud) {
      const double t = (q.head<2>() - r.centroid).dot(h.plane.normal);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    EXPECT_EQ(h.outside_footprint, h.plane.shift_m < lo || h.plane.shift_m > hi);
    flagged += h.outside_footprint;
  }
  EXPECT_GT(flagged, r.hypotheses.size() / 2);  // most shifts of +-20 cm miss a 10 cm box
  EXPECT_FALSE(r.hypotheses[r.best].outside_footprint);
  const SymmetryPlane& best = r.hypotheses[r.best].plane;
  EXPECT_LT(std::abs(best.point.dot(best.normal)), 0.0051);
  p.within_footprint = false;
  for (const Hypothesis& h : search_symmetry(bv.cloud, bv.view, p).hypotheses)
    EXPECT_FALSE(h.outside_footprint);
}

TEST(SearchSymmetryTest, DegenerateInputs) {
  const ViewGeometry view = square_view();
  EXPECT_EQ(search_symmetry({}, view, {}).status, "too_few_points");
  EXPECT_EQ(search_symmetry({{0, 0, 0}, {1, 0, 0}}, view, {}).status, "too_few_points");
  ViewGeometry empty = view;
  std::fill(empty.mask.begin(), empty.mask.end(), 0);
  EXPECT_EQ(search_symmetry({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, empty, {}).status, "no_mask");
  ViewGeometry bad = view;
  bad.mask.pop_back();
  EXPECT_THROW(search_symmetry({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, bad, {}), std::invalid_argument);
  EXPECT_THROW(search_symmetry({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, view, {.plaus_max = 0.4}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::shape
