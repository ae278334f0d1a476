#pragma once
// The two graph algorithms the planners need, on plain edge lists (Boost.Graph behind them):
// Prim's minimum spanning tree (spanning-tree coverage) and Dijkstra's shortest paths (the
// probabilistic roadmap).
#include <cstddef>
#include <limits>
#include <vector>

namespace tabletop::explore {

struct WeightedEdge {
  std::size_t a = 0, b = 0;
  double weight = 1.0;  // >= 0
};

struct SpanningTree {
  /// parent[v] of every vertex reached from the root (the root's parent is itself); vertices
  /// not connected to the root have parent kNone.
  std::vector<std::size_t> parent;
  double weight = 0;      // total weight of the tree's edges
  std::size_t edges = 0;  // edges in the tree (reached vertices - 1)
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
};
/// Prim's minimum spanning tree of the component of `root` in an undirected graph of
/// `vertices` vertices. std::invalid_argument for an edge to a vertex that does not exist or a
/// negative weight.
SpanningTree minimum_spanning_tree(std::size_t vertices, const std::vector<WeightedEdge>& edges,
                                   std::size_t root);

struct ShortestPaths {
  std::vector<double> distance;          // infinity where unreachable
  std::vector<std::size_t> predecessor;  // predecessor[v] on a shortest path; v itself at the
                                         // source and where unreachable
  /// The vertices from the source to `target` (empty when unreachable).
  std::vector<std::size_t> path_to(std::size_t target) const;
};
/// Dijkstra's shortest paths from `source` in an undirected graph; errors as above.
ShortestPaths shortest_paths(std::size_t vertices, const std::vector<WeightedEdge>& edges,
                             std::size_t source);

}  // namespace tabletop::explore
