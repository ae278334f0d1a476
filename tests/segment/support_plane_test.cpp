#include "tabletop/segment/support_plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "../data_root.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/io/pcd.hpp"

namespace tabletop::segment {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

fs::path data_root() { return tabletop::testing::test_data_root(); }

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = a.normalized().dot(b.normalized());
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
}

// Plane z = 0.02 x - 0.01 y + 0.7 [m] seen from the origin: 2100 points with 2 mm Gaussian noise
// in z, 900 uniform outliers (30 %) in the box around it, and 50 invalid (NaN) points mixed in.
struct SyntheticScene {
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> on_plane;
  Eigen::Vector3d normal;  // unit, towards the origin
  double offset = 0.0;
};

SyntheticScene make_scene(std::uint64_t seed) {
  SyntheticScene s;
  Rng rng(seed);
  for (int i = 0; i < 3050; ++i) {
    if (i % 61 == 0) {
      s.points.emplace_back(kNaN, kNaN, kNaN);
      s.on_plane.push_back(false);
    } else if (rng.uniform() < 0.7) {
      const double x = rng.uniform(-0.5, 0.5);
      const double y = rng.uniform(-0.5, 0.5);
      const double z = 0.02 * x - 0.01 * y + 0.7 + rng.normal(0.0, 0.002);
      s.points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      s.on_plane.push_back(true);
    } else {
      s.points.emplace_back(static_cast<float>(rng.uniform(-0.5, 0.5)),
                            static_cast<float>(rng.uniform(-0.5, 0.5)),
                            static_cast<float>(rng.uniform(0.2, 1.2)));
      s.on_plane.push_back(false);
    }
  }
  // 0.02 x - 0.01 y - z + 0.7 = 0; at the origin the left side is +0.7 > 0, so this normal already
  // points towards the sensor.
  const Eigen::Vector3d n(0.02, -0.01, -1.0);
  s.normal = n.normalized();
  s.offset = 0.7 / n.norm();
  return s;
}

TEST(FitSupportPlaneTest, RecoversNoisyPlaneWithOutliers) {
  const SyntheticScene scene = make_scene(7);
  const PlaneFit fit = fit_support_plane(scene.points, Eigen::Vector3f::Zero(), PlaneFitParams{});
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_TRUE(fit.message.empty());
  EXPECT_NEAR(fit.normal.norm(), 1.0, 1e-9);
  EXPECT_LT(angle_deg(fit.normal, scene.normal), 1.0);
  EXPECT_NEAR(fit.offset, scene.offset, 0.003);
  EXPECT_GT(fit.offset, 0.0);  // n . sensor_origin + offset > 0 with the sensor at the origin

  int true_plane = 0;
  for (int i : fit.inliers) {
    ASSERT_GE(i, 0);
    ASSERT_LT(static_cast<std::size_t>(i), scene.points.size());
    ASSERT_TRUE(scene.points[static_cast<std::size_t>(i)].allFinite());
    if (scene.on_plane[static_cast<std::size_t>(i)]) ++true_plane;
  }
  const int plane_points =
      static_cast<int>(std::count(scene.on_plane.begin(), scene.on_plane.end(), true));
  EXPECT_GT(true_plane, 0.99 * plane_points);  // 5 sigma band: practically all plane points
  EXPECT_LT(static_cast<int>(fit.inliers.size()) - true_plane, 0.05 * plane_points);
  EXPECT_TRUE(std::is_sorted(fit.inliers.begin(), fit.inliers.end()));
}

TEST(FitSupportPlaneTest, NormalFollowsTheSensorSide) {
  const SyntheticScene scene = make_scene(7);
  const Eigen::Vector3f above(0.0f, 0.0f, 2.0f);  // on the other side of the plane
  const PlaneFit fit = fit_support_plane(scene.points, above, PlaneFitParams{});
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_GT(fit.normal.dot(above.cast<double>()) + fit.offset, 0.0);
  EXPECT_LT(angle_deg(fit.normal, -scene.normal), 1.0);
  EXPECT_NEAR(fit.offset, -scene.offset, 0.003);
}

