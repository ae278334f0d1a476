#include "tabletop/segment/hypotheses.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::segment {
namespace {

// A dense block of points on a 4 mm lattice over [x0, x0 + sx] x [0, 0.04] x [0.004, 0.06].
void add_block(std::vector<Eigen::Vector3f>& pts, std::vector<int>& ids, double x0, double sx,
               int id) {
  for (double x = x0; x <= x0 + sx + 1e-9; x += 0.004) {
    for (double y = 0; y <= 0.04 + 1e-9; y += 0.004) {
      for (double z = 0.004; z <= 0.06 + 1e-9; z += 0.004) {
        pts.push_back(Eigen::Vector3d(x, y, z).cast<float>());
        ids.push_back(id);
      }
    }
  }
}

std::vector<int> all_indices(std::size_t n) {
  std::vector<int> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<int>(i);
  return idx;
}

TEST(Hypotheses, SeparateBlocksAreTwoClustersAndTouchingBlocksOne) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<int> ids;
  add_block(pts, ids, 0.0, 0.04, 0);
  add_block(pts, ids, 0.10, 0.04, 1);  // 6 cm gap
  const ClusterParams p;               // 1 cm tolerance
  const auto two = euclidean_clusters(pts, all_indices(pts.size()), p);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(hypothesis_truth(two[0], ids, {}).kind, HypothesisKind::kCorrect);
  EXPECT_EQ(hypothesis_truth(two[1], ids, {}).kind, HypothesisKind::kCorrect);

  std::vector<Eigen::Vector3f> touching;
  std::vector<int> tids;
  add_block(touching, tids, 0.0, 0.04, 0);
  add_block(touching, tids, 0.048, 0.04, 1);  // 8 mm gap: below the tolerance
  const auto one = euclidean_clusters(touching, all_indices(touching.size()), p);
  ASSERT_EQ(one.size(), 1u);
  const HypothesisTruth t = hypothesis_truth(one[0], tids, {});
  EXPECT_EQ(t.kind, HypothesisKind::kIncorrect);
  EXPECT_EQ(t.objects.size(), 2u);
}

TEST(Hypotheses, PurityRuleByHand) {
  // 100 points of object 3, 40 of object 5, 4 of object 7, 6 of the table (-1).
  std::vector<int> ids;
  ids.insert(ids.end(), 100, 3);
  ids.insert(ids.end(), 40, 5);
  ids.insert(ids.end(), 4, 7);
  ids.insert(ids.end(), 6, -1);
  const std::vector<int> all = all_indices(ids.size());
  PurityParams p;  // share 0.05 (7.5 points of 150), at least 30 points, coverage 0.8
  HypothesisTruth t = hypothesis_truth(all, ids, p);
  EXPECT_EQ(t.kind, HypothesisKind::kIncorrect);
  EXPECT_EQ(t.objects, (std::vector<int>{3, 5}));  // 7 gives too few points
  EXPECT_EQ(t.majority, 3);
  // Object 3 alone with object 7's stray points: correct.
  std::vector<int> h(all.begin(), all.begin() + 100);
  h.insert(h.end(), {140, 141, 142, 143});
  EXPECT_EQ(hypothesis_truth(h, ids, p).kind, HypothesisKind::kCorrect);
  // 70 of object 3's 100 points: a fragment.
  std::vector<int> part(all.begin(), all.begin() + 70);
  EXPECT_EQ(hypothesis_truth(part, ids, p).kind, HypothesisKind::kFragment);
  // Table points only: a fragment with no object.
  const std::vector<int> table = {144, 145, 146};
  t = hypothesis_truth(table, ids, p);
  EXPECT_EQ(t.kind, HypothesisKind::kFragment);
  EXPECT_EQ(t.majority, -1);
}

TEST(Hypotheses, TouchingObjectsByDistance) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<int> ids;
  add_block(pts, ids, 0.0, 0.04, 0);
  add_block(pts, ids, 0.048, 0.04, 1);  // 8 mm from block 0
  add_block(pts, ids, 0.20, 0.04, 2);   // far
  pts.push_back({0.1f, 0.1f, 0.1f});
  ids.push_back(-1);  // table points are left out
  EXPECT_EQ(touching_objects(pts, ids, 0.01), (std::vector<std::pair<int, int>>{{0, 1}}));
  EXPECT_TRUE(touching_objects(pts, ids, 0.005).empty());
  EXPECT_THROW(touching_objects(pts, ids, 0.0), DataError);
}

TEST(Hypotheses, PointsAbovePlane) {
  const std::vector<Eigen::Vector3f> pts = {{0, 0, 0.0f}, {0, 0, 0.02f}, {0, 0, 0.5f}, {0, 0, NAN}};
  EXPECT_EQ(points_above_plane(pts, Eigen::Vector3d::UnitZ(), 0.0, 0.01, 0.4),
            (std::vector<int>{1}));
}

TEST(Hypotheses, BadParamsThrow) {
  ClusterParams c;
  c.tolerance_m = 0;
  EXPECT_THROW(validate(c), DataError);
  PurityParams p;
  p.min_coverage = 1.5;
  EXPECT_THROW(validate(p), DataError);
  const std::vector<Eigen::Vector3f> pts = {{0, 0, NAN}};
  EXPECT_THROW(euclidean_clusters(pts, {0}, ClusterParams{}), DataError);
}

}  // namespace
}  // namespace tabletop::segment
