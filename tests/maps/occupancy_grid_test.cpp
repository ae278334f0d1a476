#include "tabletop/maps/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace tabletop::maps {
namespace {

constexpr double kPi = std::numbers::pi;
// Log-odds sums and a logistic of a few terms: a few ulps.
constexpr double kProbabilityTolerance = 1e-12;
// Closed-form model values computed the same way up to operation order.
constexpr double kModelTolerance = 1e-14;

double deg(double degrees) { return degrees * kPi / 180.0; }

TEST(OccupancyGridTest, StartsAtThePriorAndUnobserved) {
  const OccupancyGrid grid(4, 3);
  EXPECT_EQ(grid.cols, 4);
  EXPECT_EQ(grid.rows, 3);
  ASSERT_EQ(grid.size(), 12u);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_FALSE(grid.observed(i));
    EXPECT_EQ(grid.probability(i), 0.5);
  }
  EXPECT_THROW(OccupancyGrid(0, 3), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(3, -1), std::invalid_argument);
}

TEST(OccupancyGridTest, TwoUpdatesGiveTheBayesPosterior) {
  // With prior 0.5, independent evidence p1, p2 gives p1 p2 / (p1 p2 + (1 - p1)(1 - p2)).
  const double cases[][2] = {{0.7, 0.8}, {0.9, 0.35}, {0.2, 0.3}, {0.99, 0.01}};
  for (const auto& c : cases) {
    const double p1 = c[0], p2 = c[1];
    OccupancyGrid grid(2, 1);
    grid.update(1, p1);
    grid.update(1, p2);
    const double expected = p1 * p2 / (p1 * p2 + (1 - p1) * (1 - p2));
    EXPECT_NEAR(grid.probability(1), expected, kProbabilityTolerance) << p1 << " " << p2;
    EXPECT_TRUE(grid.observed(1));
    EXPECT_FALSE(grid.observed(0));
    // The order of the evidence does not matter.
    OccupancyGrid swapped(2, 1);
    swapped.update(1, p2);
    swapped.update(1, p1);
    EXPECT_NEAR(swapped.probability(1), expected, kProbabilityTolerance);
  }
}

TEST(OccupancyGridTest, UpdateWithOneHalfIsNoEvidence) {
  OccupancyGrid grid(1, 1);
  grid.update(0, 0.5);
  EXPECT_FALSE(grid.observed(0));
  EXPECT_EQ(grid.probability(0), 0.5);
  grid.update(0, 0.8);
  const double before = grid.log_odds[0];
  grid.update(0, 0.5);
  EXPECT_EQ(grid.log_odds[0], before);
}

TEST(InverseSensorModelTest, RegionsAlongTheBeamAxis) {
  const BeamSensorParams p;  // sigma_r = 1 cell, p_hit 0.9, p_free 0.35
  const double z = 10.0;
  // Free in front of z - 2 sigma.
  EXPECT_NEAR(inverse_sensor_model(1.0, 0.0, z, true, p), p.p_free, kModelTolerance);
  EXPECT_NEAR(inverse_sensor_model(7.99, 0.0, z, true, p), p.p_free, kModelTolerance);
  // Occupied evidence peaking at p_hit at z, with a Gaussian fall-off in range.
  EXPECT_NEAR(inverse_sensor_model(z, 0.0, z, true, p), p.p_hit, kModelTolerance);
  EXPECT_NEAR(inverse_sensor_model(z + 1.0, 0.0, z, true, p),
              0.5 + (p.p_hit - 0.5) * std::exp(-0.5), kModelTolerance);
  EXPECT_NEAR(inverse_sensor_model(z - 1.0, 0.0, z, true, p),
              0.5 + (p.p_hit - 0.5) * std::exp(-0.5), kModelTolerance);
  EXPECT_NEAR(inverse_sensor_model(z + 2.0, 0.0, z, true, p),
              0.5 + (p.p_hit - 0.5) * std::exp(-2.0), kModelTolerance);
  // No evidence behind z + 2 sigma.
  EXPECT_EQ(inverse_sensor_model(z + 2.01, 0.0, z, true, p), 0.5);
  EXPECT_EQ(inverse_sensor_model(50.0, 0.0, z, true, p), 0.5);
  // Within 2 sigma the evidence rises to the peak at z and falls after it.
  double previous = 0.5;
  for (double r = z - 2.0; r <= z + 1e-9; r += 0.25) {
    const double q = inverse_sensor_model(r, 0.0, z, true, p);
    EXPECT_GT(q, 0.5) << r;
    EXPECT_GE(q, previous) << r;
    previous = q;
  }
  for (double r = z + 0.25; r <= z + 2.0 + 1e-9; r += 0.25) {
    const double q = inverse_sensor_model(r, 0.0, z, true, p);
    EXPECT_GT(q, 0.5) << r;
    EXPECT_LT(q, previous) << r;
    previous = q;
  }
}

