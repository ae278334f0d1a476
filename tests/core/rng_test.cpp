#include "tabletop/core/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tabletop {
namespace {

constexpr int kDraws = 100000;
// Moment checks accept 5 standard errors: a correct generator fails one with probability
// ~6e-7, and the seeds are fixed, so a pass is reproducible.
constexpr double kSigmas = 5.0;
// 0.99999 quantile of the chi-square distribution with 9 degrees of freedom (10 bins).
constexpr double kChiSquare9Quantile = 39.34;

std::vector<std::uint64_t> first_values(Rng rng, int count) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < count; ++i) out.push_back(rng.next_u64());
  return out;
}

TEST(RngTest, SameSeedGivesTheSameStream) {
  EXPECT_EQ(first_values(Rng(1), 1000), first_values(Rng(1), 1000));
  EXPECT_NE(first_values(Rng(1), 4), first_values(Rng(2), 4));
  Rng a(5), b(5);
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(a.uniform(), b.uniform());
    ASSERT_EQ(a.normal(), b.normal());
    ASSERT_EQ(a.uniform_index(17), b.uniform_index(17));
  }
}

TEST(RngTest, DeriveIsReproducibleAndSeparatesStreams) {
  const auto base = first_values(Rng::derive(1, "a", 0), 4);
  EXPECT_EQ(base, first_values(Rng::derive(1, "a", 0), 4));
  EXPECT_EQ(base, first_values(Rng::derive(1, "a", 0, 0), 4));
  EXPECT_NE(base, first_values(Rng::derive(1, "a", 1), 4));
  EXPECT_NE(base, first_values(Rng::derive(1, "b", 0), 4));
  EXPECT_NE(base, first_values(Rng::derive(1, "a", 0, 1), 4));
  EXPECT_NE(base, first_values(Rng::derive(2, "a", 0), 4));
  // Swapping the two indices is a different unit of work.
  EXPECT_NE(first_values(Rng::derive(1, "a", 2, 3), 4), first_values(Rng::derive(1, "a", 3, 2), 4));
}

TEST(RngTest, UniformIsInUnitIntervalWithMeanOneHalf) {
  Rng rng(11);
  double sum = 0, lo = 1, hi = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u, lo = std::min(lo, u), hi = std::max(hi, u);
  }
  // Var U(0, 1) = 1/12.
  const double se = std::sqrt(1.0 / 12.0 / kDraws);
  EXPECT_NEAR(sum / kDraws, 0.5, kSigmas * se);
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1.0 - 1e-3);
  for (int i = 0; i < 1000; ++i) {
    const double x = rng.uniform(-2.0, 3.0);
    ASSERT_GE(x, -2.0);
    ASSERT_LT(x, 3.0);
  }
}

TEST(RngTest, NormalHasZeroMeanAndUnitVariance) {
  Rng rng(12);
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double z = rng.normal();
    sum += z, sum_sq += z * z;
  }
  const double mean = sum / kDraws;
  const double var = sum_sq / kDraws - mean * mean;
  EXPECT_NEAR(mean, 0.0, kSigmas / std::sqrt(kDraws));
  // The variance of the sample variance of a standard normal is ~2 / n.
  EXPECT_NEAR(var, 1.0, kSigmas * std::sqrt(2.0 / kDraws));
}

TEST(RngTest, NormalWithMeanAndStddevIsShiftedAndScaled) {
  Rng rng(13);
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = rng.normal(3.0, 2.0);
    sum += x, sum_sq += x * x;
  }
  const double mean = sum / kDraws;
  const double var = sum_sq / kDraws - mean * mean;
  EXPECT_NEAR(mean, 3.0, kSigmas * 2.0 / std::sqrt(kDraws));
  EXPECT_NEAR(var, 4.0, kSigmas * 4.0 * std::sqrt(2.0 / kDraws));
}

TEST(RngTest, UniformIndexIsInRangeAndUniform) {
  Rng rng(14);
  constexpr int kBins = 10;
  std::vector<int> count(kBins, 0);
  for (int i = 0; i < kDraws; ++i) {
    const std::uint64_t k = rng.uniform_index(kBins);
    ASSERT_LT(k, static_cast<std::uint64_t>(kBins));
    ++count[k];
  }
  const double expected = static_cast<double>(kDraws) / kBins;
  double chi2 = 0;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, kChiSquare9Quantile);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(rng.uniform_index(1), 0u);
  // A range that is not a power of two, near 2^63: rejection keeps values below n.
  const std::uint64_t big = (std::uint64_t{1} << 63) + 12345;
  for (int i = 0; i < 1000; ++i) ASSERT_LT(rng.uniform_index(big), big);
}

TEST(RngTest, MixIsTheSplitMix64Finaliser) {
  // The first output of the reference SplitMix64 generator seeded with 0 (Steele et al. 2014).
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_NE(mix64(0), mix64(1));
}

}  // namespace
}  // namespace tabletop
