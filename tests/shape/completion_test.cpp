// The whole completion of one view on a case with a known answer: a box seen from one side is
// completed by its true symmetry plane, and its Poisson mesh is as close to the box as the
// sensor noise allows.
#include "tabletop/shape/completion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tabletop/shape/mesh_deviation.hpp"
#include "tabletop/shape/surface.hpp"
#include "tabletop/synth/household_meshes.hpp"
#include "tabletop/synth/object_view.hpp"

namespace tabletop::shape {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(MirrorNormal, ReflectsTheTablePlanePartOnly) {
  const SymmetryPlane plane{{0, 0}, Eigen::Vector2d(1, 0), 0, 0};
  EXPECT_EQ(mirror_normal({0.6, 0.0, 0.8}, plane), Eigen::Vector3d(-0.6, 0.0, 0.8));
  EXPECT_EQ(mirror_normal({0.0, 1.0, 0.0}, plane), Eigen::Vector3d(0.0, 1.0, 0.0));
}

TEST(CompleteBySymmetry, ABoxSeenFromOneSideIsCompletedToTheNoiseLevel) {
  // A 13 x 7.5 x 7 cm box turned by 30 degrees, seen with the study's default stereo noise.
  const TriangleMesh box = synth::box_mesh(0.13, 0.075, 0.07);
  const double yaw = 30 * kPi / 180;
  const Eigen::Isometry3d pose = synth::table_pose(box, yaw);
  const TriangleMesh truth = transformed(box, pose);
  synth::ObjectViewParams vp;
  Rng rng(17);
  const synth::ObjectView view = synth::render_object_view(truth, vp, rng);
  ViewGeometry g;
  g.width = view.intrinsics.width, g.height = view.intrinsics.height;
  g.fx = view.intrinsics.fx, g.fy = view.intrinsics.fy;
  g.cx = view.intrinsics.cx, g.cy = view.intrinsics.cy;
  g.camera_from_table = view.camera.table_from_camera.inverse();
  g.depth_m = view.image.depth_m;
  g.mask = view.mask;
  CompletionParams cp;
  cp.symmetry.shifts = 33;
  cp.symmetry.max_shift_m = 0.08;
  const Eigen::Vector3d eye = view.camera.table_from_camera.translation();
  const Completion c = complete_by_symmetry(view.cloud, g, eye, cp);
  ASSERT_EQ(c.status, "ok");
  EXPECT_GT(c.outliers_removed, 0u);

  // The box's symmetry planes through its centre (the origin) have normals along its axes; the
  // camera sees the -x side, so the completing plane is the one facing it.
  const SymmetryPlane& best = c.search.hypotheses[c.search.best].plane;
  const Eigen::Vector2d ax(std::cos(yaw + kPi / 2), std::sin(yaw + kPi / 2));  // box x after pose
  const Eigen::Vector2d ay(-ax.y(), ax.x());
  const double align = std::max(std::abs(best.normal.dot(ax)), std::abs(best.normal.dot(ay)));
  EXPECT_GT(align, std::cos(5.5 * kPi / 180));               // within one orientation step (5 deg)
  EXPECT_LT(std::abs(best.point.dot(best.normal)), 0.0051);  // within one shift step (5 mm)

  // Poisson at depth 7 of the completed cloud: its median deviation from the box is below the
  // depth noise at the object's distance, sigma_z = z^2 sigma_d / (f b).
  PoissonParams pp;
  pp.depth = 7;
  const TriangleMesh mesh = poisson_mesh(c.points, c.normals, {}, pp);
  ASSERT_GT(mesh.faces.size(), 1000u);
  Rng srng(4);
  const MeshDeviation dev = mesh_deviation(truth, mesh, 20000, srng);
  const double z = vp.distance_m;
  const double sigma_z =
      z * z * vp.stereo.disparity_noise_px / (vp.stereo.intrinsics.fx * vp.stereo.baseline_m);
  EXPECT_LT(dev.stats.median, sigma_z) << "sigma_z = " << sigma_z;
  // The seen half alone (no completion) leaves the hidden faces far off: completion matters.
  const TriangleMesh half = poisson_mesh(
      c.original,
      std::vector<Eigen::Vector3d>(
          c.normals.begin(), c.normals.begin() + static_cast<std::ptrdiff_t>(c.original.size())),
      {}, pp);
  Rng srng2(4);
  EXPECT_GT(mesh_deviation(truth, half, 20000, srng2).stats.q3, dev.stats.q3);
}

TEST(CompleteBySymmetry, DegenerateCloudsAreStatuses) {
  ViewGeometry g;
  g.width = g.height = 4;
  g.fx = g.fy = 4;
  g.depth_m.assign(16, 1.0f);
  g.mask.assign(16, 1);
  EXPECT_EQ(complete_by_symmetry({}, g, {0, 0, 1}, {}).status, "too_few_points");
  EXPECT_EQ(complete_by_symmetry({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, g, {0, 0, 1}, {}).status, "ok");
}

}  // namespace
}  // namespace tabletop::shape
