#include "tabletop/maps/recognition_sensor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/rng.hpp"

namespace tabletop::maps {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint64_t kTestSeed = 20240611;
// Acceptance of a fitted pose (the study's protocol): centre within 5 mm, yaw within 3 degrees.
constexpr double kCentreToleranceM = 0.005;
constexpr double kYawToleranceRad = 3.0 * kPi / 180.0;
// A filled square's yaw, four rms of its error (see check_box_fits).
constexpr double kFilledSquareYawToleranceRad = 6.0 * kPi / 180.0;
// Point noise of the synthetic clouds, per axis: about that of stereo at arm's length.
constexpr double kNoiseM = 0.002;
// Share of all points that are outliers, uniform in a square around the object.
constexpr double kOutlierFraction = 0.2;
// Points on the object in every synthetic cloud (plus the outliers).
constexpr int kObjectPoints = 240;
// Random poses, sizes and RANSAC seeds per kind of cloud.
constexpr int kTrials = 10;
// box_enclose_fraction with 20% outliers: it must stay below the 80% of points on the object.
constexpr double kEncloseWithOutliers = 0.75;
// Inliers of an outline fit: within 2.5 sigma of the outline are 98.8% of the object's points.
constexpr double kMinInlierShare = 0.9;
// Median residual of an outline fit: the median over the object's 80% and far outliers of
// |N(0, sigma)| is about 0.9 sigma; this leaves room for sampling.
constexpr double kMaxMedianResidualM = 1.5 * kNoiseM;
// Closed-form probabilities evaluated the same way: rounding of a rotation, and the tails of the
// blur beyond the far sides (every half side here is at least 8 sigmas: Phi(-8) < 1e-15).
constexpr double kProbabilityTolerance = 1e-12;
// Analytic distances: rounding of a rotation of coordinates of order 1 m.
constexpr double kDistanceToleranceM = 1e-12;
// A cell centre this many blur sigmas inside the footprint has p >= Phi(3)^2 > 0.99: measured.
constexpr double kDeepInteriorSigmas = 3.0;

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

Eigen::Vector2d noisy(const Eigen::Vector2d& p, Rng& rng) {
  const double nx = rng.normal(0.0, kNoiseM);
  const double ny = rng.normal(0.0, kNoiseM);
  return p + Eigen::Vector2d(nx, ny);
}

/// Appends outliers, kOutlierFraction of the resulting cloud, uniform in the square of half side
/// half_side_m around center.
void add_outliers(std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& center,
                  double half_side_m, Rng& rng) {
  const auto n =
      static_cast<int>(std::lround(points.size() * kOutlierFraction / (1.0 - kOutlierFraction)));
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-half_side_m, half_side_m);
    const double y = rng.uniform(-half_side_m, half_side_m);
    points.push_back(center + Eigen::Vector2d(x, y));
  }
}

/// The half of a circle's outline a viewer in direction view_rad from the centre sees.
std::vector<Eigen::Vector2d> visible_half_circle(const Eigen::Vector2d& center, double radius_m,
                                                 double view_rad, Rng& rng) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < kObjectPoints; ++i) {
    const double a = view_rad + rng.uniform(-0.5 * kPi, 0.5 * kPi);
    points.push_back(noisy(center + radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)), rng));
  }
  return points;
}

std::vector<Eigen::Vector2d> filled_disc(const Eigen::Vector2d& center, double radius_m, Rng& rng) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < kObjectPoints; ++i) {
    const double rho = radius_m * std::sqrt(rng.uniform());
    const double a = rng.uniform(0.0, 2.0 * kPi);
    points.push_back(noisy(center + rho * Eigen::Vector2d(std::cos(a), std::sin(a)), rng));
  }
  return points;
}

struct BoxTruth {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  double side_x_m = 0.1;
  double side_y_m = 0.1;
};

/// A point at arc length s along the outline, counter-clockwise from the corner (-a/2, -b/2) in
/// the box frame; with s in [0, a + b) only the two sides from that corner (what one viewer sees).
Eigen::Vector2d on_outline(const BoxTruth& box, double s) {
  const double a = box.side_x_m, b = box.side_y_m;
  Eigen::Vector2d q;
  if (s < a) {
    q = {-0.5 * a + s, -0.5 * b};
  } else if (s < a + b) {
    q = {0.5 * a, -0.5 * b + (s - a)};
  } else if (s < 2 * a + b) {
    q = {0.5 * a - (s - a - b), 0.5 * b};
  } else {
    q = {-0.5 * a, 0.5 * b - (s - 2 * a - b)};
  }
  return box.center + rotate(q, box.yaw_rad);
}

