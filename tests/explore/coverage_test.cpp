// Spanning-tree coverage: on an empty grid the circumnavigation visits every tool cell exactly
// once and returns to the start; around obstacles it stays on traversable cells, moving one
// cell at a time.
#include "tabletop/explore/coverage.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

namespace tabletop::explore {
namespace {

CoverageGrid open_grid(int cols, int rows) {
  CoverageGrid g;
  g.cols = cols, g.rows = rows;
  g.traversable.assign(static_cast<std::size_t>(cols * rows), 1);
  g.unknown.assign(static_cast<std::size_t>(cols * rows), 1);
  return g;
}

bool adjacent(const CoverageGrid& g, std::size_t a, std::size_t b) {
  const int dw = std::abs(static_cast<int>(a % g.cols) - static_cast<int>(b % g.cols));
  const int dv = std::abs(static_cast<int>(a / g.cols) - static_cast<int>(b / g.cols));
  return dw + dv == 1;
}

TEST(Stc, AnEmptyGridIsCoveredOnceAndTheToolReturns) {
  for (const auto& [cols, rows, start] :
       std::vector<std::tuple<int, int, std::size_t>>{{8, 6, 0}, {10, 10, 37}, {70, 70, 35 * 70}}) {
    const CoverageGrid g = open_grid(cols, rows);
    const StcPlan p = plan_stc(g, start);
    ASSERT_EQ(p.coarse_cells.size(), static_cast<std::size_t>((cols / 2) * (rows / 2)));
    EXPECT_EQ(p.tree_edges.size(), p.coarse_cells.size() - 1);
    EXPECT_EQ(p.entry, start);  // the start's coarse cell is in the tree
    ASSERT_EQ(p.path.size(), static_cast<std::size_t>(cols * rows));
    EXPECT_EQ(p.path.back(), start);
    std::set<std::size_t> visited(p.path.begin(), p.path.end());
    EXPECT_EQ(visited.size(), p.path.size());  // every cell once
    std::size_t prev = start;
    for (auto c : p.path) {
      EXPECT_TRUE(adjacent(g, prev, c)) << prev << " -> " << c;
      prev = c;
    }
  }
}

TEST(Stc, ObstaclesAndKnownCellsAreLeftOut) {
  CoverageGrid g = open_grid(12, 8);
  // A known-occupied block in the middle, and a known-free left half.
  for (int v = 2; v < 6; ++v)
    for (int w = 5; w < 7; ++w) g.traversable[g.index(w, v)] = 0, g.unknown[g.index(w, v)] = 0;
  for (int v = 0; v < 8; ++v)
    for (int w = 0; w < 4; ++w) g.unknown[g.index(w, v)] = 0;
  const std::size_t start = g.index(0, 0);
  const StcPlan p = plan_stc(g, start);
  ASSERT_FALSE(p.path.empty());
  std::size_t prev = start;
  for (auto c : p.path) {
    EXPECT_TRUE(g.traversable[c]);
    EXPECT_TRUE(adjacent(g, prev, c));
    prev = c;
  }
  // The tree covers the unknown right part: its 4 x 4 coarse cells minus the 2 x 2 that hold
  // the block; its tour ends where it entered.
  EXPECT_EQ(p.coarse_cells.size(), 12u);
  EXPECT_EQ(p.path.back(), p.entry);
  EXPECT_EQ(grid_path(g, start, p.entry).size(), 4u);  // from (0,0) to the first unknown cell (4,0)
}

TEST(Stc, NothingToCoverGivesAnEmptyPlan) {
  CoverageGrid g = open_grid(6, 6);
  g.unknown.assign(36, 0);
  EXPECT_TRUE(plan_stc(g, 0).path.empty());
  EXPECT_THROW(plan_stc(g, 36), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::explore
