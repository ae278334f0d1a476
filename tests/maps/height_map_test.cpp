#include "tabletop/maps/height_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace tabletop::maps {
namespace {

constexpr double kVoxel_m = 0.004;
// Costs are small integer ratios c* / N + 1: a few ulps of rounding at most.
constexpr double kCostTolerance = 1e-12;
// A surface at height z lies in voxel floor(z / r) and the estimate is that voxel's top boundary,
// so an estimate is up to one voxel above the surface (plus rounding of the voxel arithmetic).
constexpr double kOneVoxelTolerance_m = kVoxel_m + 1e-9;

std::vector<int> column(std::initializer_list<std::pair<int, int>> runs) {
  std::vector<int> votes;
  for (const auto& [vote, count] : runs) votes.insert(votes.end(), count, vote);
  return votes;
}

// c*(h_j) by its definition: (sum of the votes above h_j) - (sum of the votes below h_j).
int cost_star(const std::vector<int>& votes, std::size_t j) {
  int above = 0, below = 0;
  for (std::size_t k = 0; k < votes.size(); ++k) (k < j ? below : above) += votes[k];
  return above - below;
}

TEST(ColumnHeightTest, CleanColumnGivesItsTopAndZeroCost) {
  const std::vector<int> votes = column({{1, 12}, {-1, 8}});
  const ColumnHeight h = column_height(votes, kVoxel_m);
  ASSERT_TRUE(h.measured());
  EXPECT_DOUBLE_EQ(h.height_m, 12 * kVoxel_m);
  EXPECT_EQ(h.voters, 20);
  // A perfectly consistent column: the best c* is -N, so c = c* / N + 1 = 0.
  EXPECT_EQ(cost_star(votes, 12), -20);
  EXPECT_NEAR(h.cost, 0.0, kCostTolerance);
}

TEST(ColumnHeightTest, UnknownVoxelsDoNotVoteOrCount) {
  // Unknown inside the object (occluded), then the seen top, unknown, free space, unknown.
  const std::vector<int> votes = column({{0, 9}, {1, 3}, {0, 2}, {-1, 6}, {0, 5}});
  const ColumnHeight h = column_height(votes, kVoxel_m);
  ASSERT_TRUE(h.measured());
  EXPECT_EQ(h.voters, 9);
  // Boundaries 12, 13 and 14 tie (the unknown gap over the top); the gap's bottom is taken.
  EXPECT_DOUBLE_EQ(h.height_m, 12 * kVoxel_m);
  EXPECT_NEAR(h.cost, 0.0, kCostTolerance);
}

TEST(ColumnHeightTest, NoisyColumnGivesTheHeightAndTheCostFormula) {
  std::vector<int> votes = column({{1, 12}, {-1, 8}});
  votes[3] = -1;  // a free vote inside the object
  votes[15] = 1;  // an occupied vote in free space
  const ColumnHeight h = column_height(votes, kVoxel_m);
  ASSERT_TRUE(h.measured());
  EXPECT_DOUBLE_EQ(h.height_m, 12 * kVoxel_m);
  EXPECT_EQ(h.voters, 20);
  const int best = cost_star(votes, 12);
  EXPECT_EQ(best, -16);  // -N + 2 * (2 inconsistent voters)
  for (std::size_t j = 0; j <= votes.size(); ++j) EXPECT_GE(cost_star(votes, j), best) << j;
  EXPECT_NEAR(h.cost, best / 20.0 + 1.0, kCostTolerance);
  EXPECT_NEAR(h.cost, 2.0 * 2 / 20, kCostTolerance);  // twice the inconsistent fraction
}

TEST(ColumnHeightTest, ColumnWithoutVotersIsUnmeasured) {
  for (const std::vector<int>& votes : {column({{0, 30}}), std::vector<int>{}}) {
    const ColumnHeight h = column_height(votes, kVoxel_m);
    EXPECT_FALSE(h.measured());
    EXPECT_EQ(h.voters, 0);
    EXPECT_TRUE(std::isnan(h.height_m));
    EXPECT_TRUE(std::isnan(h.cost));
  }
}

TEST(ColumnHeightTest, OnlyFreeVotesGiveHeightZero) {
  const ColumnHeight h = column_height(column({{-1, 25}}), kVoxel_m);
  ASSERT_TRUE(h.measured());
  EXPECT_EQ(h.height_m, 0.0);
  EXPECT_EQ(h.voters, 25);
  EXPECT_NEAR(h.cost, 0.0, kCostTolerance);
}

TEST(ColumnHeightTest, OnlyOccupiedVotesGiveTheColumnTop) {
  const ColumnHeight h = column_height(column({{1, 7}}), kVoxel_m);
  ASSERT_TRUE(h.measured());
  EXPECT_DOUBLE_EQ(h.height_m, 7 * kVoxel_m);
  EXPECT_NEAR(h.cost, 0.0, kCostTolerance);
}

TEST(ColumnHeightTest, FreeBelowOccupiedIsTheWorstColumn) {
  // c*(0) = 0, c*(1) = 2, c*(2) = 0: the best height leaves half the voters inconsistent.
  const ColumnHeight h = column_height({-1, 1}, kVoxel_m);
  ASSERT_TRUE(h.measured());
  EXPECT_DOUBLE_EQ(h.height_m, 2 * kVoxel_m);  // the tie 0 / 2 goes to the occupied vote's top
  EXPECT_NEAR(h.cost, 1.0, kCostTolerance);
}

TEST(ColumnHeightTest, StrayFreeVoteBelowASurfaceKeepsTheSurface) {
  // Unknown inside an object, one voxel carved free just below the seen top, free space above:
  // h = 0 and h = top tie (one inconsistent voter each); the tie keeps the occupied evidence.
  const std::vector<int> votes = column({{0, 24}, {-1, 1}, {1, 1}, {-1, 50}});
  const ColumnHeight h = column_height(votes, kVoxel_m);
  ASSERT_TRUE(h.measured());
  EXPECT_EQ(cost_star(votes, 0), cost_star(votes, 26));
  EXPECT_DOUBLE_EQ(h.height_m, 26 * kVoxel_m);
  EXPECT_EQ(h.voters, 52);
  EXPECT_NEAR(h.cost, 2.0 / 52, kCostTolerance);
}

TEST(ColumnHeightTest, FreeVotesOverUnknownReadAsTheTable) {
  // A shadow behind an object: never seen low down, free space above the shadow line.
  const ColumnHeight h = column_height(column({{0, 30}, {-1, 40}}), kVoxel_m);
  ASSERT_TRUE(h.measured());
  EXPECT_EQ(h.height_m, 0.0);
  EXPECT_NEAR(h.cost, 0.0, kCostTolerance);
}

TEST(ColumnHeightTest, RandomColumnsMatchTheBruteForceMinimumWithCostInZeroOne) {
  std::mt19937 engine(20240611u);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<int> votes(1 + engine() % 40);
    for (int& v : votes) v = static_cast<int>(engine() % 3) - 1;
    const ColumnHeight h = column_height(votes, kVoxel_m);
    const int voters = static_cast<int>(votes.size() - std::count(votes.begin(), votes.end(), 0));
    ASSERT_EQ(h.voters, voters);
    if (voters == 0) {
      EXPECT_FALSE(h.measured());
      continue;
    }
    // Brute force: the minimum of c* over all boundaries, then the highest minimiser at or below
    // the top of the highest occupied voxel.
    int best = std::numeric_limits<int>::max();
    for (std::size_t j = 0; j <= votes.size(); ++j) best = std::min(best, cost_star(votes, j));
    std::size_t top_occ = 0;
    for (std::size_t k = 0; k < votes.size(); ++k) {
      if (votes[k] == 1) top_occ = k + 1;
    }
    std::size_t best_j = 0;
    for (std::size_t j = 0; j <= top_occ; ++j) {
      if (cost_star(votes, j) == best) best_j = j;
    }
    EXPECT_DOUBLE_EQ(h.height_m, best_j * kVoxel_m) << trial;
    EXPECT_NEAR(h.cost, static_cast<double>(best) / voters + 1.0, kCostTolerance) << trial;
    EXPECT_GE(h.cost, 0.0);
    EXPECT_LE(h.cost, 1.0);
  }
}