std::vector<Eigen::Vector2d> box_outline(const BoxTruth& box, double outline_share, Rng& rng) {
  const double length = outline_share * 2.0 * (box.side_x_m + box.side_y_m);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < kObjectPoints; ++i) {
    points.push_back(noisy(on_outline(box, rng.uniform(0.0, length)), rng));
  }
  return points;
}

std::vector<Eigen::Vector2d> filled_box(const BoxTruth& box, Rng& rng) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < kObjectPoints; ++i) {
    const Eigen::Vector2d q(rng.uniform(-0.5, 0.5) * box.side_x_m,
                            rng.uniform(-0.5, 0.5) * box.side_y_m);
    points.push_back(noisy(box.center + rotate(q, box.yaw_rad), rng));
  }
  return points;
}

double yaw_error(double fitted, double truth, double period) {
  return std::abs(std::remainder(fitted - truth, period));
}

Eigen::Vector2d random_center(Rng& rng) {
  const double x = rng.uniform(0.2, 0.8);
  const double y = rng.uniform(0.2, 0.8);
  return {x, y};
}

/// A random box of household size with aspect >= 1.3 (a near-square box is its own test), the
/// longer side along its x or y axis at random.
BoxTruth random_box(Rng& rng) {
  BoxTruth box;
  box.center = random_center(rng);
  box.yaw_rad = rng.uniform(0.0, kPi);
  const double longer = rng.uniform(0.06, 0.2);
  const double shorter = std::max(0.04, longer / rng.uniform(1.3, 3.0));
  const bool swap = rng.uniform() < 0.5;
  box.side_x_m = swap ? shorter : longer;
  box.side_y_m = swap ? longer : shorter;
  return box;
}

RansacParams trial_params(std::uint64_t seed, double enclose_fraction) {
  RansacParams params;
  params.seed = seed;
  params.box_enclose_fraction = enclose_fraction;
  return params;
}

enum class BoxCloud { kOutline, kVisibleSides, kFilled };

/// Fits kTrials random boxes from clouds of the given kind with 20% outliers and checks the pose.
void check_box_fits(BoxCloud kind, const char* stream, bool square) {
  for (int t = 0; t < kTrials; ++t) {
    Rng rng = Rng::derive(kTestSeed, stream, t);
    BoxTruth box = random_box(rng);
    if (square) box.side_y_m = box.side_x_m;
    std::vector<Eigen::Vector2d> points;
    switch (kind) {
      case BoxCloud::kOutline:
        points = box_outline(box, 1.0, rng);
        break;
      case BoxCloud::kVisibleSides:
        points = box_outline(box, 0.5, rng);
        break;
      case BoxCloud::kFilled:
        points = filled_box(box, rng);
        break;
    }
    add_outliers(points, box.center, std::hypot(box.side_x_m, box.side_y_m), rng);
    const PoseEstimate2D fit =
        fit_box(points, box.side_x_m, box.side_y_m, trial_params(t + 1, kEncloseWithOutliers));
    SCOPED_TRACE(std::string(stream) + " trial " + std::to_string(t) + ": sides " +
                 std::to_string(box.side_x_m) + " x " + std::to_string(box.side_y_m) + ", yaw " +
                 std::to_string(box.yaw_rad));
    ASSERT_TRUE(fit.ok) << fit.message;
    EXPECT_LT((fit.center_xy - box.center).norm(), kCentreToleranceM);
    // A filled square's yaw rests on its edge points alone (no moments, no long side): over 100
    // random filled squares with 20% outliers its error has an rms of 1.5 degrees and a maximum of
    // 5.6 (1.1 and 4.2 without outliers, about the information bound of 240 points with 2 mm
    // noise), so 3 degrees, 2 rms, fails about one trial in 20 whatever the fit.
    const double yaw_tolerance =
        square && kind == BoxCloud::kFilled ? kFilledSquareYawToleranceRad : kYawToleranceRad;
    EXPECT_LT(yaw_error(fit.yaw_rad, box.yaw_rad, square ? 0.5 * kPi : kPi), yaw_tolerance);
    EXPECT_GE(fit.yaw_rad, 0.0);
    EXPECT_LT(fit.yaw_rad, kPi);
    EXPECT_EQ(fit.filled_footprint, kind == BoxCloud::kFilled);
    if (kind != BoxCloud::kFilled) {
      EXPECT_GE(fit.inliers, kMinInlierShare * kObjectPoints);
      EXPECT_LT(fit.median_residual_m, kMaxMedianResidualM);
    }
  }
}

