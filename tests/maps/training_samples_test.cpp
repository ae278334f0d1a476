#include "tabletop/maps/training_samples.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

#include "tabletop/core/rng.hpp"

namespace tabletop::maps {
namespace {

constexpr int kTrials = 4000;
// Frequencies are checked to 5 binomial standard errors sqrt(p (1 - p) / trials): a correct
// sampler fails with probability ~6e-7, and the seeds are fixed.
constexpr double kSigmas = 5.0;

TEST(SampleWithoutReplacementTest, NeverRepeatsAndNeverDrawsZeroWeight) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> weights{0.5, 0.0, 2.0, 1.0, 0.0, 3.0, -1.0, 0.1, nan, 0.7, 1.5, 0.0};
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng rng = Rng::derive(seed, "sample_test", 0);
    const std::size_t count = 1 + seed % 7;
    for (bool weighted : {true, false}) {
      const std::vector<std::size_t> drawn =
          sample_without_replacement(weights, count, rng, weighted);
      EXPECT_EQ(drawn.size(), count);
      const std::set<std::size_t> distinct(drawn.begin(), drawn.end());
      EXPECT_EQ(distinct.size(), drawn.size()) << "seed " << seed;
      for (std::size_t i : drawn) {
        ASSERT_LT(i, weights.size());
        EXPECT_GT(weights[i], 0.0) << "drew index " << i << ", seed " << seed;
      }
    }
  }
}

TEST(SampleWithoutReplacementTest, TakesEveryCandidateWhenFewerThanRequested) {
  Rng rng(3);
  const std::vector<double> weights{1.0, 0.0, 2.0, 3.0};
  const std::vector<std::size_t> drawn = sample_without_replacement(weights, 10, rng);
  EXPECT_EQ(std::set<std::size_t>(drawn.begin(), drawn.end()), (std::set<std::size_t>{0, 2, 3}));
  EXPECT_EQ(drawn.size(), 3u);
  EXPECT_TRUE(sample_without_replacement({}, 5, rng).empty());
  EXPECT_TRUE(sample_without_replacement({1.0, 2.0}, 0, rng).empty());
}

TEST(SampleWithoutReplacementTest, IsDeterministicForASeed) {
  std::vector<double> weights(50);
  for (std::size_t i = 0; i < weights.size(); ++i) weights[i] = 1.0 + static_cast<double>(i % 5);
  Rng a(8), b(8);
  EXPECT_EQ(sample_without_replacement(weights, 20, a), sample_without_replacement(weights, 20, b));
}

// One item of weight 9 against nine of weight 1, one draw: P(heavy) = 9 / 18 when weighted and
// 1 / 10 when uniform.
double heavy_frequency(bool weighted) {
  std::vector<double> weights(10, 1.0);
  weights[0] = 9.0;
  int heavy = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    Rng rng = Rng::derive(2024, "heavy_item", static_cast<std::uint64_t>(trial));
    const std::vector<std::size_t> drawn = sample_without_replacement(weights, 1, rng, weighted);
    if (drawn.size() == 1 && drawn[0] == 0) ++heavy;
  }
  return static_cast<double>(heavy) / kTrials;
}

TEST(SampleWithoutReplacementTest, InclusionFrequencyFollowsTheWeights) {
  const double p = 0.5;
  EXPECT_NEAR(heavy_frequency(true), p, kSigmas * std::sqrt(p * (1 - p) / kTrials));
}

TEST(SampleWithoutReplacementTest, UnweightedDrawIsUniform) {
  const double p = 0.1;
  EXPECT_NEAR(heavy_frequency(false), p, kSigmas * std::sqrt(p * (1 - p) / kTrials));
}

TEST(SelectTrainingCellsTest, SplitsOccupiedAndFreeAndCapsCounts) {
  // Occupied (p > 0.5): 0, 3, 5. Free with evidence: 1, 4, 6. Index 2 (p = 0.5) has no
  // confidence and is never drawn.
  const std::vector<double> probability{0.9, 0.2, 0.5, 0.7, 0.1, 0.6, 0.45};
  const std::set<std::size_t> occupied{0, 3, 5}, free{1, 4, 6};
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    for (bool weighted : {true, false}) {
      Rng rng(seed);
      const TrainingSelection s = select_training_cells(probability, 2, 10, rng, weighted);
      ASSERT_EQ(s.occupied.size(), 2u);
      EXPECT_NE(s.occupied[0], s.occupied[1]);
      for (std::size_t i : s.occupied) EXPECT_TRUE(occupied.count(i)) << i;
      EXPECT_EQ(std::set<std::size_t>(s.free.begin(), s.free.end()), free);
      EXPECT_EQ(s.free.size(), 3u);
    }
  }
  Rng rng(1);
  const TrainingSelection none = select_training_cells(probability, 0, 0, rng);
  EXPECT_TRUE(none.occupied.empty());
  EXPECT_TRUE(none.free.empty());
}

TEST(SelectTrainingCellsTest, ConfidentCellsAreDrawnMoreOften) {
  // Free cells of confidence 0.4 (p = 0.1) and 0.05 (p = 0.45), one draw: P = 0.4 / 0.45.
  const std::vector<double> probability{0.1, 0.45};
  int confident = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    Rng rng = Rng::derive(7, "confidence", static_cast<std::uint64_t>(trial));
    const TrainingSelection s = select_training_cells(probability, 0, 1, rng);
    ASSERT_EQ(s.free.size(), 1u);
    if (s.free[0] == 0) ++confident;
  }
  const double p = 0.4 / 0.45;
  EXPECT_NEAR(static_cast<double>(confident) / kTrials, p,
              kSigmas * std::sqrt(p * (1 - p) / kTrials));
}

}  // namespace
}  // namespace tabletop::maps