TEST(ColumnHeightTest, BadArgumentsThrow) {
  EXPECT_THROW(column_height({1, 2, -1}, kVoxel_m), std::invalid_argument);
  EXPECT_THROW(column_height({1, -2}, kVoxel_m), std::invalid_argument);
  EXPECT_THROW(column_height({1}, 0.0), std::invalid_argument);
  EXPECT_THROW(column_height({1}, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  try {
    column_height({0, 0, 5}, kVoxel_m);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("column_height"), std::string::npos) << what;
    EXPECT_NE(what.find("votes_bottom_up[2]"), std::string::npos) << what;
    EXPECT_NE(what.find('5'), std::string::npos) << what;
  }
}

TEST(StereoVarianceTest, ScalesSigmaSquaredByTheCostAboveTheFloor) {
  constexpr double kSigma_m = 0.01;
  // Products of a few doubles: a few ulps.
  constexpr double kVarianceTolerance_m2 = 1e-18;
  EXPECT_NEAR(stereo_variance(0.5, kSigma_m), 0.5 * kSigma_m * kSigma_m, kVarianceTolerance_m2);
  EXPECT_NEAR(stereo_variance(1.0, kSigma_m), kSigma_m * kSigma_m, kVarianceTolerance_m2);
  // A perfect column (c = 0) gets the floor, (r / 2)^2, never zero.
  EXPECT_EQ(stereo_variance(0.0, kSigma_m), kDefaultMinStereoVarianceM2);
  EXPECT_NEAR(kDefaultMinStereoVarianceM2, 4e-6, kVarianceTolerance_m2);
  EXPECT_EQ(stereo_variance(0.01, kSigma_m, 1e-5), 1e-5);
  EXPECT_THROW(stereo_variance(-0.1, kSigma_m), std::invalid_argument);
  EXPECT_THROW(stereo_variance(1.1, kSigma_m), std::invalid_argument);
  EXPECT_THROW(stereo_variance(std::numeric_limits<double>::quiet_NaN(), kSigma_m),
               std::invalid_argument);
  EXPECT_THROW(stereo_variance(0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(stereo_variance(0.5, kSigma_m, 0.0), std::invalid_argument);
}

// Synthetic scene in the table frame: a box [0.04, 0.08] x [0.04, 0.08] x [0, 0.1] on the table,
// seen from above. Each cloud casts a ray from its sensor to every point of a 2 mm lattice on the
// table over [0, 0.12] x [0, 0.12] and keeps the first surface hit (the box top, or the table), so
// the cloud is consistent with ray insertion: no ray passes through the box. The grid is 50 x 50
// cells over 0.2 m, one voxel per cell: cells 10..19 (both axes) hold the box, cells 0..29 the seen
// table (minus a thin shadow at the box's edges), and cells beyond x or y = 0.124 are never crossed
// by a ray. The sensors' x and y are odd multiples of 1 mm, which keeps every box-top point at
// least 0.17 mm from a voxel boundary in x and y: a ray ending on a boundary at the top's height
// could, by float rounding in the ray traversal, carve the voxel just below the top free.
constexpr double kBoxTop_m = 0.1;
const Eigen::Vector3d kBoxLow(0.04, 0.04, 0.0);
const Eigen::Vector3d kBoxHigh(0.08, 0.08, kBoxTop_m);

// Where the segment from o to t first enters the box (slab test), if it does.
std::optional<Eigen::Vector3d> box_entry(const Eigen::Vector3d& o, const Eigen::Vector3d& t) {
  const Eigen::Vector3d d = t - o;
  double s_in = 0.0, s_out = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < kBoxLow[a] || o[a] > kBoxHigh[a]) return std::nullopt;
      continue;
    }
    double s0 = (kBoxLow[a] - o[a]) / d[a];
    double s1 = (kBoxHigh[a] - o[a]) / d[a];
    if (s0 > s1) std::swap(s0, s1);
    s_in = std::max(s_in, s0);
    s_out = std::min(s_out, s1);
  }
  if (s_in > s_out) return std::nullopt;
  return o + s_in * d;
}

