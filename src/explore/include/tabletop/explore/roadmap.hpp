#pragma once
// The probabilistic roadmap of active exploration (thesis ch. 4.1.4): cells sampled by their
// predictive variance, each joined to its neighbours by the local planner (a shortest
// 4-connected path over traversable cells, so obstacles are walked around), Dijkstra's shortest
// paths over the roadmap from the arm, and the utility of every reachable sample as a goal; the
// path to the best goal, as tool cells to visit.
#include <cstddef>
#include <string>
#include <vector>

#include "tabletop/core/rng.hpp"
#include "tabletop/explore/coverage.hpp"
#include "tabletop/explore/graphs.hpp"

namespace tabletop::explore {

enum class Utility {
  kVariance,    // U1: the goal's predictive variance (eq. 4.22-4.23)
  kTradeOff,    // U2: alpha * variance - (1 - alpha) * distance, both scaled to [0, 1] (eq. 4.24)
  kDiscounted,  // U3: sum over the path's cells of delta^r * variance, r counted back from the
                // goal (r = 0 at the goal) (eq. 4.25)
};

struct RoadmapParams {
  int samples = 100;           // roadmap nodes besides the arm
  double connect_radius = 10;  // [cells of path] neighbours joined by the local planner ...
  int neighbours = 6;          // ... and each node's this many nearest, however far
  Utility utility = Utility::kDiscounted;
  double alpha = 0.5;  // U2's weight of the variance
  double delta = 0.9;  // U3's discount per cell
};

struct RoadmapPlan {
  std::vector<std::size_t> nodes;   // tool cells; nodes[0] is the arm's
  std::vector<WeightedEdge> edges;  // between node indices, path length [cells]
  std::vector<double> utility;      // per node (NaN: the arm, or unreachable)
  std::size_t goal = 0;             // node index of the chosen goal (0: none reachable)
  std::vector<std::size_t> route;   // node indices from the arm to the goal
  std::vector<std::size_t> path;    // tool cells from the arm (excluded) to the goal
};

/// The utility of every goal in `routes` (node paths from the arm) given the per-cell variance,
/// the route lengths and the roadmap's cells (exposed for tests).
std::vector<double> utilities(const RoadmapParams& params, const std::vector<double>& variance,
                              const std::vector<std::vector<std::size_t>>& cell_paths,
                              const std::vector<double>& distance);

/// Samples the roadmap (cells drawn without replacement with probability proportional to
/// `variance` among the traversable cells with variance > 0), joins every node to the nodes
/// within the radius and to its nearest ones (by path length), and plans from tool cell `start`
/// to the goal of highest utility (ties: the earlier sample).
RoadmapPlan plan_roadmap(const CoverageGrid& g, const std::vector<double>& variance,
                         std::size_t start, const RoadmapParams& params, Rng& rng);

}  // namespace tabletop::explore
