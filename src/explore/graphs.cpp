#include "tabletop/explore/graphs.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/prim_minimum_spanning_tree.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tabletop::explore {
namespace {

using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

Graph make_graph(std::size_t vertices, const std::vector<WeightedEdge>& edges, std::size_t root,
                 const char* who) {
  if (root >= vertices)
    throw std::invalid_argument(std::string(who) + ": vertex " + std::to_string(root) + " of " +
                                std::to_string(vertices));
  Graph g(vertices);
  for (const auto& e : edges) {
    if (e.a >= vertices || e.b >= vertices)
      throw std::invalid_argument(std::string(who) + ": an edge to vertex " +
                                  std::to_string(std::max(e.a, e.b)) + " of " +
                                  std::to_string(vertices));
    if (!(e.weight >= 0) || !std::isfinite(e.weight))
      throw std::invalid_argument(std::string(who) + ": an edge weight of " +
                                  std::to_string(e.weight));
    boost::add_edge(e.a, e.b, e.weight, g);
  }
  return g;
}

}  // namespace

SpanningTree minimum_spanning_tree(std::size_t vertices, const std::vector<WeightedEdge>& edges,
                                   std::size_t root) {
  const Graph g = make_graph(vertices, edges, root, "minimum_spanning_tree");
  std::vector<std::size_t> pred(vertices);
  std::vector<double> dist(vertices);
  boost::prim_minimum_spanning_tree(
      g, boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, g)),
      boost::root_vertex(root).distance_map(
          boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, g))));
  SpanningTree t;
  t.parent.assign(vertices, SpanningTree::kNone);
  for (std::size_t v = 0; v < vertices; ++v) {
    if (v == root) {
      t.parent[v] = v;
    } else if (pred[v] != v) {  // Boost leaves unreached vertices their own predecessor
      t.parent[v] = pred[v];
      t.weight += dist[v];  // Prim's distance map holds the weight of the edge to the parent
      ++t.edges;
    }
  }
  return t;
}

ShortestPaths shortest_paths(std::size_t vertices, const std::vector<WeightedEdge>& edges,
                             std::size_t source) {
  const Graph g = make_graph(vertices, edges, source, "shortest_paths");
  ShortestPaths sp;
  sp.distance.assign(vertices, 0.0);
  sp.predecessor.assign(vertices, 0);
  boost::dijkstra_shortest_paths(
      g, source,
      boost::predecessor_map(boost::make_iterator_property_map(sp.predecessor.begin(),
                                                               boost::get(boost::vertex_index, g)))
          .distance_map(boost::make_iterator_property_map(sp.distance.begin(),
                                                          boost::get(boost::vertex_index, g))));
  for (auto& d : sp.distance)
    if (d == std::numeric_limits<double>::max()) d = std::numeric_limits<double>::infinity();
  return sp;
}

std::vector<std::size_t> ShortestPaths::path_to(std::size_t target) const {
  if (target >= distance.size() || !std::isfinite(distance[target])) return {};
  std::vector<std::size_t> path{target};
  while (predecessor[path.back()] != path.back()) path.push_back(predecessor[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace tabletop::explore
