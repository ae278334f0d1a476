// Prim's spanning tree and Dijkstra's paths against SciPy's csgraph on seeded random graphs
// (tests/reference/make_graph_reference.py made the numbers).
#include "tabletop/explore/graphs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace tabletop::explore {
namespace {

// The weights have 6 decimals and SciPy sums them in another order: 1e-9 is far above rounding.
constexpr double kSumTolerance = 1e-9;

nlohmann::json fixture() {
  std::ifstream in(std::string(TABLETOP_TEST_DATA_DIR) + "/graph_fixture.json");
  return nlohmann::json::parse(in);
}

std::vector<WeightedEdge> edges_of(const nlohmann::json& c) {
  std::vector<WeightedEdge> e;
  for (const auto& x : c["edges"])
    e.push_back({x[0].get<std::size_t>(), x[1].get<std::size_t>(), x[2].get<double>()});
  return e;
}

TEST(Graphs, SpanningTreeWeightEqualsScipys) {
  const nlohmann::json cases = fixture()["cases"];  // kept: the temporary dies before the loop
  for (const auto& c : cases) {
    const std::size_t n = c["vertices"];
    const SpanningTree t = minimum_spanning_tree(n, edges_of(c), 0);
    EXPECT_NEAR(t.weight, c["mst_weight_from_0"].get<double>(), kSumTolerance) << n;
    EXPECT_EQ(t.edges + 1, c["mst_vertices_from_0"].get<std::size_t>()) << n;
    // Every reached vertex leads back to the root.
    for (std::size_t v = 0; v < n; ++v) {
      if (t.parent[v] == SpanningTree::kNone) continue;
      std::size_t at = v, hops = 0;
      while (at != 0 && hops++ < n) at = t.parent[at];
      EXPECT_EQ(at, 0u) << v;
    }
  }
}

TEST(Graphs, ShortestPathsEqualScipys) {
  const nlohmann::json cases = fixture()["cases"];  // kept: the temporary dies before the loop
  for (const auto& c : cases) {
    const std::size_t n = c["vertices"];
    const auto edges = edges_of(c);
    const ShortestPaths sp = shortest_paths(n, edges, 0);
    for (std::size_t v = 0; v < n; ++v) {
      const auto& want = c["distance_from_0"][v];
      if (want.is_null()) {
        EXPECT_TRUE(std::isinf(sp.distance[v])) << v;
        EXPECT_TRUE(sp.path_to(v).empty());
        continue;
      }
      EXPECT_NEAR(sp.distance[v], want.get<double>(), kSumTolerance) << v;
      // The path's edges add up to its distance.
      const auto path = sp.path_to(v);
      ASSERT_FALSE(path.empty());
      EXPECT_EQ(path.front(), 0u);
      EXPECT_EQ(path.back(), v);
      double length = 0;
      for (std::size_t k = 1; k < path.size(); ++k) {
        double best = INFINITY;
        for (const auto& e : edges)
          if ((e.a == path[k - 1] && e.b == path[k]) || (e.b == path[k - 1] && e.a == path[k]))
            best = std::min(best, e.weight);
        length += best;
      }
      EXPECT_NEAR(length, sp.distance[v], kSumTolerance) << v;
    }
  }
}

TEST(Graphs, BadEdgesAreRefused) {
  EXPECT_THROW(minimum_spanning_tree(3, {{0, 3, 1.0}}, 0), std::invalid_argument);
  EXPECT_THROW(shortest_paths(3, {{0, 1, -1.0}}, 0), std::invalid_argument);
  EXPECT_THROW(shortest_paths(3, {}, 3), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::explore