Cloud scene_cloud(const Eigen::Vector3d& origin) {
  Cloud cloud;
  cloud.sensor_origin = origin;
  for (int i = 0; i <= 60; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const Eigen::Vector3d target(0.002 * i, 0.002 * j, 0.0);
      const Eigen::Vector3d p = box_entry(origin, target).value_or(target);
      cloud.points.push_back(p.cast<float>());
    }
  }
  return cloud;
}

HeightGridSpec scene_spec() { return {.cols = 50, .rows = 50, .size_x_m = 0.2, .size_y_m = 0.2}; }

// Two views from above the box: with the default thresholds a voxel must be hit twice to vote
// occupied (see OneHitIsBelowTheDefaultOccupiedThreshold).
std::vector<Cloud> two_views() {
  return {scene_cloud({0.061, 0.059, 0.6}), scene_cloud({0.065, 0.057, 0.6})};
}

std::size_t cell(int w, int v) { return static_cast<std::size_t>(v) * 50 + w; }

TEST(HeightsFromCloudsTest, BoxTopTableAndUnseenCells) {
  const HeightMeasurement m = heights_from_clouds(two_views(), scene_spec(), VoxelVoteParams{});
  ASSERT_EQ(m.cols, 50);
  ASSERT_EQ(m.rows, 50);
  ASSERT_EQ(m.height_m.size(), 2500u);
  ASSERT_EQ(m.cost.size(), 2500u);
  ASSERT_EQ(m.voters.size(), 2500u);
  ASSERT_EQ(m.measured.size(), 2500u);
  // Under the box, two cells in from its edges.
  for (int v = 12; v <= 17; ++v) {
    for (int w = 12; w <= 17; ++w) {
      const std::size_t i = cell(w, v);
      ASSERT_TRUE(m.measured[i]) << w << " " << v;
      EXPECT_NEAR(m.height_m[i], kBoxTop_m, kOneVoxelTolerance_m) << w << " " << v;
      EXPECT_GE(m.height_m[i], kBoxTop_m - 1e-9) << w << " " << v;
      // Inside the box is unknown, the top is hit, above it is free: nothing contradicts.
      EXPECT_NEAR(m.cost[i], 0.0, kCostTolerance) << w << " " << v;
      EXPECT_GT(m.voters[i], 1);
    }
  }
  // Bare table on either side of the box, clear of its shadows.
  for (int v = 2; v <= 6; ++v) {
    for (const int w : {2, 3, 4, 5, 6, 23, 24, 25, 26, 27}) {
      const std::size_t i = cell(w, v);
      ASSERT_TRUE(m.measured[i]) << w << " " << v;
      EXPECT_NEAR(m.height_m[i], 0.0, kOneVoxelTolerance_m) << w << " " << v;
      EXPECT_GE(m.cost[i], 0.0);
      EXPECT_LE(m.cost[i], 1.0);
    }
  }
  // Never crossed by a ray.
  for (int v = 0; v < 50; ++v) {
    for (int w = 0; w < 50; ++w) {
      if (w < 33 && v < 33) continue;
      const std::size_t i = cell(w, v);
      EXPECT_FALSE(m.measured[i]) << w << " " << v;
      EXPECT_EQ(m.voters[i], 0);
      EXPECT_TRUE(std::isnan(m.height_m[i]));
      EXPECT_TRUE(std::isnan(m.cost[i]));
    }
  }
}