TEST(FitCylinderTest, RecoversThePoseFromTheVisibleHalfOutlineWithOutliers) {
  for (int t = 0; t < kTrials; ++t) {
    Rng rng = Rng::derive(kTestSeed, "cylinder/half-outline", t);
    const Eigen::Vector2d center = random_center(rng);
    const double radius = rng.uniform(0.03, 0.06);
    std::vector<Eigen::Vector2d> points =
        visible_half_circle(center, radius, rng.uniform(0.0, 2.0 * kPi), rng);
    add_outliers(points, center, 2.0 * radius, rng);
    const PoseEstimate2D fit = fit_cylinder(points, radius, trial_params(t + 1, 0.9));
    SCOPED_TRACE("trial " + std::to_string(t) + ": radius " + std::to_string(radius));
    ASSERT_TRUE(fit.ok) << fit.message;
    EXPECT_LT((fit.center_xy - center).norm(), kCentreToleranceM);
    EXPECT_EQ(fit.yaw_rad, 0.0);
    EXPECT_FALSE(fit.filled_footprint);
    EXPECT_GE(fit.inliers, kMinInlierShare * kObjectPoints);
    EXPECT_LT(fit.median_residual_m, kMaxMedianResidualM);
  }
}

TEST(FitCylinderTest, RecoversThePoseFromAFilledFootprintWithOutliers) {
  for (int t = 0; t < kTrials; ++t) {
    Rng rng = Rng::derive(kTestSeed, "cylinder/filled", t);
    const Eigen::Vector2d center = random_center(rng);
    const double radius = rng.uniform(0.03, 0.06);
    std::vector<Eigen::Vector2d> points = filled_disc(center, radius, rng);
    add_outliers(points, center, 2.0 * radius, rng);
    const PoseEstimate2D fit = fit_cylinder(points, radius, trial_params(t + 1, 0.9));
    SCOPED_TRACE("trial " + std::to_string(t) + ": radius " + std::to_string(radius));
    ASSERT_TRUE(fit.ok) << fit.message;
    EXPECT_LT((fit.center_xy - center).norm(), kCentreToleranceM);
    EXPECT_TRUE(fit.filled_footprint);
  }
}

TEST(FitBoxTest, RecoversThePoseFromTheOutlineWithOutliers) {
  check_box_fits(BoxCloud::kOutline, "box/outline", false);
}

TEST(FitBoxTest, RecoversThePoseFromTheTwoVisibleSidesWithOutliers) {
  check_box_fits(BoxCloud::kVisibleSides, "box/visible-sides", false);
}

TEST(FitBoxTest, RecoversThePoseFromAFilledFootprintWithOutliers) {
  check_box_fits(BoxCloud::kFilled, "box/filled", false);
}

TEST(FitBoxTest, RecoversASquareBoxUpToAQuarterTurn) {
  check_box_fits(BoxCloud::kOutline, "box/square-outline", true);
  check_box_fits(BoxCloud::kFilled, "box/square-filled", true);
}

TEST(FitBoxTest, DefaultParamsFitCloudsWithoutOutliers) {
  for (int t = 0; t < kTrials; ++t) {
    Rng rng = Rng::derive(kTestSeed, "box/clean", t);
    const BoxTruth box = random_box(rng);
    for (const bool filled : {false, true}) {
      const std::vector<Eigen::Vector2d> points =
          filled ? filled_box(box, rng) : box_outline(box, 1.0, rng);
      const PoseEstimate2D fit = fit_box(points, box.side_x_m, box.side_y_m, RansacParams{});
      SCOPED_TRACE("trial " + std::to_string(t) + (filled ? " filled" : " outline"));
      ASSERT_TRUE(fit.ok) << fit.message;
      EXPECT_LT((fit.center_xy - box.center).norm(), kCentreToleranceM);
      EXPECT_LT(yaw_error(fit.yaw_rad, box.yaw_rad, kPi), kYawToleranceRad);
      EXPECT_EQ(fit.filled_footprint, filled);
    }
  }
}