TEST(InverseSensorModelTest, EvidenceFallsOffWithTheAngleFromTheAxis) {
  const BeamSensorParams p;
  const double sigma_a = deg(p.angular_sigma_deg);
  const double z = 10.0;
  for (double offset : {sigma_a, -sigma_a}) {
    EXPECT_NEAR(inverse_sensor_model(3.0, offset, z, true, p),
                0.5 - (0.5 - p.p_free) * std::exp(-0.5), kModelTolerance);
    EXPECT_NEAR(inverse_sensor_model(z, offset, z, true, p), 0.5 + (p.p_hit - 0.5) * std::exp(-0.5),
                kModelTolerance);
  }
  // Far off the axis there is (numerically) no evidence at all.
  EXPECT_NEAR(inverse_sensor_model(3.0, 20 * sigma_a, z, true, p), 0.5, kModelTolerance);
  EXPECT_NEAR(inverse_sensor_model(z, 20 * sigma_a, z, true, p), 0.5, kModelTolerance);
}

TEST(InverseSensorModelTest, BeamWithoutHitIsFreeUpToItsRange) {
  const BeamSensorParams p;
  const double z = p.max_range_cells;
  EXPECT_NEAR(inverse_sensor_model(1.0, 0.0, z, false, p), p.p_free, kModelTolerance);
  EXPECT_NEAR(inverse_sensor_model(z - 0.01, 0.0, z, false, p), p.p_free, kModelTolerance);
  // No occupied evidence near z, and nothing beyond it.
  EXPECT_EQ(inverse_sensor_model(z, 0.0, z, false, p), 0.5);
  EXPECT_EQ(inverse_sensor_model(z + 5.0, 0.0, z, false, p), 0.5);
}

TEST(BeamAnglesTest, FanIsSymmetricEvenlySpacedAndCoversTheFieldOfView) {
  const BeamSensorParams p;  // 45 degrees in 0.5 degree steps: 45 beams either side of the axis
  const std::vector<double> a = beam_angles(p);
  ASSERT_EQ(a.size(), 91u);
  const double spacing = deg(p.beam_spacing_deg);
  EXPECT_NEAR(a.front(), -deg(22.5), kModelTolerance);
  EXPECT_NEAR(a.back(), deg(22.5), kModelTolerance);
  EXPECT_EQ(a[45], 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i], -a[a.size() - 1 - i], kModelTolerance) << i;
    if (i > 0) {
      EXPECT_NEAR(a[i] - a[i - 1], spacing, kModelTolerance) << i;
    }
  }
  // A field of view that is not a multiple of the spacing keeps the beams inside it.
  BeamSensorParams q;
  q.fov_deg = 10.0;
  q.beam_spacing_deg = 3.0;
  const std::vector<double> b = beam_angles(q);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b[0], -deg(3.0), kModelTolerance);
  EXPECT_EQ(b[1], 0.0);
  EXPECT_NEAR(b[2], deg(3.0), kModelTolerance);
}