TEST(HeightsFromCloudsTest, OneHitIsBelowTheDefaultOccupiedThreshold) {
  // One cloud hits a voxel once: log-odds logit(0.7) = 0.847 < l_occ = 0.85, so the box top does
  // not vote; only the free space above it does, and with no occupied vote the height is 0.
  const std::vector<Cloud> one = {scene_cloud({0.061, 0.059, 0.6})};
  const HeightMeasurement m = heights_from_clouds(one, scene_spec(), VoxelVoteParams{});
  ASSERT_TRUE(m.measured[cell(15, 15)]);
  EXPECT_EQ(m.height_m[cell(15, 15)], 0.0);
  // A threshold below one hit's log-odds finds the top again.
  const HeightMeasurement lower =
      heights_from_clouds(one, scene_spec(), VoxelVoteParams{.l_occ = 0.8});
  ASSERT_TRUE(lower.measured[cell(15, 15)]);
  EXPECT_NEAR(lower.height_m[cell(15, 15)], kBoxTop_m, kOneVoxelTolerance_m);
}

TEST(HeightsFromCloudsTest, PointsBeyondMaxRangeOnlyClearSpace) {
  // The sensors are 0.5 m above the box top: with a 0.3 m range no point is a hit, and the rays
  // clear space down to z = 0.3 only.
  const HeightMeasurement m =
      heights_from_clouds(two_views(), scene_spec(), VoxelVoteParams{.max_range_m = 0.3});
  ASSERT_TRUE(m.measured[cell(15, 15)]);
  EXPECT_EQ(m.height_m[cell(15, 15)], 0.0);
  EXPECT_NEAR(m.cost[cell(15, 15)], 0.0, kCostTolerance);
}

