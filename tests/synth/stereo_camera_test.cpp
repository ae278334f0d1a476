#include "tabletop/synth/stereo_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tabletop/core/rng.hpp"
#include "tabletop/synth/scene3d.hpp"

namespace tabletop::synth {
namespace {

// Poses and ray hits in double: a handful of roundings of metre-scale values.
constexpr double kExact = 1e-12;
// Depths and cloud points are stored as float: spacing ~1.2e-7 near 1 m, so 1e-6 m covers the
// float rounding and the double arithmetic before it.
constexpr double kFloatTolerance = 1e-6;
// Statistical checks are met within five standard errors (fixed seeds; a failure means a wrong
// model, not bad luck).
constexpr double kStandardErrors = 5.0;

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

// Small odd-sized intrinsics whose principal point is the centre of pixel (kCentreU, kCentreV).
constexpr int kCentreU = 50, kCentreV = 40;
PinholeIntrinsics small_intrinsics() {
  PinholeIntrinsics in;
  in.width = 2 * kCentreU + 1;
  in.height = 2 * kCentreV + 1;
  in.cx = kCentreU;
  in.cy = kCentreV;
  return in;
}

// Camera straight above (x, y) at height z, looking down; image up = table +y.
CameraPose looking_down(double x, double y, double z) {
  return look_at({x, y, z}, {x, y, 0}, Eigen::Vector3d::UnitY());
}

TEST(LookAtTest, OpticalConvention) {
  // Looking along table +x with z up: camera x (right) = -y, camera y (down) = -z.
  const CameraPose pose = look_at({0, 0, 1}, {2, 0, 1});
  const Eigen::Matrix3d r = pose.table_from_camera.linear();
  expect_vector_near(r.col(0), -Eigen::Vector3d::UnitY(), kExact);
  expect_vector_near(r.col(1), -Eigen::Vector3d::UnitZ(), kExact);
  expect_vector_near(r.col(2), Eigen::Vector3d::UnitX(), kExact);
  expect_vector_near(pose.table_from_camera.translation(), {0, 0, 1}, kExact);
  // A point 1 m ahead and 0.1 m to the right in the image.
  expect_vector_near(pose.table_from_camera * Eigen::Vector3d(0.1, 0, 1), {1, -0.1, 1}, kExact);
}

TEST(LookAtTest, RejectsDegenerateViews) {
  expect_invalid_naming([] { look_at({0, 0, 1}, {0, 0, 0}); }, "up");  // up parallel to the view
  expect_invalid_naming([] { look_at({0, 0, 1}, {0, 0, 1}); }, "target");
  expect_invalid_naming([] { head_pose_fixating({0, 0, 1}, {0, 0, 0}); }, "head_pose_fixating");
}

TEST(HeadPoseTest, DefaultHeadBesideTheTableFixatesThePoint) {
  Scene3DParams params;
  params.table_size_y_m = 1.4;
  const Eigen::Vector3d head = default_head_position(params);
  expect_vector_near(head, {-kHeadSetbackM, 0.7, kHeadHeightM}, kExact);
  const Eigen::Vector3d fixation(0.6, 0.3, 0.1);
  const CameraPose pose = head_pose_fixating(head, fixation);
  const Eigen::Matrix3d r = pose.table_from_camera.linear();
  expect_vector_near(r.col(2), (fixation - head).normalized(), kExact);
  EXPECT_NEAR(r.col(0).z(), 0.0, kExact);  // upright: the image rows are horizontal
  EXPECT_LT(r.col(1).z(), 0.0);            // image down points down
  // The ray through the principal point meets the fixation point (on the table: fixate z = 0).
  const Eigen::Vector3d on_table(0.6, 0.3, 0.0);
  const CameraPose at_table = head_pose_fixating(head, on_table);
  Ray ray;
  ray.origin = head;
  ray.direction = at_table.table_from_camera.linear() * Eigen::Vector3d::UnitZ();
  const RayHit hit = cast_ray(Scene3D{}, ray, 10.0);
  ASSERT_TRUE(hit.hit);
  expect_vector_near(hit.point, on_table, kExact);
}

TEST(RenderDepthTest, NoiseFreeBoxDepthAndCloud) {
  Scene3D scene;
  Box3D box;
  box.center_xy = Eigen::Vector2d(0.5, 0.5);
  box.yaw_rad = 0.4;
  box.size_m = Eigen::Vector3d(0.2, 0.1, 0.15);
  scene.objects = {Object3D::make_box(box, 0)};
  StereoParams params;
  params.intrinsics = small_intrinsics();
  const CameraPose pose = looking_down(0.5, 0.5, 1.0);
  const DepthImage image = render_depth(scene, pose, params, nullptr);
  ASSERT_EQ(image.width, params.intrinsics.width);
  ASSERT_EQ(image.height, params.intrinsics.height);
  ASSERT_EQ(image.depth_m.size(), static_cast<std::size_t>(image.width * image.height));
  const std::size_t centre = image.index(kCentreU, kCentreV);
  EXPECT_NEAR(image.depth_m[centre], 1.0 - 0.15, kFloatTolerance);
  EXPECT_EQ(image.object_id[centre], 0);

  // The footprint at 1 m depth is 0.19 m x 0.15 m, inside the table: every pixel returns.
  const Cloud3D cloud = to_table_cloud(image, pose, params.intrinsics);
  ASSERT_EQ(cloud.points.size(), image.depth_m.size());
  ASSERT_EQ(cloud.object_id.size(), cloud.points.size());
  expect_vector_near(cloud.sensor_origin, {0.5, 0.5, 1.0}, kExact);
  // Footprints grown and shrunk by the float tolerance: a top point can lie on the edge.
  Box3D grown = box, shrunk = box;
  grown.size_m.head<2>().array() += 2 * kFloatTolerance;
  shrunk.size_m.head<2>().array() -= 2 * kFloatTolerance;
  int box_points = 0, table_points = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (cloud.object_id[i] == 0) {
      ++box_points;
      EXPECT_NEAR(p.z(), box.size_m.z(), kFloatTolerance) << i;
      EXPECT_TRUE(Object3D::make_box(grown, 0).covers(p.x(), p.y())) << i;
    } else {
      ASSERT_EQ(cloud.object_id[i], kTableId);
      ++table_points;
      EXPECT_NEAR(p.z(), 0.0, kFloatTolerance) << i;
      EXPECT_FALSE(Object3D::make_box(shrunk, 0).covers(p.x(), p.y())) << i;
    }
  }
  EXPECT_GT(box_points, 0);
  EXPECT_GT(table_points, 0);