// One beam along +w from (-1, 5), outside the grid, with a hit at range 6: on row 5 the cell
// centres (w, 5) lie at range w + 1 on the beam axis, so the hit is cell (5, 5). With
// sigma_r = 0.25 the free region is range < 5.5 (w <= 4) and the hit region 5.5..6.5 (w = 5).
// Every other row is >= 4.7 degrees (> 18 angular sigmas) off the axis: no evidence.
BeamScan one_beam_scan(bool hit) {
  BeamScan scan;
  scan.pose.position = Eigen::Vector2d(-1.0, 5.0);
  scan.pose.heading_rad = 0.0;
  scan.beam_angles_rad = {0.0};
  scan.ranges_cells = {6.0};
  scan.hit = {static_cast<std::uint8_t>(hit ? 1 : 0)};
  return scan;
}

TEST(IntegrateScanTest, HandBuiltBeamMarksFreeHitAndUnobservedCells) {
  BeamSensorParams p;
  p.range_noise_cells = 0.25;
  OccupancyGrid grid(12, 11);
  integrate_scan(grid, one_beam_scan(true), p);
  const auto at = [&](int w, int v) { return static_cast<std::size_t>(v) * grid.cols + w; };
  for (int w = 0; w <= 4; ++w) {
    EXPECT_TRUE(grid.observed(at(w, 5))) << w;
    EXPECT_LT(grid.probability(at(w, 5)), 0.5) << w;
    EXPECT_NEAR(grid.probability(at(w, 5)), p.p_free, kProbabilityTolerance) << w;
  }
  EXPECT_GT(grid.probability(at(5, 5)), 0.5);
  EXPECT_NEAR(grid.probability(at(5, 5)), p.p_hit, kProbabilityTolerance);
  for (int w = 6; w < grid.cols; ++w) EXPECT_FALSE(grid.observed(at(w, 5))) << "behind, " << w;
  for (int v = 0; v < grid.rows; ++v) {
    if (v == 5) continue;
    for (int w = 0; w < grid.cols; ++w) EXPECT_FALSE(grid.observed(at(w, v))) << w << ", " << v;
  }
}

TEST(IntegrateScanTest, BeamWithoutHitIsFreeUpToItsRange) {
  BeamSensorParams p;
  p.range_noise_cells = 0.25;
  OccupancyGrid grid(12, 11);
  integrate_scan(grid, one_beam_scan(false), p);
  const auto at = [&](int w, int v) { return static_cast<std::size_t>(v) * grid.cols + w; };
  for (int w = 0; w <= 4; ++w) EXPECT_LT(grid.probability(at(w, 5)), 0.5) << w;
  // Cell 5 is at range 6 = z exactly: not in front of the reading, so no evidence.
  for (int w = 5; w < grid.cols; ++w) EXPECT_FALSE(grid.observed(at(w, 5))) << w;
}

TEST(IntegrateScanTest, TheCameraCellGetsNoEvidence) {
  BeamSensorParams p;
  p.range_noise_cells = 0.25;
  OccupancyGrid grid(10, 10);
  BeamScan scan = one_beam_scan(true);
  scan.pose.position = Eigen::Vector2d(2.0, 5.0);
  scan.ranges_cells = {3.0};
  integrate_scan(grid, scan, p);
  const auto at = [&](int w, int v) { return static_cast<std::size_t>(v) * grid.cols + w; };
  EXPECT_FALSE(grid.observed(at(2, 5)));
  EXPECT_LT(grid.probability(at(3, 5)), 0.5);
  EXPECT_LT(grid.probability(at(4, 5)), 0.5);
  EXPECT_NEAR(grid.probability(at(5, 5)), p.p_hit, kProbabilityTolerance);
  // Behind the camera is outside the field of view.
  EXPECT_FALSE(grid.observed(at(0, 5)));
  EXPECT_FALSE(grid.observed(at(1, 5)));
}

TEST(IntegrateScanTest, RepeatedScansAccumulateEvidence) {
  BeamSensorParams p;
  p.range_noise_cells = 0.25;
  OccupancyGrid grid(12, 11);
  integrate_scan(grid, one_beam_scan(true), p);
  integrate_scan(grid, one_beam_scan(true), p);
  const std::size_t hit = static_cast<std::size_t>(5) * grid.cols + 5;
  const double q = p.p_hit;
  EXPECT_NEAR(grid.probability(hit), q * q / (q * q + (1 - q) * (1 - q)), kProbabilityTolerance);
}

}  // namespace
}  // namespace tabletop::maps
