#include "tabletop/explore/roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tabletop/maps/training_samples.hpp"

namespace {
constexpr std::size_t kUnreached = std::numeric_limits<std::size_t>::max();
}  // namespace

namespace tabletop::explore {

std::vector<double> utilities(const RoadmapParams& params, const std::vector<double>& variance,
                              const std::vector<std::vector<std::size_t>>& cell_paths,
                              const std::vector<double>& distance) {
  const std::size_t n = cell_paths.size();
  std::vector<double> u(n, NAN);
  double var_max = 0, dist_max = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (cell_paths[k].empty()) continue;
    var_max = std::max(var_max, variance[cell_paths[k].back()]);
    dist_max = std::max(dist_max, distance[k]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const auto& cells = cell_paths[k];
    if (cells.empty()) continue;
    const double goal_var = variance[cells.back()];
    switch (params.utility) {
      case Utility::kVariance:
        u[k] = goal_var;
        break;
      case Utility::kTradeOff:
        u[k] = params.alpha * (var_max > 0 ? goal_var / var_max : 0.0) -
               (1 - params.alpha) * (dist_max > 0 ? distance[k] / dist_max : 0.0);
        break;
      case Utility::kDiscounted: {
        double sum = 0, weight = 1;
        for (std::size_t r = 0; r < cells.size(); ++r) {  // r = 0 at the goal
          sum += weight * variance[cells[cells.size() - 1 - r]];
          weight *= params.delta;
          if (weight == 0) break;
        }
        u[k] = sum;
        break;
      }
    }
  }
  return u;
}

RoadmapPlan plan_roadmap(const CoverageGrid& g, const std::vector<double>& variance,
                         std::size_t start, const RoadmapParams& params, Rng& rng) {
  const std::size_t n = static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows);
  if (variance.size() != n || g.traversable.size() != n)
    throw std::invalid_argument("plan_roadmap: the variance and the grid differ in size");
  if (start >= n) throw std::invalid_argument("plan_roadmap: start outside the grid");
  RoadmapPlan plan;
  std::vector<double> weights(n, 0.0);
  for (std::size_t c = 0; c < n; ++c)
    if (g.traversable[c] && c != start && variance[c] > 0) weights[c] = variance[c];
  plan.nodes.push_back(start);
  for (auto c : maps::sample_without_replacement(weights, static_cast<std::size_t>(params.samples),
                                                 rng, true))
    plan.nodes.push_back(c);
  std::sort(plan.nodes.begin() + 1, plan.nodes.end());  // sampled cells in index order
  // The local planner: a breadth-first tree from every node; each node is joined to the nodes
  // within the radius and to its `neighbours` nearest (by path length), each pair once.
  const std::size_t n_nodes = plan.nodes.size();
  std::vector<GridTree> trees;
  for (auto c : plan.nodes) trees.push_back(grid_tree(g, c));
  std::vector<std::vector<char>> join(n_nodes, std::vector<char>(n_nodes, 0));
  for (std::size_t a = 0; a < n_nodes; ++a) {
    std::vector<std::size_t> order;
    for (std::size_t b = 0; b < n_nodes; ++b)
      if (b != a && trees[a].distance[plan.nodes[b]] != kUnreached) order.push_back(b);
    std::stable_sort(order.begin(), order.end(), [&](auto x, auto y) {
      return trees[a].distance[plan.nodes[x]] < trees[a].distance[plan.nodes[y]];
    });
    for (std::size_t r = 0; r < order.size(); ++r)
      if (static_cast<double>(trees[a].distance[plan.nodes[order[r]]]) <= params.connect_radius ||
          r < static_cast<std::size_t>(params.neighbours))
        join[std::min(a, order[r])][std::max(a, order[r])] = 1;
  }
  for (std::size_t a = 0; a < n_nodes; ++a)
    for (std::size_t b = a + 1; b < n_nodes; ++b)
      if (join[a][b])
        plan.edges.push_back({a, b, static_cast<double>(trees[a].distance[plan.nodes[b]])});
  const ShortestPaths sp = shortest_paths(n_nodes, plan.edges, 0);
  std::vector<std::vector<std::size_t>> cell_paths(n_nodes);
  for (std::size_t k = 1; k < n_nodes; ++k) {
    const auto route = sp.path_to(k);
    for (std::size_t r = 1; r < route.size(); ++r)
      for (auto c : trees[route[r - 1]].path_to(plan.nodes[route[r]])) cell_paths[k].push_back(c);
  }
  plan.utility = utilities(params, variance, cell_paths, sp.distance);
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < n_nodes; ++k)
    if (std::isfinite(plan.utility[k]) && plan.utility[k] > best)
      best = plan.utility[k], plan.goal = k;
  if (plan.goal == 0) return plan;
  plan.route = sp.path_to(plan.goal);
  plan.path = cell_paths[plan.goal];
  return plan;
}

}  // namespace tabletop::explore
