// The roadmap planner: the utilities' limiting cases (U2 with alpha = 1 and U3 with delta = 0
// rank goals as U1 does), a plan that reaches the best goal over traversable cells one cell at a
// time around a wall, and the nearest-neighbour edges that keep a lonely arm connected.
#include "tabletop/explore/roadmap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

namespace tabletop::explore {
namespace {

std::vector<std::size_t> ranking(const std::vector<double>& u) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < u.size(); ++k)
    if (!std::isnan(u[k])) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return u[a] > u[b]; });
  return order;
}

TEST(Roadmap, LimitingUtilitiesRankGoalsAsTheVarianceDoes) {
  // Five goals with their cell paths (the goal last) over a variance field.
  const std::vector<double> variance{0.1, 0.25, 0.05, 0.2, 0.15, 0.0, 0.24, 0.12};
  const std::vector<std::vector<std::size_t>> paths{{}, {0, 1}, {2, 3, 4}, {5, 6}, {7}, {0, 2}};
  const std::vector<double> distance{0, 2, 3, 2, 1, 2};
  RoadmapParams u1;
  u1.utility = Utility::kVariance;
  const auto r1 = ranking(utilities(u1, variance, paths, distance));
  RoadmapParams u2 = u1;
  u2.utility = Utility::kTradeOff;
  u2.alpha = 1;
  EXPECT_EQ(ranking(utilities(u2, variance, paths, distance)), r1);
  RoadmapParams u3 = u1;
  u3.utility = Utility::kDiscounted;
  u3.delta = 0;
  EXPECT_EQ(ranking(utilities(u3, variance, paths, distance)), r1);
  // delta = 1 sums the path: goal 2 (0.05 + 0.2 + 0.15) beats goal 1 (0.1 + 0.25)? 0.4 > 0.35.
  u3.delta = 1;
  const auto all = utilities(u3, variance, paths, distance);
  EXPECT_NEAR(all[2], 0.4, 1e-15);
  EXPECT_NEAR(all[1], 0.35, 1e-15);
  EXPECT_TRUE(std::isnan(all[0]));  // the arm
}

TEST(Roadmap, PlansToTheBestReachableGoalOverFreeCells) {
  CoverageGrid g;
  g.cols = g.rows = 30;
  g.traversable.assign(900, 1);
  g.unknown.assign(900, 0);
  for (int v = 0; v < 25; ++v) g.traversable[g.index(15, v)] = 0;  // a wall with a gap at the top
  std::vector<double> variance(900, 0.01);
  for (int v = 0; v < 10; ++v)
    for (int w = 20; w < 30; ++w) variance[g.index(w, v)] = 0.25;  // uncertain, behind the wall
  RoadmapParams params;
  params.samples = 150;
  params.connect_radius = 8;
  params.neighbours = 0;  // the radius alone: every edge within it
  Rng rng(7);
  const RoadmapPlan plan = plan_roadmap(g, variance, g.index(2, 2), params, rng);
  ASSERT_NE(plan.goal, 0u);
  ASSERT_FALSE(plan.path.empty());
  EXPECT_EQ(plan.path.back(), plan.nodes[plan.goal]);
  std::size_t prev = g.index(2, 2);
  for (auto c : plan.path) {
    EXPECT_TRUE(g.traversable[c]) << c;
    const int dw = std::abs(static_cast<int>(c % 30) - static_cast<int>(prev % 30));
    const int dv = std::abs(static_cast<int>(c / 30) - static_cast<int>(prev / 30));
    EXPECT_EQ(dw + dv, 1);
    prev = c;
  }
  // The chosen goal has the highest utility of all reachable nodes.
  for (std::size_t k = 1; k < plan.nodes.size(); ++k)
    if (!std::isnan(plan.utility[k])) {
      EXPECT_LE(plan.utility[k], plan.utility[plan.goal]);
    }
  // Every roadmap edge is a shortest free path no longer than the radius.
  for (const auto& e : plan.edges) {
    EXPECT_LE(e.weight, params.connect_radius);
    EXPECT_EQ(static_cast<double>(grid_path(g, plan.nodes[e.a], plan.nodes[e.b]).size()), e.weight);
  }
}

TEST(Roadmap, TheNearestNeighboursConnectALonelyArm) {
  CoverageGrid g;
  g.cols = g.rows = 40;
  g.traversable.assign(1600, 1);
  g.unknown.assign(1600, 0);
  std::vector<double> variance(1600, 0.0);
  for (int v = 30; v < 40; ++v)
    for (int w = 30; w < 40; ++w) variance[g.index(w, v)] = 0.2;  // far from the arm
  RoadmapParams params;
  params.samples = 20;
  params.connect_radius = 5;
  Rng rng(3);
  params.neighbours = 0;
  EXPECT_EQ(plan_roadmap(g, variance, 0, params, rng).goal, 0u);  // no node within 5 cells
  params.neighbours = 4;
  Rng rng2(3);
  const RoadmapPlan plan = plan_roadmap(g, variance, 0, params, rng2);
  ASSERT_NE(plan.goal, 0u);
  EXPECT_EQ(plan.path.back(), plan.nodes[plan.goal]);
}

}  // namespace
}  // namespace tabletop::explore
