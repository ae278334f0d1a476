#include "tabletop/explore/roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tabletop/maps/training_samples.hpp"

namespace tabletop::explore {

std::vector<std::size_t> line_cells(int cols, std::size_t from, std::size_t to) {
  int w = static_cast<int>(from % cols), v = static_cast<int>(from / cols);
  const int w1 = static_cast<int>(to % cols), v1 = static_cast<int>(to / cols);
  const int sw = w1 > w ? 1 : -1, sv = v1 > v ? 1 : -1;
  const double dw = std::abs(w1 - w), dv = std::abs(v1 - v);
  // Amanatides & Woo between the cell centres: the parameter t at which the segment crosses the
  // next vertical (w) and horizontal (v) cell border.
  double t_w = dw > 0 ? 0.5 / dw : INFINITY, t_v = dv > 0 ? 0.5 / dv : INFINITY;
  const double step_w = dw > 0 ? 1.0 / dw : INFINITY, step_v = dv > 0 ? 1.0 / dv : INFINITY;
  std::vector<std::size_t> cells;
  while (w != w1 || v != v1) {
    if (t_w <= t_v) {
      w += sw, t_w += step_w;
    } else {
      v += sv, t_v += step_v;
    }
    cells.push_back(static_cast<std::size_t>(v) * cols + w);
  }
  return cells;
}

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
  // Edges: node pairs within the radius whose segment crosses traversable cells only.
  auto xy = [&](std::size_t c) {
    return std::pair<double, double>(static_cast<double>(c % g.cols),
                                     static_cast<double>(c / g.cols));
  };
  for (std::size_t a = 0; a < plan.nodes.size(); ++a)
    for (std::size_t b = a + 1; b < plan.nodes.size(); ++b) {
      const auto [xa, ya] = xy(plan.nodes[a]);
      const auto [xb, yb] = xy(plan.nodes[b]);
      const double len = std::hypot(xb - xa, yb - ya);
      if (len > params.connect_radius) continue;
      bool free = true;
      for (auto c : line_cells(g.cols, plan.nodes[a], plan.nodes[b]))
        free = free && g.traversable[c];
      if (free) plan.edges.push_back({a, b, len});
    }
  const ShortestPaths sp = shortest_paths(plan.nodes.size(), plan.edges, 0);
  std::vector<std::vector<std::size_t>> cell_paths(plan.nodes.size());
  for (std::size_t k = 1; k < plan.nodes.size(); ++k) {
    const auto route = sp.path_to(k);
    for (std::size_t r = 1; r < route.size(); ++r)
      for (auto c : line_cells(g.cols, plan.nodes[route[r - 1]], plan.nodes[route[r]]))
        cell_paths[k].push_back(c);
  }
  plan.utility = utilities(params, variance, cell_paths, sp.distance);
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < plan.nodes.size(); ++k)
    if (std::isfinite(plan.utility[k]) && plan.utility[k] > best)
      best = plan.utility[k], plan.goal = k;
  if (plan.goal == 0) return plan;
  plan.route = sp.path_to(plan.goal);
  plan.path = cell_paths[plan.goal];
  return plan;
}

}  // namespace tabletop::explore