TEST(FitShapeTest, IsDeterministicForASeedAndDispatchesOnTheKind) {
  Rng rng = Rng::derive(kTestSeed, "determinism", 0);
  const Eigen::Vector2d center(0.4, 0.55);
  std::vector<Eigen::Vector2d> arc = visible_half_circle(center, 0.04, 1.0, rng);
  add_outliers(arc, center, 0.08, rng);
  const BoxTruth box{Eigen::Vector2d(0.6, 0.3), 0.8, 0.12, 0.07};
  std::vector<Eigen::Vector2d> outline = box_outline(box, 1.0, rng);
  add_outliers(outline, box.center, 0.14, rng);
  const RansacParams params = trial_params(7, kEncloseWithOutliers);

  const auto expect_same = [](const PoseEstimate2D& a, const PoseEstimate2D& b) {
    EXPECT_EQ(a.ok, b.ok);
    EXPECT_EQ(a.message, b.message);
    EXPECT_EQ(a.center_xy, b.center_xy);
    EXPECT_EQ(a.yaw_rad, b.yaw_rad);
    EXPECT_EQ(a.median_residual_m, b.median_residual_m);
    EXPECT_EQ(a.inliers, b.inliers);
    EXPECT_EQ(a.filled_footprint, b.filled_footprint);
  };
  expect_same(fit_cylinder(arc, 0.04, params), fit_cylinder(arc, 0.04, params));
  expect_same(fit_box(outline, 0.12, 0.07, params), fit_box(outline, 0.12, 0.07, params));
  expect_same(fit_shape(arc, KnownShape::cylinder(0.04, 0.1), params),
              fit_cylinder(arc, 0.04, params));
  expect_same(fit_shape(outline, KnownShape::box(0.12, 0.07, 0.2), params),
              fit_box(outline, 0.12, 0.07, params));
}

TEST(FitShapeTest, FewerThanTwoPointsOrNoCandidateIsNoFit) {
  const RansacParams params;
  for (const std::vector<Eigen::Vector2d>& points :
       {std::vector<Eigen::Vector2d>{}, std::vector<Eigen::Vector2d>{{0.3, 0.4}}}) {
    const PoseEstimate2D cylinder = fit_cylinder(points, 0.04, params);
    EXPECT_FALSE(cylinder.ok);
    EXPECT_NE(cylinder.message.find("fewer than 2 points"), std::string::npos) << cylinder.message;
    const PoseEstimate2D box = fit_box(points, 0.1, 0.05, params);
    EXPECT_FALSE(box.ok);
    EXPECT_NE(box.message.find("fewer than 2 points"), std::string::npos) << box.message;
  }
  // Two points farther apart than a diameter: no circle of the radius passes through both.
  EXPECT_FALSE(fit_cylinder({{0.1, 0.1}, {0.9, 0.9}}, 0.04, params).ok);
  // Coincident points give no direction.
  EXPECT_FALSE(fit_box({{0.3, 0.3}, {0.3, 0.3}, {0.3, 0.3}}, 0.1, 0.05, params).ok);
  EXPECT_FALSE(fit_cylinder({{0.3, 0.3}, {0.3, 0.3}}, 0.04, params).ok);
  // Two distinct points are enough for a (poorly determined) fit.
  EXPECT_TRUE(fit_box({{0.3, 0.3}, {0.35, 0.3}}, 0.1, 0.05, params).ok);
  EXPECT_TRUE(fit_cylinder({{0.3, 0.3}, {0.35, 0.3}}, 0.04, params).ok);
}

