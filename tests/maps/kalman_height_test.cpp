#include "tabletop/maps/kalman_height.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace tabletop::maps {
namespace {

// Sequential updates of a handful of doubles against the batch formula: rounding of a few
// operations per step, far below this.
constexpr double kRelativeTolerance = 1e-12;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Posterior {
  double mean = 0.0;
  double variance = 0.0;
};

// Batch posterior of independent Gaussian measurements under a flat prior:
// mean = sum(z_i / R_i) / sum(1 / R_i), variance = 1 / sum(1 / R_i).
Posterior closed_form(const std::vector<double>& z, const std::vector<double>& r, std::size_t n) {
  double info = 0.0, weighted = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    info += 1.0 / r[i];
    weighted += z[i] / r[i];
  }
  return {weighted / info, 1.0 / info};
}

TEST(HeightFusionTest, StartsUnknown) {
  const HeightFusion fusion(3, 2);
  EXPECT_EQ(fusion.cols(), 3);
  EXPECT_EQ(fusion.rows(), 2);
  ASSERT_EQ(fusion.size(), 6u);
  EXPECT_EQ(fusion.known_mask(), std::vector<std::uint8_t>(6, 0));
  for (std::size_t i = 0; i < fusion.size(); ++i) {
    EXPECT_FALSE(fusion.known(i));
    EXPECT_THROW(fusion.mean(i), std::logic_error);
    EXPECT_THROW(fusion.variance(i), std::logic_error);
  }
  EXPECT_THROW(HeightFusion(0, 2), std::invalid_argument);
  EXPECT_THROW(HeightFusion(3, -1), std::invalid_argument);
}

TEST(HeightFusionTest, FirstMeasurementInitialisesTheCell) {
  HeightFusion fusion(2, 2);
  fusion.update(3, 0.12, 2.5e-5);
  EXPECT_TRUE(fusion.known(3));
  EXPECT_EQ(fusion.mean(3), 0.12);
  EXPECT_EQ(fusion.variance(3), 2.5e-5);
}

TEST(HeightFusionTest, SequentialUpdatesMatchTheClosedFormPosterior) {
  const std::vector<double> z = {0.11, 0.095, 0.102, 0.13, 0.1, 0.0985};
  const std::vector<double> r = {1e-4, 4e-5, 2.5e-4, 1e-3, 6e-6, 3e-5};
  HeightFusion fusion(3, 2);
  for (std::size_t n = 1; n <= z.size(); ++n) {
    fusion.update(4, z[n - 1], r[n - 1]);
    const Posterior expected = closed_form(z, r, n);
    EXPECT_NEAR(fusion.mean(4), expected.mean, kRelativeTolerance * std::fabs(expected.mean))
        << n << " measurements";
    EXPECT_NEAR(fusion.variance(4), expected.variance, kRelativeTolerance * expected.variance)
        << n << " measurements";
  }
}

TEST(HeightFusionTest, PreciseMeasurementAfterAVagueOneStaysAccurate) {
  // P >> R: 1 - K would cancel; the variance must still be the closed form's.
  const std::vector<double> z = {0.3, 0.1};
  const std::vector<double> r = {1.0, 1e-10};
  HeightFusion fusion(1, 1);
  fusion.update(0, z[0], r[0]);
  fusion.update(0, z[1], r[1]);
  const Posterior expected = closed_form(z, r, 2);
  EXPECT_NEAR(fusion.mean(0), expected.mean, kRelativeTolerance * expected.mean);
  EXPECT_NEAR(fusion.variance(0), expected.variance, kRelativeTolerance * expected.variance);
}

TEST(HeightFusionTest, KnownMaskMarksTheMeasuredCells) {
  HeightFusion fusion(3, 2);
  fusion.update(1, 0.05, 1e-4);
  fusion.update(4, 0.0, 1e-4);
  fusion.update(4, 0.002, 2e-4);
  EXPECT_EQ(fusion.known_mask(), (std::vector<std::uint8_t>{0, 1, 0, 0, 1, 0}));
  EXPECT_TRUE(fusion.known(1));
  EXPECT_FALSE(fusion.known(0));
  EXPECT_THROW(fusion.mean(0), std::logic_error);
}

TEST(HeightFusionTest, BadMeasurementThrowsAndLeavesTheCellUnchanged) {
  HeightFusion fusion(2, 1);
  fusion.update(0, 0.07, 3e-5);
  fusion.update(0, 0.08, 5e-5);
  const double mean = fusion.mean(0);
  const double variance = fusion.variance(0);
  const struct {
    double z_m, variance_m2;
  } bad[] = {{kNaN, 1e-4}, {0.1, kNaN}, {kInf, 1e-4}, {0.1, 0.0}, {0.1, -1e-4}, {0.1, kInf}};
  for (const auto& m : bad) {
    EXPECT_THROW(fusion.update(0, m.z_m, m.variance_m2), std::invalid_argument)
        << m.z_m << " " << m.variance_m2;
    EXPECT_EQ(fusion.mean(0), mean);
    EXPECT_EQ(fusion.variance(0), variance);
    // An unknown cell stays unknown.
    EXPECT_THROW(fusion.update(1, m.z_m, m.variance_m2), std::invalid_argument);
    EXPECT_FALSE(fusion.known(1));
  }
  try {
    fusion.update(0, kNaN, 1e-4);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("HeightFusion::update"), std::string::npos) << what;
    EXPECT_NE(what.find("z_m"), std::string::npos) << what;
    EXPECT_NE(what.find("nan"), std::string::npos) << what;
  }
}

TEST(HeightFusionTest, CellOutOfRangeThrows) {
  HeightFusion fusion(2, 2);
  EXPECT_THROW(fusion.update(4, 0.1, 1e-4), std::invalid_argument);
  EXPECT_THROW(fusion.known(4), std::invalid_argument);
  EXPECT_THROW(fusion.mean(17), std::invalid_argument);
  EXPECT_THROW(fusion.variance(4), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::maps
