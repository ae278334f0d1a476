// Partial views of one object: its table pose, the stereo noise on the object's points, the
// mismatch rate, and the mask.
#include "tabletop/synth/object_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tabletop/synth/household_meshes.hpp"

namespace tabletop::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Distance from p to the surface of the axis-aligned box [lo, hi] (p outside or inside).
double box_surface_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                            const Eigen::Vector3d& hi) {
  const Eigen::Vector3d c = (lo + hi) / 2, h = (hi - lo) / 2;
  const Eigen::Vector3d q = (p - c).cwiseAbs() - h;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return std::abs(outside + inside);
}

TEST(TablePose, LongestFootprintAxisAlongYThenYawed) {
  const TriangleMesh box = box_mesh(0.05, 0.2, 0.1);  // already long in y
  const TriangleMesh turned =
      transformed(box, Eigen::Isometry3d(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ())));
  for (const TriangleMesh* m : {&box, &turned}) {
    const Eigen::AlignedBox3d b0 = bounding_box(transformed(*m, table_pose(*m, 0.0)));
    EXPECT_NEAR(b0.sizes().y(), 0.2, 1e-9);
    EXPECT_NEAR(b0.sizes().x(), 0.05, 1e-9);
    EXPECT_NEAR(b0.min().z(), 0.0, 1e-12);
    EXPECT_NEAR(b0.center().x(), 0.0, 1e-9);
    EXPECT_NEAR(b0.center().y(), 0.0, 1e-9);
    const Eigen::AlignedBox3d b90 = bounding_box(transformed(*m, table_pose(*m, kPi / 2)));
    EXPECT_NEAR(b90.sizes().x(), 0.2, 1e-9);
  }
}

TEST(ObjectView, NoiseFreePointsLieOnTheObjectAndTheMaskIsItsSilhouette) {
  const TriangleMesh box = box_mesh(0.1, 0.16, 0.12);
  const TriangleMesh placed = transformed(box, table_pose(box, 0.0));
  ObjectViewParams p;
  p.stereo.disparity_noise_px = 0;
  p.outlier_fraction = 0;
  Rng rng(3);
  const ObjectView v = render_object_view(placed, p, rng);
  const Eigen::AlignedBox3d b = bounding_box(placed);
  ASSERT_GT(v.cloud.size(), 2000u);
  std::size_t masked = 0;
  for (auto m : v.mask) masked += m;
  EXPECT_EQ(masked, v.cloud.size());  // stride 1, no mismatches: one point per object pixel
  for (const auto& q : v.cloud) ASSERT_LT(box_surface_distance(q, b.min(), b.max()), 1e-5);
  // The camera is on the -x side, above: it sees the -x face and the top, never the +x face.
  for (const auto& q : v.cloud) ASSERT_LT(q.x(), b.max().x() - 1e-4);
}

TEST(ObjectView, DepthNoiseAndMismatchRateFollowTheModel) {
  const TriangleMesh box = box_mesh(0.1, 0.16, 0.12);
  const TriangleMesh placed = transformed(box, table_pose(box, 0.3));
  ObjectViewParams p;
  p.outlier_fraction = 0.05;
  Rng rng(4);
  const ObjectView v = render_object_view(placed, p, rng);
  const Eigen::AlignedBox3d bb = bounding_box(box);
  // The placed box is box turned about z: measure distances in its own frame.
  const Eigen::Isometry3d to_box = table_pose(box, 0.3).inverse();
  const Eigen::Vector3d eye = v.camera.table_from_camera.translation();
  std::size_t outliers = 0;
  double sum_sq_ratio = 0;
  std::size_t inliers = 0;
  for (std::size_t i = 0; i < v.cloud.size(); ++i) {
    if (v.is_outlier[i]) {
      ++outliers;
      continue;
    }
    const double z = (v.cloud[i] - eye).norm();  // ~ depth; sigma_z = z^2 sigma_d / (f b)
    const double sigma =
        z * z * p.stereo.disparity_noise_px / (p.stereo.intrinsics.fx * p.stereo.baseline_m);
    const double d = box_surface_distance(to_box * v.cloud[i], bb.min(), bb.max());
    sum_sq_ratio += (d / sigma) * (d / sigma);
    ++inliers;
  }
  // Along-ray noise seen as distance to the surface is at most the along-ray error: the RMS of
  // d / sigma_z is below 1 (and well above 0: the noise is there).
  const double rms = std::sqrt(sum_sq_ratio / static_cast<double>(inliers));
  EXPECT_LT(rms, 1.05);
  EXPECT_GT(rms, 0.3);
  // Mismatches: binomial(n, 0.05) within 5 standard deviations.
  const double n = static_cast<double>(v.cloud.size());
  EXPECT_NEAR(static_cast<double>(outliers), 0.05 * n, 5 * std::sqrt(n * 0.05 * 0.95));
}

TEST(ObjectView, BadParametersNameTheField) {
  const TriangleMesh box = box_mesh(0.1, 0.1, 0.1);
  Rng rng(1);
  ObjectViewParams p;
  p.elevation_deg = 95;
  try {
    render_object_view(box, p, rng);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "render_object_view: ObjectViewParams.elevation_deg = 95 (must be in (0, 90))");
  }
  p = {};
  p.outlier_fraction = -0.1;
  EXPECT_THROW(render_object_view(box, p, rng), std::invalid_argument);
  EXPECT_THROW(table_pose(TriangleMesh{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::synth