TEST(FitShapeTest, BadArgumentsThrow) {
  const std::vector<Eigen::Vector2d> points{{0.3, 0.3}, {0.33, 0.31}, {0.31, 0.34}};
  const RansacParams ok;
  EXPECT_THROW(fit_cylinder(points, 0.0, ok), std::invalid_argument);
  EXPECT_THROW(fit_cylinder(points, kNaN, ok), std::invalid_argument);
  EXPECT_THROW(fit_box(points, 0.1, -0.05, ok), std::invalid_argument);
  EXPECT_THROW(fit_box(points, kNaN, 0.05, ok), std::invalid_argument);
  EXPECT_THROW(fit_cylinder({{0.3, kNaN}, {0.3, 0.3}}, 0.04, ok), std::invalid_argument);
  EXPECT_THROW(fit_box({{0.3, 0.3}, {0.3, std::numeric_limits<double>::infinity()}}, 0.1, 0.05, ok),
               std::invalid_argument);
  KnownShape bad_kind;
  bad_kind.kind = static_cast<KnownShape::Kind>(7);
  EXPECT_THROW(fit_shape(points, bad_kind, ok), std::invalid_argument);

  const auto throws = [&](auto edit) {
    RansacParams p;
    edit(p);
    EXPECT_THROW(fit_cylinder(points, 0.04, p), std::invalid_argument);
    EXPECT_THROW(fit_box(points, 0.1, 0.05, p), std::invalid_argument);
  };
  throws([](RansacParams& p) { p.iterations = 0; });
  throws([](RansacParams& p) { p.refine_iterations = -1; });
  throws([](RansacParams& p) { p.box_enclose_fraction = 0.0; });
  throws([](RansacParams& p) { p.box_enclose_fraction = 1.5; });
  throws([](RansacParams& p) { p.box_enclose_fraction = kNaN; });
  throws([](RansacParams& p) { p.distance_map_cell_m = 0.0; });
  throws([](RansacParams& p) { p.inlier_distance_m = -0.001; });
  throws([](RansacParams& p) { p.filled_interior_fraction = 1.5; });
  // The message names the function, the field and the value.
  RansacParams p;
  p.iterations = -3;
  try {
    fit_box(points, 0.1, 0.05, p);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fit_box"), std::string::npos) << what;
    EXPECT_NE(what.find("params.iterations"), std::string::npos) << what;
    EXPECT_NE(what.find("-3"), std::string::npos) << what;
  }
}

TEST(SignedDistanceTest, IsTheAnalyticDistanceToTheOutline) {
  const KnownShape circle = KnownShape::cylinder(0.05, 0.1);
  const Eigen::Vector2d c(0.3, 0.4);
  EXPECT_NEAR(signed_distance(circle, c, 0.0, c), -0.05, kDistanceToleranceM);
  EXPECT_NEAR(signed_distance(circle, c, 1.0, c + Eigen::Vector2d(0.03, 0.04)), 0.0,
              kDistanceToleranceM);
  EXPECT_NEAR(signed_distance(circle, c, 0.0, c + Eigen::Vector2d(0.0, -0.08)), 0.03,
              kDistanceToleranceM);

  const KnownShape box = KnownShape::box(0.12, 0.06, 0.1);
  const double yaw = 0.7;
  const auto at = [&](double qx, double qy) {
    return signed_distance(box, c, yaw, c + rotate(Eigen::Vector2d(qx, qy), yaw));
  };
  EXPECT_NEAR(at(0.0, 0.0), -0.03, kDistanceToleranceM);     // nearest: the long sides
  EXPECT_NEAR(at(0.05, 0.0), -0.01, kDistanceToleranceM);    // nearest: a short side
  EXPECT_NEAR(at(0.06, 0.01), 0.0, kDistanceToleranceM);     // on a short side
  EXPECT_NEAR(at(0.0, -0.05), 0.02, kDistanceToleranceM);    // beside a long side
  EXPECT_NEAR(at(0.09, 0.07), 0.05, kDistanceToleranceM);    // off a corner: hypot(3, 4)
  EXPECT_NEAR(at(-0.09, -0.07), 0.05, kDistanceToleranceM);  // the opposite corner
  EXPECT_NEAR(signed_distance(box, c, yaw + kPi, c + rotate(Eigen::Vector2d(0.09, 0.07), yaw)),
              0.05, kDistanceToleranceM);  // a half turn changes nothing
}