TEST(HeightsFromCloudsTest, NoCloudLeavesEveryCellUnmeasured) {
  const HeightMeasurement m = heights_from_clouds({}, scene_spec(), VoxelVoteParams{});
  ASSERT_EQ(m.measured.size(), 2500u);
  EXPECT_EQ(std::count(m.measured.begin(), m.measured.end(), std::uint8_t{0}), 2500);
}

TEST(HeightsFromCloudsTest, NonFinitePointsAreSkipped) {
  std::vector<Cloud> clouds = two_views();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (Cloud& c : clouds) c.points.emplace_back(nan, 0.05f, 0.05f);
  const HeightMeasurement m = heights_from_clouds(clouds, scene_spec(), VoxelVoteParams{});
  ASSERT_TRUE(m.measured[cell(15, 15)]);
  EXPECT_NEAR(m.height_m[cell(15, 15)], kBoxTop_m, kOneVoxelTolerance_m);
}

TEST(HeightsFromCloudsTest, BadArgumentsThrow) {
  const std::vector<Cloud> clouds = two_views();
  const VoxelVoteParams ok;
  EXPECT_THROW(heights_from_clouds(clouds, {.cols = 0}, ok), std::invalid_argument);
  EXPECT_THROW(heights_from_clouds(clouds, {.rows = -1}, ok), std::invalid_argument);
  EXPECT_THROW(heights_from_clouds(clouds, {.size_x_m = 0.0}, ok), std::invalid_argument);
  EXPECT_THROW(heights_from_clouds(clouds, scene_spec(), {.resolution_m = 0.0}),
               std::invalid_argument);
  EXPECT_THROW(heights_from_clouds(clouds, scene_spec(), {.l_free = 1.0, .l_occ = 0.5}),
               std::invalid_argument);
  EXPECT_THROW(heights_from_clouds(clouds, scene_spec(), {.max_height_m = -0.1}),
               std::invalid_argument);
  EXPECT_THROW(heights_from_clouds(clouds, scene_spec(), {.prob_hit = 0.4}), std::invalid_argument);
  EXPECT_THROW(heights_from_clouds(clouds, scene_spec(), {.prob_miss = 0.6}),
               std::invalid_argument);
  EXPECT_THROW(heights_from_clouds(clouds, scene_spec(), {.max_range_m = 0.0}),
               std::invalid_argument);
  std::vector<Cloud> bad_origin = clouds;
  bad_origin[1].sensor_origin.y() = std::numeric_limits<double>::infinity();
  try {
    heights_from_clouds(bad_origin, scene_spec(), ok);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("heights_from_clouds"), std::string::npos) << what;
    EXPECT_NE(what.find("clouds[1].sensor_origin"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace tabletop::maps