  // Every second pixel in u and v, from pixel 0: 51 x 41 points.
  const Cloud3D sparse = to_table_cloud(image, pose, params.intrinsics, 2);
  EXPECT_EQ(sparse.points.size(), static_cast<std::size_t>(51 * 41));
}

TEST(RenderDepthTest, ObliqueViewOfTheBoxTop) {
  Scene3D scene;
  Box3D box;
  box.center_xy = Eigen::Vector2d(0.5, 0.5);
  box.yaw_rad = 0.4;
  box.size_m = Eigen::Vector3d(0.2, 0.1, 0.15);
  scene.objects = {Object3D::make_box(box, 0)};
  StereoParams params;
  params.intrinsics = small_intrinsics();
  // 45 degrees down from the -x side onto the top's centre: the ray stays above the top until it
  // reaches it, so the centre pixel sees the top at depth 0.6 sqrt(2).
  const Eigen::Vector3d top_centre(0.5, 0.5, 0.15);
  const CameraPose pose = look_at(top_centre + Eigen::Vector3d(-0.6, 0, 0.6), top_centre);
  const DepthImage image = render_depth(scene, pose, params, nullptr);
  const std::size_t centre = image.index(kCentreU, kCentreV);
  EXPECT_NEAR(image.depth_m[centre], 0.6 * std::numbers::sqrt2, kFloatTolerance);
  EXPECT_EQ(image.object_id[centre], 0);
}

TEST(RenderDepthTest, NoReturnIsNaNWithNoId) {
  StereoParams params;
  params.intrinsics = small_intrinsics();
  // Looking up at the sky.
  const CameraPose up = look_at({0.5, 0.5, 1.0}, {0.5, 0.5, 2.0}, Eigen::Vector3d::UnitY());
  // Looking down on the table from beyond the maximum range.
  const CameraPose far = looking_down(0.5, 0.5, params.max_range_m + 1.0);
  for (const CameraPose& pose : {up, far}) {
    const DepthImage image = render_depth(Scene3D{}, pose, params, nullptr);
    for (std::size_t i = 0; i < image.depth_m.size(); ++i) {
      EXPECT_TRUE(std::isnan(image.depth_m[i]));
      EXPECT_EQ(image.object_id[i], kNoReturnId);
    }
    EXPECT_TRUE(to_table_cloud(image, pose, params.intrinsics).points.empty());
  }
}

TEST(RenderDepthTest, NonPositiveNoisyDisparityGivesNoReturn) {
  StereoParams params;
  params.intrinsics = small_intrinsics();
  // The true disparity at 1 m is f b = 47.25 px; 50 px of noise makes it non-positive often.
  params.disparity_noise_px = 50.0;
  Rng rng(11);
  const DepthImage image = render_depth(Scene3D{}, looking_down(0.5, 0.5, 1.0), params, &rng);
  int no_returns = 0;
  for (std::size_t i = 0; i < image.depth_m.size(); ++i) {
    if (std::isnan(image.depth_m[i])) {
      ++no_returns;
      EXPECT_EQ(image.object_id[i], kNoReturnId);
    } else {
      EXPECT_GT(image.depth_m[i], 0.0f);
      EXPECT_EQ(image.object_id[i], kTableId);
    }
  }
  EXPECT_GT(no_returns, 0);
  EXPECT_LT(no_returns, static_cast<int>(image.depth_m.size()));
}

TEST(RenderDepthTest, NoiseIsDeterministicForASeed) {
  StereoParams params;
  params.intrinsics = small_intrinsics();
  const CameraPose pose = looking_down(0.5, 0.5, 1.0);
  Rng a(5), b(5);
  const DepthImage first = render_depth(Scene3D{}, pose, params, &a);
  const DepthImage second = render_depth(Scene3D{}, pose, params, &b);
  EXPECT_EQ(first.depth_m, second.depth_m);
  EXPECT_EQ(first.object_id, second.object_id);
}

TEST(RenderDepthTest, DepthSpreadGrowsWithTheSquareOfTheDistance) {
  // A bare 4 m table seen head-on: every pixel's true depth is the camera height z, so the pixels
  // are independent samples of the noisy depth at z.
  Scene3D scene;
  scene.table_size_x_m = 4.0;
  scene.table_size_y_m = 4.0;
  StereoParams params;
  params.intrinsics.width = 200;  // a 0.76 m footprint at 2 m: inside the table
  params.intrinsics.height = 200;
  params.intrinsics.cx = 99.5;
  params.intrinsics.cy = 99.5;
  const double focal_baseline = params.intrinsics.fx * params.baseline_m;
  Rng rng(2024);
  std::vector<double> spreads;
  const std::vector<double> distances_m = {0.5, 1.0, 2.0};
  for (double z : distances_m) {
    const DepthImage image = render_depth(scene, looking_down(2.0, 2.0, z), params, &rng);
    const int n = static_cast<int>(image.depth_m.size());
    double sum = 0;
    for (float depth : image.depth_m) {
      ASSERT_TRUE(std::isfinite(depth));  // disparity >= 23 px: 80 sigma from zero
      sum += depth;
    }
    const double mean = sum / n;
    double sum_sq = 0;
    for (float depth : image.depth_m) sum_sq += (depth - mean) * (depth - mean);
    const double sd = std::sqrt(sum_sq / (n - 1));
    // z' = z / (1 + x), x = e / d ~ N(0, s^2), s = sigma_d / d: to second order (delta method)
    // E z' = z (1 + s^2) and sd z' = z s (1 + 4 s^2); z s = z^2 sigma_d / (f b), the model.
    const double s = params.disparity_noise_px * z / focal_baseline;
    const double model_sd = z * z * params.disparity_noise_px / focal_baseline;
    const double expected_sd = model_sd * (1 + 4 * s * s);
    const double expected_mean = z * (1 + s * s);
    // Standard errors: sd / sqrt(n) of the mean, sd / sqrt(2 (n - 1)) of a (near-Gaussian) sd.
    EXPECT_NEAR(mean, expected_mean, kStandardErrors * expected_sd / std::sqrt(n)) << z;
    EXPECT_NEAR(sd, expected_sd, kStandardErrors * expected_sd / std::sqrt(2.0 * (n - 1))) << z;
    spreads.push_back(sd);
  }
  // 0.5 m -> 2 m is a factor 4 in distance and 16 in spread; the relative error of a ratio of
  // independent sd estimates is about sqrt(2) times that of one.
  const double n = params.intrinsics.width * params.intrinsics.height;
  const double ratio = spreads[2] / spreads[0];
  const double s_near = params.disparity_noise_px * distances_m[0] / focal_baseline;
  const double s_far = params.disparity_noise_px * distances_m[2] / focal_baseline;
  const double expected_ratio = 16.0 * (1 + 4 * s_far * s_far) / (1 + 4 * s_near * s_near);
  EXPECT_NEAR(ratio, expected_ratio,
              kStandardErrors * std::sqrt(2.0) * expected_ratio / std::sqrt(2.0 * (n - 1)));
}

TEST(RenderDepthTest, RejectsBadParams) {
  const CameraPose pose = looking_down(0.5, 0.5, 1.0);
  StereoParams params;
  params.intrinsics = small_intrinsics();
  params.baseline_m = 0.0;
  expect_invalid_naming([&] { render_depth(Scene3D{}, pose, params, nullptr); },
                        "StereoParams.baseline_m");
  params.baseline_m = 0.09;
  params.disparity_noise_px = -1.0;
  expect_invalid_naming([&] { render_depth(Scene3D{}, pose, params, nullptr); },
                        "StereoParams.disparity_noise_px");
  params.disparity_noise_px = 0.3;
  params.intrinsics.fx = 0.0;
  expect_invalid_naming([&] { render_depth(Scene3D{}, pose, params, nullptr); },
                        "StereoParams.intrinsics.fx");
  params.intrinsics = small_intrinsics();
  CameraPose scaled = pose;
  scaled.table_from_camera.linear() *= 2.0;
  expect_invalid_naming([&] { render_depth(Scene3D{}, scaled, params, nullptr); },
                        "CameraPose.table_from_camera");
}

TEST(ToTableCloudTest, RejectsMismatchedImage) {
  const CameraPose pose = looking_down(0.5, 0.5, 1.0);
  StereoParams params;
  params.intrinsics = small_intrinsics();
  const DepthImage image = render_depth(Scene3D{}, pose, params, nullptr);
  expect_invalid_naming([&] { to_table_cloud(image, pose, params.intrinsics, 0); }, "stride");
  PinholeIntrinsics wider = params.intrinsics;
  wider.width += 1;
  expect_invalid_naming([&] { to_table_cloud(image, pose, wider); }, "DepthImage.width");
  DepthImage truncated = image;
  truncated.depth_m.pop_back();
  expect_invalid_naming([&] { to_table_cloud(truncated, pose, params.intrinsics); },
                        "DepthImage.depth_m");
}

}  // namespace
}  // namespace tabletop::synth
