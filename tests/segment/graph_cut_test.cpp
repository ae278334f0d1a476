#include "tabletop/segment/graph_cut.hpp"

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::segment {
namespace {

nlohmann::json fixture() {
  std::ifstream in(std::string(TABLETOP_TEST_DATA_DIR) + "/maxflow_fixture.json");
  return nlohmann::json::parse(in);
}

TEST(GraphCut, MaxFlowEqualsSciPyAndTheCutsCapacity) {
  const nlohmann::json cases = fixture()["cases"];  // kept: the temporary dies before the loop
  for (const auto& c : cases) {
    std::vector<FlowEdge> edges;
    for (const auto& e : c["edges"]) {
      edges.push_back({e[0].get<int>(), e[1].get<int>(), e[2].get<double>()});
    }
    const int n = c["nodes"], s = c["source"], t = c["sink"];
    const MaxFlow f = max_flow(n, edges, s, t);
    EXPECT_NEAR(f.value, c["max_flow"].get<double>(), 1e-9) << n << " nodes";
    // The cut the flow leaves: capacity of the edges from the source side to the sink side.
    ASSERT_TRUE(f.source_side[s]);
    ASSERT_FALSE(f.source_side[t]);
    double cut = 0;
    for (const FlowEdge& e : edges) {
      if (f.source_side[e.from] && !f.source_side[e.to]) cut += e.capacity;
    }
    EXPECT_NEAR(cut, f.value, 1e-9) << n << " nodes";
  }
}

TEST(GraphCut, MaxFlowOfAHandGraph) {
  // s=0 -> 1 (3), s -> 2 (2), 1 -> 2 (1), 1 -> t=3 (2), 2 -> t (3): max flow 5.
  const MaxFlow f = max_flow(4, {{0, 1, 3}, {0, 2, 2}, {1, 2, 1}, {1, 3, 2}, {2, 3, 3}}, 0, 3);
  EXPECT_NEAR(f.value, 5.0, 1e-12);
  EXPECT_THROW(max_flow(4, {{0, 4, 1}}, 0, 3), DataError);
  EXPECT_THROW(max_flow(4, {{0, 1, -1}}, 0, 3), DataError);
  EXPECT_THROW(max_flow(4, {}, 2, 2), DataError);
}

// Every labelling of a small binary energy, the lowest energy.
double brute_force_binary(const BinaryEnergy& e) {
  const int n = static_cast<int>(e.unary.size());
  double best = INFINITY;
  for (int code = 0; code < (1 << n); ++code) {
    std::vector<int> l(n);
    for (int i = 0; i < n; ++i) l[i] = (code >> i) & 1;
    best = std::min(best, e.evaluate(l));
  }
  return best;
}

TEST(GraphCut, BinaryMinimumEqualsBruteForceOnSubmodularEnergies) {
  Rng rng(17);
  for (int trial = 0; trial < 30; ++trial) {
    BinaryEnergy e;
    const int n = 9;
    for (int i = 0; i < n; ++i) e.unary.push_back({rng.uniform(-2, 2), rng.uniform(-2, 2)});
    for (int k = 0; k < 16; ++k) {
      const int i = static_cast<int>(rng.uniform_index(n));
      const int j = static_cast<int>(rng.uniform_index(n));
      if (i == j) continue;
      BinaryEnergy::Pair p{
          i, j, rng.uniform(-1, 1), rng.uniform(0, 2), rng.uniform(0, 2), rng.uniform(-1, 1)};
      // Make it submodular: e01 + e10 >= e00 + e11.
      const double deficit = p.e00 + p.e11 - p.e01 - p.e10;
      if (deficit > 0) p.e01 += deficit + rng.uniform(0, 0.5);
      e.pairs.push_back(p);
    }
    const BinaryMinimum m = minimize_binary(e);
    EXPECT_NEAR(m.energy, brute_force_binary(e), 1e-9) << "trial " << trial;
    EXPECT_NEAR(m.energy, e.evaluate(m.labels), 1e-12);
  }
}

TEST(GraphCut, NonSubmodularPairThrows) {
  BinaryEnergy e;
  e.unary = {{0, 0}, {0, 0}};
  e.pairs.push_back({0, 1, 1.0, 0.0, 0.0, 1.0});  // favours disagreement
  EXPECT_THROW(minimize_binary(e), DataError);
}

// Random Potts energy on a small graph.
PottsEnergy random_potts(int n, int k, Rng& rng) {
  PottsEnergy e;
  e.unary.resize(n, k);
  for (int i = 0; i < n; ++i) {
    for (int l = 0; l < k; ++l) e.unary(i, l) = rng.uniform(0, 3);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (rng.uniform() < 0.4) e.edges.push_back({i, j, rng.uniform(0, 1.5)});
    }
  }
  return e;
}

TEST(GraphCut, TwoLabelPottsIsExact) {
  Rng rng(23);
  for (int trial = 0; trial < 10; ++trial) {
    const PottsEnergy e = random_potts(10, 2, rng);
    const ExpansionResult r = minimize_potts(e, std::vector<int>(10, 0), 3);
    double best = INFINITY;
    for (int code = 0; code < (1 << 10); ++code) {
      std::vector<int> l(10);
      for (int i = 0; i < 10; ++i) l[i] = (code >> i) & 1;
      best = std::min(best, e.evaluate(l));
    }
    EXPECT_NEAR(r.energy, best, 1e-9);
    EXPECT_TRUE(r.converged);
  }
}

TEST(GraphCut, AlphaExpansionEndsInAnExpansionMinimumWithinTwiceTheOptimum) {
  Rng rng(29);
  const int n = 7, k = 3;
  for (int trial = 0; trial < 10; ++trial) {
    const PottsEnergy e = random_potts(n, k, rng);
    std::vector<int> init(n);
    for (int i = 0; i < n; ++i) init[i] = static_cast<int>(rng.uniform_index(k));
    const ExpansionResult r = minimize_potts(e, init, 20);
    ASSERT_TRUE(r.converged);
    EXPECT_LE(r.energy, e.evaluate(init) + 1e-12);
    double best = INFINITY;
    std::vector<int> l(n, 0);
    int total = 1;
    for (int i = 0; i < n; ++i) total *= k;
    for (int code = 0; code < total; ++code) {
      int c = code;
      for (int i = 0; i < n; ++i) {
        l[i] = c % k;
        c /= k;
      }
      best = std::min(best, e.evaluate(l));
      // No labelling one expansion move away is lower: every move of every alpha.
      for (int alpha = 0; alpha < k; ++alpha) {
        bool reachable = true;
        for (int i = 0; i < n; ++i) reachable = reachable && (l[i] == r.labels[i] || l[i] == alpha);
        if (reachable) {
          EXPECT_GE(e.evaluate(l), r.energy - 1e-9) << "trial " << trial;
        }
      }
    }
    EXPECT_LE(r.energy, 2 * best + 1e-9);  // the expansion bound for Potts (Boykov et al. 2001)
  }
}

TEST(GraphCut, PottsRejectsBadInput) {
  PottsEnergy e;
  e.unary = Eigen::MatrixXd::Zero(3, 2);
  EXPECT_THROW(minimize_potts(e, {0, 1}, 1), DataError);
  EXPECT_THROW(minimize_potts(e, {0, 1, 2}, 1), DataError);
  e.edges.push_back({0, 1, -1.0});
  EXPECT_THROW(minimize_potts(e, {0, 1, 1}, 1), DataError);
}

}  // namespace
}  // namespace tabletop::segment