TEST(FitSupportPlaneTest, SameSeedGivesSameFit) {
  const SyntheticScene scene = make_scene(11);
  PlaneFitParams params;
  params.seed = 1234;
  const PlaneFit a = fit_support_plane(scene.points, Eigen::Vector3f::Zero(), params);
  const PlaneFit b = fit_support_plane(scene.points, Eigen::Vector3f::Zero(), params);
  ASSERT_TRUE(a.ok) << a.message;
  ASSERT_TRUE(b.ok) << b.message;
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.offset, b.offset);

  params.seed = 99;  // another sample sequence still finds the same plane
  const PlaneFit c = fit_support_plane(scene.points, Eigen::Vector3f::Zero(), params);
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_LT(angle_deg(c.normal, a.normal), 1.0);
}

TEST(FitSupportPlaneTest, TooFewFinitePointsIsAnOutcomeNotAnError) {
  const std::vector<Eigen::Vector3f> nan_points(100, Eigen::Vector3f::Constant(kNaN));
  const PlaneFit all_nan = fit_support_plane(nan_points, Eigen::Vector3f::Zero(), PlaneFitParams{});
  EXPECT_FALSE(all_nan.ok);
  EXPECT_FALSE(all_nan.message.empty());
  EXPECT_TRUE(all_nan.inliers.empty());

  const std::vector<Eigen::Vector3f> two = {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(1, 0, 1)};
  const PlaneFit two_fit = fit_support_plane(two, Eigen::Vector3f::Zero(), PlaneFitParams{});
  EXPECT_FALSE(two_fit.ok);
  EXPECT_FALSE(two_fit.message.empty());

  const PlaneFit empty = fit_support_plane({}, Eigen::Vector3f::Zero(), PlaneFitParams{});
  EXPECT_FALSE(empty.ok);
}

TEST(FitSupportPlaneTest, CollinearPointsGiveNoPlane) {
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(0.01f * static_cast<float>(i), 0.0f, 1.0f);
  const PlaneFit fit = fit_support_plane(line, Eigen::Vector3f::Zero(), PlaneFitParams{});
  EXPECT_FALSE(fit.ok);
  EXPECT_FALSE(fit.message.empty());
}

TEST(FitSupportPlaneTest, SmallInlierFractionIsReported) {
  const SyntheticScene scene = make_scene(3);
  PlaneFitParams params;
  params.min_inlier_fraction = 0.9;  // the plane holds about 70 % of the points
  const PlaneFit fit = fit_support_plane(scene.points, Eigen::Vector3f::Zero(), params);
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.message.find("min_inlier_fraction"), std::string::npos) << fit.message;
  EXPECT_LT(angle_deg(fit.normal, scene.normal), 1.0);  // the plane found is still reported
}

TEST(FitSupportPlaneTest, InvalidParamsThrow) {
  const SyntheticScene scene = make_scene(3);
  PlaneFitParams params;
  params.iterations = 0;
  EXPECT_THROW(fit_support_plane(scene.points, Eigen::Vector3f::Zero(), params), DataError);
  params = PlaneFitParams{};
  params.inlier_distance_m = -0.01;
  EXPECT_THROW(fit_support_plane(scene.points, Eigen::Vector3f::Zero(), params), DataError);
  params = PlaneFitParams{};
  params.min_inlier_fraction = 1.5;
  EXPECT_THROW(fit_support_plane(scene.points, Eigen::Vector3f::Zero(), params), DataError);
}

TEST(FitSupportPlaneTest, FindsTableInRecordedMosdScene) {
  const fs::path path = data_root() / "mosd" / "learn" / "learn0.pcd";
  if (!fs::exists(path)) GTEST_SKIP() << "recorded data absent: " << path << " (set TABLETOP_DATA)";
  const io::PointCloud cloud = io::read_pcd(path);
  const PlaneFit fit = fit_support_plane(cloud.points, cloud.sensor_origin, PlaneFitParams{});
  ASSERT_TRUE(fit.ok) << fit.message;
  const double fraction =
      static_cast<double>(fit.inliers.size()) / static_cast<double>(cloud.count_finite());
  EXPECT_GT(fraction, 0.3);
  EXPECT_GT(fit.normal.dot(cloud.sensor_origin.cast<double>()) + fit.offset, 0.0);
}

}  // namespace
}  // namespace tabletop::segment