TEST(FootprintProbabilityTest, BoxIsTheSeparableBlurOfItsFootprint) {
  const KnownShape box = KnownShape::box(0.12, 0.08, 0.1);
  const Eigen::Vector2d c(0.4, 0.3);
  const double yaw = 0.3;
  const FootprintParams blur{0.005, 0.003};
  const double hx = 0.06, hy = 0.04;
  const auto p = [&](double qx, double qy) {
    return footprint_probability(box, c, yaw, blur, c + rotate(Eigen::Vector2d(qx, qy), yaw));
  };
  EXPECT_NEAR(p(0.0, 0.0), 1.0, kProbabilityTolerance);   // deep inside
  EXPECT_NEAR(p(0.3, 0.1), 0.0, kProbabilityTolerance);   // far outside
  EXPECT_NEAR(p(0.0, -0.2), 0.0, kProbabilityTolerance);  // far outside
  // On the outline: one factor is Phi(0) = 1/2 by the symmetry of the CDF.
  EXPECT_NEAR(p(hx, 0.0), 0.5, kProbabilityTolerance);
  EXPECT_NEAR(p(-hx, 0.0), 0.5, kProbabilityTolerance);
  EXPECT_NEAR(p(0.0, hy), 0.5, kProbabilityTolerance);
  EXPECT_NEAR(p(0.0, -hy), 0.5, kProbabilityTolerance);
  EXPECT_NEAR(p(hx, hy), 0.25, kProbabilityTolerance);
  // The blur is oriented with the box: sigma_along across the x sides, sigma_across across the y
  // sides.
  EXPECT_NEAR(p(hx + 0.005, 0.0), normal_cdf(-1.0), kProbabilityTolerance);
  EXPECT_NEAR(p(0.0, hy + 0.003), normal_cdf(-1.0), kProbabilityTolerance);
  EXPECT_NEAR(p(0.0, hy - 0.003), normal_cdf(1.0), kProbabilityTolerance);
  // Anywhere: the product of the two interval probabilities.
  const double qx = 0.057, qy = -0.036;
  const double expected = (normal_cdf((hx - qx) / 0.005) - normal_cdf((-hx - qx) / 0.005)) *
                          (normal_cdf((hy + qy) / 0.003) - normal_cdf((-hy + qy) / 0.003));
  EXPECT_NEAR(p(qx, qy), expected, kProbabilityTolerance);
  EXPECT_NEAR(
      footprint_probability(box, c, yaw + kPi, blur, c + rotate(Eigen::Vector2d(qx, qy), yaw)),
      expected, kProbabilityTolerance);
}

