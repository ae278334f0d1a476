// The dense voxel backend against OctoMap's octree: the same log-odds on every voted voxel,
// bit for bit, including which voxels no ray touched.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/maps/height_map.hpp"

namespace tabletop::maps {
namespace {

// Clouds of a 0.3 x 0.2 m patch of table with two boxes, seen from three origins (one of them
// inside the voted block), with points beyond the range, outside the block, below the table and
// non-finite ones.
std::vector<Cloud> clouds() {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, 0.002f);
  const std::vector<Eigen::Vector3d> origins = {
      {-0.4, 0.1, 0.5}, {0.15, -0.5, 0.7}, {0.1, 0.1, 0.05}};
  std::vector<Cloud> out;
  for (const Eigen::Vector3d& o : origins) {
    Cloud c;
    c.sensor_origin = o;
    for (int i = 0; i < 6000; ++i) {
      const float x = -0.05f + 0.4f * u(gen), y = -0.05f + 0.3f * u(gen);
      float z = 0.0f;
      if (x > 0.05f && x < 0.12f && y > 0.04f && y < 0.1f) z = 0.08f;   // box 1 top
      if (x > 0.18f && x < 0.22f && y > 0.12f && y < 0.17f) z = 0.15f;  // box 2 top
      c.points.emplace_back(x + noise(gen), y + noise(gen), z + noise(gen));
    }
    c.points.emplace_back(5.0f, 0.1f, 0.0f);    // beyond the 3 m range
    c.points.emplace_back(0.1f, 0.1f, -0.2f);   // under the table
    c.points.emplace_back(0.1f, 0.1f, 0.9f);    // above the columns
    c.points.emplace_back(-1.0f, -1.0f, 0.0f);  // off the table
    c.points.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.1f, 0.1f);
    c.points.emplace_back(0.1f, std::numeric_limits<float>::infinity(), 0.1f);
    out.push_back(std::move(c));
  }
  return out;
}

void expect_same(const ColumnLogOdds& a, const ColumnLogOdds& b) {
  ASSERT_EQ(a.cols, b.cols);
  ASSERT_EQ(a.rows, b.rows);
  ASSERT_EQ(a.voxels, b.voxels);
  ASSERT_EQ(a.log_odds.size(), b.log_odds.size());
  std::size_t touched = 0, differ = 0;
  for (std::size_t i = 0; i < a.log_odds.size(); ++i) {
    const float x = a.log_odds[i], y = b.log_odds[i];
    touched += std::isnan(x) ? 0 : 1;
    if (std::isnan(x) != std::isnan(y) || (!std::isnan(x) && x != y)) ++differ;
  }
  EXPECT_EQ(differ, 0u);
  // Not a vacuous comparison: a good part of the block was seen.
  EXPECT_GT(touched, a.log_odds.size() / 10);
}

struct Case {
  HeightGridSpec spec;
  VoxelVoteParams params;
};

class VoxelBackendTest : public ::testing::TestWithParam<Case> {};

TEST_P(VoxelBackendTest, DenseEqualsOctoMapOnEveryVotedVoxel) {
  const std::vector<Cloud> cs = clouds();
  VoxelVoteParams octo = GetParam().params;
  octo.backend = VoxelBackend::kOctoMap;
  const ColumnLogOdds reference = column_log_odds(cs, GetParam().spec, octo);
  for (const int threads : {1, 3}) {
    VoxelVoteParams dense = GetParam().params;
    dense.backend = VoxelBackend::kDense;
    dense.threads = threads;
    expect_same(column_log_odds(cs, GetParam().spec, dense), reference);
    // And so the same heights.
    const HeightMeasurement hd = heights_from_clouds(cs, GetParam().spec, dense);
    const HeightMeasurement ho = heights_from_clouds(cs, GetParam().spec, octo);
    EXPECT_EQ(hd.measured, ho.measured);
    EXPECT_EQ(hd.voters, ho.voters);
    for (std::size_t i = 0; i < hd.measured.size(); ++i) {
      if (!hd.measured[i]) continue;
      EXPECT_EQ(hd.height_m[i], ho.height_m[i]) << i;
      EXPECT_EQ(hd.cost[i], ho.cost[i]) << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Grids, VoxelBackendTest,
    ::testing::Values(
        // One voxel per cell.
        Case{{.cols = 75, .rows = 50, .size_x_m = 0.3, .size_y_m = 0.2},
             {.resolution_m = 0.004, .max_height_m = 0.2}},
        // Cells smaller than the voxels (several columns share one) and larger ones (voxels
        // between the cell centres are never read).
        Case{{.cols = 110, .rows = 23, .size_x_m = 0.3, .size_y_m = 0.2},
             {.resolution_m = 0.005, .max_height_m = 0.25}},
        // A short range: most rays only clear space up to it.
        Case{{.cols = 60, .rows = 40, .size_x_m = 0.3, .size_y_m = 0.2},
             {.resolution_m = 0.005, .max_height_m = 0.2, .max_range_m = 0.55}},
        // Another sensor model, so clamping is reached.
        Case{{.cols = 60, .rows = 40, .size_x_m = 0.3, .size_y_m = 0.2},
             {.resolution_m = 0.005, .max_height_m = 0.2, .prob_hit = 0.97, .prob_miss = 0.05}}));

TEST(VoxelBackendTest, ThreadsMustBePositive) {
  EXPECT_THROW(heights_from_clouds(clouds(), {}, {.threads = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::maps
