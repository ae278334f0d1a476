#pragma once
// The probabilistic roadmap of active exploration (thesis ch. 4.1.4): cells sampled by their
// predictive variance, connected to their neighbours within a radius by collision-free straight
// segments, Dijkstra's shortest paths from the arm, and the utility of every reachable sample
// as a goal; the path to the best goal, as tool cells to visit.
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
  double connect_radius = 10;  // [cells] neighbours joined by a straight segment
  Utility utility = Utility::kDiscounted;
  double alpha = 0.5;  // U2's weight of the variance
  double delta = 0.9;  // U3's discount per cell
};

struct RoadmapPlan {
  std::vector<std::size_t> nodes;   // tool cells; nodes[0] is the arm's
  std::vector<WeightedEdge> edges;  // between node indices, Euclidean length [cells]
  std::vector<double> utility;      // per node (NaN: the arm, or unreachable)
  std::size_t goal = 0;             // node index of the chosen goal (0: none reachable)
  std::vector<std::size_t> route;   // node indices from the arm to the goal
  std::vector<std::size_t> path;    // tool cells from the arm (excluded) to the goal
};

/// The tool cells of a straight segment between two cell centres, 4-connected (a corner
/// crossing steps along w first), `to` included and `from` not.
std::vector<std::size_t> line_cells(int cols, std::size_t from, std::size_t to);

/// The utility of every goal in `routes` (node paths from the arm) given the per-cell variance,
/// the route lengths and the roadmap's cells (exposed for tests).
std::vector<double> utilities(const RoadmapParams& params, const std::vector<double>& variance,
                              const std::vector<std::vector<std::size_t>>& cell_paths,
                              const std::vector<double>& distance);

/// Samples the roadmap (cells drawn without replacement with probability proportional to
/// `variance` among the traversable cells with variance > 0), connects it, and plans from tool
/// cell `start` to the goal of highest utility (ties: the earlier sample).
RoadmapPlan plan_roadmap(const CoverageGrid& g, const std::vector<double>& variance,
                         std::size_t start, const RoadmapParams& params, Rng& rng);

}  // namespace tabletop::explore