TEST(FootprintProbabilityTest, CylinderIsTheRadialNormalCdf) {
  const KnownShape cylinder = KnownShape::cylinder(0.04, 0.1);
  const Eigen::Vector2d c(0.5, 0.5);
  const FootprintParams blur{0.005, 0.003};
  const double s = std::sqrt(0.5 * (0.005 * 0.005 + 0.003 * 0.003));
  const auto p = [&](double rho, double angle) {
    return footprint_probability(cylinder, c, 0.0, blur,
                                 c + rho * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  };
  EXPECT_NEAR(p(0.0, 0.0), 1.0, kProbabilityTolerance);
  EXPECT_NEAR(p(0.2, 1.0), 0.0, kProbabilityTolerance);
  for (const double angle : {0.0, 0.7, 2.0, 4.0}) {
    EXPECT_NEAR(p(0.04, angle), 0.5, kProbabilityTolerance);
    EXPECT_NEAR(p(0.04 + s, angle), normal_cdf(-1.0), kProbabilityTolerance);
    EXPECT_NEAR(p(0.04 - 2.0 * s, angle), normal_cdf(2.0), kProbabilityTolerance);
  }
}

TEST(FootprintProbabilityTest, BadArgumentsThrow) {
  const KnownShape box = KnownShape::box(0.1, 0.05, 0.1);
  const Eigen::Vector2d c(0.5, 0.5);
  EXPECT_THROW(footprint_probability(box, c, 0.0, FootprintParams{0.0, 0.005}, c),
               std::invalid_argument);
  EXPECT_THROW(footprint_probability(box, c, 0.0, FootprintParams{0.005, kNaN}, c),
               std::invalid_argument);
  EXPECT_THROW(footprint_probability(box, c, kNaN, FootprintParams{}, c), std::invalid_argument);
  EXPECT_THROW(footprint_probability(box, Eigen::Vector2d(kNaN, 0.0), 0.0, FootprintParams{}, c),
               std::invalid_argument);
  EXPECT_THROW(footprint_probability(KnownShape::cylinder(-0.1, 0.1), c, 0.0, FootprintParams{}, c),
               std::invalid_argument);
}

TEST(RecognitionVarianceTest, IsTheThesisFormulaWithAFloor) {
  const double sigma2 = 0.05;
  const double floor = kDefaultMinRecognitionVarianceM2;
  for (const double p : {0.5, 0.6, 0.9, 0.99}) {
    const double formula = std::sqrt(p * (1.0 - p)) * sigma2 * sigma2;
    ASSERT_GT(formula, floor);
    EXPECT_DOUBLE_EQ(recognition_variance(p, sigma2), formula);
  }
  // R2 -> 0 as p -> 1: the floor takes over.
  EXPECT_EQ(recognition_variance(1.0, sigma2), floor);
  EXPECT_EQ(recognition_variance(1.0 - 1e-12, sigma2), floor);
  EXPECT_EQ(recognition_variance(0.0, sigma2), floor);
  // A custom floor: the formula, sqrt(0.09) * (1e-4 m)^2 = 3e-9, is below it. (This line had
  // sigma2 = 1 mm, whose formula, 3e-7, is above the floor: the expectation contradicted eq. 4.33.)
  EXPECT_EQ(recognition_variance(0.9, 0.0001, 1e-7), 1e-7);
  EXPECT_THROW(recognition_variance(-0.1, sigma2), std::invalid_argument);
  EXPECT_THROW(recognition_variance(1.1, sigma2), std::invalid_argument);
  EXPECT_THROW(recognition_variance(kNaN, sigma2), std::invalid_argument);
  EXPECT_THROW(recognition_variance(0.7, 0.0), std::invalid_argument);
  EXPECT_THROW(recognition_variance(0.7, sigma2, 0.0), std::invalid_argument);
}

PoseEstimate2D ok_pose(const Eigen::Vector2d& center, double yaw) {
  PoseEstimate2D pose;
  pose.ok = true;
  pose.center_xy = center;
  pose.yaw_rad = yaw;
  return pose;
}

/// Checks a recognition measurement cell by cell against footprint_probability and the variance
/// formula: measured cells have p > 0.5 (so lie inside the footprint), every cell deeper than
/// kDeepInteriorSigmas inside is measured, and both the floor and the formula occur.
void check_measurement(const KnownShape& shape, const PoseEstimate2D& pose,
                       const HeightGridSpec& spec, const FootprintParams& blur, double sigma2) {
  const RecognitionMeasurement m = recognition_heights(pose, shape, spec, blur, sigma2);
  ASSERT_FALSE(m.cells.empty());
  ASSERT_EQ(m.height_m.size(), m.cells.size());
  ASSERT_EQ(m.variance_m2.size(), m.cells.size());
  ASSERT_EQ(m.probability.size(), m.cells.size());
  const double dx = spec.size_x_m / spec.cols, dy = spec.size_y_m / spec.rows;
  const auto centre = [&](std::size_t cell) {
    return Eigen::Vector2d((cell % spec.cols + 0.5) * dx, (cell / spec.cols + 0.5) * dy);
  };
  int at_floor = 0, above_floor = 0;
  for (std::size_t i = 0; i < m.cells.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(m.cells[i - 1], m.cells[i]);
    }
    ASSERT_LT(m.cells[i], static_cast<std::size_t>(spec.cols) * spec.rows);
    const Eigen::Vector2d x = centre(m.cells[i]);
    const double p = m.probability[i];
    EXPECT_EQ(m.height_m[i], shape.height_m);
    EXPECT_GT(p, 0.5);
    EXPECT_DOUBLE_EQ(p, footprint_probability(shape, pose.center_xy, pose.yaw_rad, blur, x));
    EXPECT_LT(signed_distance(shape, pose.center_xy, pose.yaw_rad, x), 0.0);
    const double formula = std::sqrt(p * (1.0 - p)) * sigma2 * sigma2;
    EXPECT_DOUBLE_EQ(m.variance_m2[i], std::max(formula, kDefaultMinRecognitionVarianceM2));
    if (formula <= kDefaultMinRecognitionVarianceM2) {
      ++at_floor;
    } else {
      ++above_floor;
    }
  }
  EXPECT_GT(at_floor, 0);
  EXPECT_GT(above_floor, 0);
  const std::set<std::size_t> measured(m.cells.begin(), m.cells.end());
  const double deep = kDeepInteriorSigmas * std::max(blur.sigma_along_m, blur.sigma_across_m);
  for (std::size_t cell = 0; cell < static_cast<std::size_t>(spec.cols) * spec.rows; ++cell) {
    if (signed_distance(shape, pose.center_xy, pose.yaw_rad, centre(cell)) < -deep) {
      EXPECT_EQ(measured.count(cell), 1u) << "deep interior cell " << cell << " not measured";
    }
  }
}

