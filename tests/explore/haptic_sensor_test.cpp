// The tactile sensor: its layout, the learned noise profile converging to the generating one,
// the false-alarm rate of the contact test, contacts detected, and the map update by hand.
#include "tabletop/explore/haptic_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tabletop::explore {
namespace {

TEST(Tactile, TwoMatricesOf68And84Taxels) {
  const auto taxels = TactileLayout().taxels();
  std::size_t distal = 0;
  for (const auto& t : taxels) distal += t.matrix == 0;
  EXPECT_EQ(distal, 6u * 13u - 10u);
  EXPECT_EQ(taxels.size() - distal, 6u * 14u);
}

// The squared Frobenius error of the learned mean and covariance against the generating ones.
double profile_error(int readings, std::uint64_t seed) {
  HapticParams p;
  p.profile_readings = readings;
  Rng rng(seed);
  const HapticSensor s(p, rng);
  return (s.profile().mean() - s.true_mean()).squaredNorm() +
         (s.profile().covariance() - s.true_covariance()).squaredNorm();
}

TEST(Tactile, TheLearnedProfileConvergesToTheGeneratingOne) {
  // The estimates' squared error falls as 1/n: 16 times the readings, about 1/16 the error.
  // Averaged over seeds, a factor above 8 leaves room for sampling spread.
  double small = 0, large = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    small += profile_error(500, seed), large += profile_error(8000, seed);
  EXPECT_GT(small / large, 8.0);
  EXPECT_LT(small / large, 32.0);
}

TEST(Tactile, NoContactReadingsPassAtTheStatedFalseAlarmRate) {
  HapticParams p;
  p.false_alarm = 0.02;
  p.profile_readings = 1000;
  Rng rng(3);
  const HapticSensor s(p, rng);
  EXPECT_NEAR(s.phi(), 2.0537, 1e-4);  // the standard normal's 0.98 quantile
  const int n = 20000;
  int alarms = 0, detected = 0;
  for (int k = 0; k < n; ++k) alarms += s.measure(s.read(false, rng)).contact;
  for (int k = 0; k < 2000; ++k) detected += s.measure(s.read(true, rng)).contact;
  // Binomial(20000, 0.02): mean 400, std 19.8; +-4 std. (Hotelling's T^2 makes the threshold
  // exact for a profile learned from n readings of the same normal.)
  EXPECT_NEAR(alarms, 400, 80);
  EXPECT_GT(detected, 1990);  // an edge of 15-45 counts against 1.5 counts of noise
}

TEST(Tactile, MapUpdateByHand) {
  HapticParams p;
  Rng rng(5);
  const HapticSensor s(p, rng);
  // Contact with s = 2: log 0.9 - log exp(-2) = log 0.9 + 2; from p = 0.5,
  // p = 1 / (1 + exp(-2) / 0.9) = 0.869284.
  HapticMeasurement m{2.0, true, std::exp(-2.0)};
  EXPECT_NEAR(s.log_odds(m), std::log(0.9) + 2.0, 1e-12);
  EXPECT_NEAR(1 / (1 + std::exp(-s.log_odds(m))), 0.869284, 1e-6);
  // No contact with s = 0: log 0.1 - log 1 = -2.3026 (p = 0.0909).
  HapticMeasurement quiet{0.0, false, 1.0};
  EXPECT_NEAR(s.log_odds(quiet), std::log(0.1), 1e-12);
  // A quiet reading is measured as such, with p(z | empty) = exp(-s^2 / 2).
  const HapticMeasurement q = s.measure(s.read(false, rng));
  EXPECT_NEAR(q.p_empty, std::exp(-0.5 * q.distance * q.distance), 1e-15);
  EXPECT_GE(q.distance, 0.0);
}

TEST(Tactile, TooFewProfileReadingsAreRefused) {
  HapticParams p;
  p.profile_readings = 100;  // fewer than the 152 taxels
  Rng rng(1);
  EXPECT_THROW(HapticSensor(p, rng), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::explore
