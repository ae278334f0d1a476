#include "tabletop/core/regression_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "tabletop/core/rng.hpp"

namespace tabletop {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Hand cases are sums of a few terms of order 1: exact to a few ulps.
constexpr double kHandTolerance = 1e-14;

std::vector<double> random_values(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> v(static_cast<std::size_t>(n));
  for (double& x : v) x = rng.normal(3.0, 2.0);
  return v;
}

TEST(Smse, IsZeroForTheTruthAndOneForTheTargetMean) {
  const std::vector<double> y = random_values(50, 1);
  EXPECT_EQ(smse(y, y), 0.0);
  // Population-variance convention: the mean predictor's MSE is exactly var(y).
  const double m = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
  EXPECT_DOUBLE_EQ(smse(y, std::vector<double>(y.size(), m)), 1.0);
}

TEST(Smse, HandCase) {
  // y = 1, 2, 3, 4: mean 2.5, population variance 1.25; errors 0, 0, 0, 1: MSE 0.25.
  EXPECT_NEAR(smse({1, 2, 3, 4}, {1, 2, 3, 5}), 0.2, kHandTolerance);
  // Masked to the first three (variance 2/3, MSE 1/3 with errors 1, 0, 0).
  EXPECT_NEAR(smse({1, 2, 3, 4}, {2, 2, 3, 9}, {1, 1, 1, 0}), 0.5, kHandTolerance);
  // NaN entries are skipped in both the MSE and the variance: the same as the mask above.
  EXPECT_NEAR(smse({1, 2, 3, 4}, {2, 2, 3, kNaN}), 0.5, kHandTolerance);
  EXPECT_NEAR(smse({1, 2, 3, kNaN}, {2, 2, 3, 9}), 0.5, kHandTolerance);
}

TEST(Smse, UndefinedCasesAreNaN) {
  EXPECT_TRUE(std::isnan(smse({}, {})));
  EXPECT_TRUE(std::isnan(smse({1, 2}, {1, 2}, {0, 0})));
  EXPECT_TRUE(std::isnan(smse({kNaN, 2}, {1, kNaN})));
  EXPECT_TRUE(std::isnan(smse({2, 2, 2}, {1, 2, 3})));  // constant targets: variance 0
  EXPECT_THROW(smse({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(smse({1, 2}, {1, 2}, {1}), std::invalid_argument);
}

TEST(Msll, IsZeroForTheTrivialModel) {
  const std::vector<double> y = random_values(40, 2);
  const double m = 2.7, v = 3.1;
  EXPECT_EQ(msll(y, std::vector<double>(y.size(), m), std::vector<double>(y.size(), v), m, v), 0.0);
}

TEST(Msll, HandCases) {
  // Exact means with unit variance against the trivial N(1, 1): each target is 1 away from the
  // trivial mean, so each term is -0.5 (the log 2 pi parts cancel).
  EXPECT_NEAR(msll({0, 2}, {0, 2}, {1, 1}, 1.0, 1.0), -0.5, kHandTolerance);
  // One target, predicted N(0, 4), trivial N(0, 1), y = 2:
  // [0.5 log 4 + 4 / 8] - [0 + 4 / 2] = log 2 - 1.5.
  EXPECT_NEAR(msll({2}, {0}, {4}, 0.0, 1.0), std::log(2.0) - 1.5, kHandTolerance);
  // Mask and NaN both drop the second entry.
  EXPECT_NEAR(msll({0, 5}, {0, 0}, {1, 1}, 1.0, 1.0, {1, 0}), -0.5, kHandTolerance);
  EXPECT_NEAR(msll({0, 5}, {0, kNaN}, {1, 1}, 1.0, 1.0), -0.5, kHandTolerance);
  EXPECT_NEAR(msll({0, 5}, {0, 0}, {1, kNaN}, 1.0, 1.0), -0.5, kHandTolerance);
}

TEST(Msll, UndefinedCasesAndBadArguments) {
  EXPECT_TRUE(std::isnan(msll({}, {}, {}, 0.0, 1.0)));
  EXPECT_TRUE(std::isnan(msll({1}, {1}, {1}, 0.0, 1.0, {0})));
  EXPECT_THROW(msll({1}, {1}, {0.0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(msll({1}, {1}, {-1.0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(msll({1}, {1}, {1}, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(msll({1}, {1}, {1}, kNaN, 1.0), std::invalid_argument);
  EXPECT_THROW(msll({1, 2}, {1}, {1, 1}, 0.0, 1.0), std::invalid_argument);
  try {
    msll({1}, {1}, {-2.0}, 0.0, 1.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "msll: variance[0] must be > 0, got -2");
  }
}

TEST(MeanAndVariance, PopulationConventionWithMaskAndNaN) {
  const MeanVariance mv = mean_and_variance({1, 2, 3, 4, kNaN, 100}, {1, 1, 1, 1, 1, 0});
  EXPECT_EQ(mv.n, 4u);
  EXPECT_NEAR(mv.mean, 2.5, kHandTolerance);
  EXPECT_NEAR(mv.variance, 1.25, kHandTolerance);
  const MeanVariance empty = mean_and_variance({});
  EXPECT_EQ(empty.n, 0u);
  EXPECT_TRUE(std::isnan(empty.mean));
  EXPECT_TRUE(std::isnan(empty.variance));
}

}  // namespace
}  // namespace tabletop