TEST(RecognitionHeightsTest, InteriorCellsGetTheKnownHeightWithTheFlooredVariance) {
  const HeightGridSpec spec;  // 250 x 250 cells over 1 m x 1 m
  const FootprintParams blur;
  // sigma2 = 5 cm: the formula exceeds the floor (2 mm)^2 for p below 1 - 2.6e-6.
  const double sigma2 = 0.05;
  check_measurement(KnownShape::box(0.12, 0.08, 0.15), ok_pose({0.5, 0.45}, 0.4), spec, blur,
                    sigma2);
  check_measurement(KnownShape::cylinder(0.045, 0.2), ok_pose({0.3, 0.7}, 0.0), spec, blur, sigma2);
  // A coarser grid and an anisotropic blur.
  check_measurement(KnownShape::box(0.2, 0.05, 0.1), ok_pose({0.62, 0.21}, 2.5),
                    HeightGridSpec{100, 80, 1.0, 0.8}, FootprintParams{0.004, 0.002}, sigma2);
}

TEST(RecognitionHeightsTest, TheFootprintIsClippedToTheGrid) {
  const HeightGridSpec spec{50, 40, 0.5, 0.4};
  const KnownShape box = KnownShape::box(0.1, 0.06, 0.12);
  const RecognitionMeasurement corner =
      recognition_heights(ok_pose({0.01, 0.02}, 0.3), box, spec, FootprintParams{}, 0.05);
  ASSERT_FALSE(corner.cells.empty());
  EXPECT_EQ(corner.cells.front(), 0u);  // the cell at the grid's origin
  for (const std::size_t cell : corner.cells) EXPECT_LT(cell, 50u * 40u);
  const RecognitionMeasurement away =
      recognition_heights(ok_pose({3.0, -2.0}, 0.3), box, spec, FootprintParams{}, 0.05);
  EXPECT_TRUE(away.cells.empty());
  EXPECT_TRUE(away.probability.empty());
}

TEST(RecognitionHeightsTest, BadArgumentsThrow) {
  const HeightGridSpec spec;
  const KnownShape box = KnownShape::box(0.1, 0.06, 0.12);
  const PoseEstimate2D pose = ok_pose({0.5, 0.5}, 0.0);
  const FootprintParams blur;
  PoseEstimate2D failed = pose;
  failed.ok = false;
  EXPECT_THROW(recognition_heights(failed, box, spec, blur, 0.05), std::invalid_argument);
  EXPECT_THROW(recognition_heights(ok_pose({kNaN, 0.5}, 0.0), box, spec, blur, 0.05),
               std::invalid_argument);
  EXPECT_THROW(recognition_heights(ok_pose({0.5, 0.5}, kNaN), box, spec, blur, 0.05),
               std::invalid_argument);
  EXPECT_THROW(recognition_heights(pose, KnownShape::box(0.1, 0.06, 0.0), spec, blur, 0.05),
               std::invalid_argument);
  EXPECT_THROW(recognition_heights(pose, KnownShape::box(0.1, 0.0, 0.1), spec, blur, 0.05),
               std::invalid_argument);
  EXPECT_THROW(recognition_heights(pose, box, HeightGridSpec{0, 10, 1.0, 1.0}, blur, 0.05),
               std::invalid_argument);
  EXPECT_THROW(recognition_heights(pose, box, HeightGridSpec{10, 10, 1.0, -1.0}, blur, 0.05),
               std::invalid_argument);
  EXPECT_THROW(recognition_heights(pose, box, spec, FootprintParams{0.005, 0.0}, 0.05),
               std::invalid_argument);
  EXPECT_THROW(recognition_heights(pose, box, spec, blur, 0.0), std::invalid_argument);
  EXPECT_THROW(recognition_heights(pose, box, spec, blur, 0.05, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::maps
