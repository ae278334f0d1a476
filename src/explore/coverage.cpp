#include "tabletop/explore/coverage.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

#include "tabletop/explore/graphs.hpp"

namespace tabletop::explore {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// Breadth-first distances (and predecessors) from `from` over traversable cells.
std::vector<std::size_t> bfs(const CoverageGrid& g, std::size_t from,
                             std::vector<std::size_t>* pred) {
  const std::size_t n = static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows);
  std::vector<std::size_t> dist(n, kNone);
  if (pred) pred->assign(n, kNone);
  std::deque<std::size_t> queue{from};
  dist[from] = 0;
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    const int w = static_cast<int>(c % g.cols), v = static_cast<int>(c / g.cols);
    const int dw[4] = {1, 0, -1, 0}, dv[4] = {0, 1, 0, -1};
    for (int k = 0; k < 4; ++k) {
      const int nw = w + dw[k], nv = v + dv[k];
      if (nw < 0 || nv < 0 || nw >= g.cols || nv >= g.rows) continue;
      const std::size_t nc = g.index(nw, nv);
      if (!g.traversable[nc] || dist[nc] != kNone) continue;
      dist[nc] = dist[c] + 1;
      if (pred) (*pred)[nc] = c;
      queue.push_back(nc);
    }
  }
  return dist;
}

void check(const CoverageGrid& g, std::size_t start, const char* who) {
  const std::size_t n = static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows);
  if (g.cols < 1 || g.rows < 1 || g.traversable.size() != n || g.unknown.size() != n)
    throw std::invalid_argument(std::string(who) + ": grid masks do not match its size");
  if (start >= n) throw std::invalid_argument(std::string(who) + ": start outside the grid");
}

// The corners of a coarse cell in counter-clockwise order, as tool-cell offsets.
enum Corner { kSW = 0, kSE = 1, kNE = 2, kNW = 3 };
constexpr int kCornerDw[4] = {0, 1, 1, 0};
constexpr int kCornerDv[4] = {0, 0, 1, 1};

}  // namespace

GridTree grid_tree(const CoverageGrid& g, std::size_t from) {
  check(g, from, "grid_tree");
  GridTree t;
  t.root = from;
  t.distance = bfs(g, from, &t.predecessor);
  return t;
}

std::vector<std::size_t> GridTree::path_to(std::size_t to) const {
  if (to >= distance.size() || distance[to] == kNone || to == root) return {};
  std::vector<std::size_t> path{to};
  while (predecessor[path.back()] != root) path.push_back(predecessor[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<std::size_t> grid_path(const CoverageGrid& g, std::size_t from, std::size_t to) {
  return grid_tree(g, from).path_to(to);
}

StcPlan plan_stc(const CoverageGrid& g, std::size_t start) {
  check(g, start, "plan_stc");
  StcPlan plan;
  plan.coarse_cols = g.cols / 2;
  plan.coarse_rows = g.rows / 2;
  const auto cc = static_cast<std::size_t>(plan.coarse_cols);
  const std::size_t n_coarse = cc * static_cast<std::size_t>(plan.coarse_rows);
  auto tool = [&](std::size_t coarse, int corner) {
    const int i = static_cast<int>(coarse % cc), j = static_cast<int>(coarse / cc);
    return g.index(2 * i + kCornerDw[corner], 2 * j + kCornerDv[corner]);
  };
  std::vector<std::uint8_t> in_graph(n_coarse, 0);
  for (std::size_t c = 0; c < n_coarse; ++c) {
    bool all = true, any = false;
    for (int k = 0; k < 4; ++k)
      all = all && g.traversable[tool(c, k)], any = any || g.unknown[tool(c, k)];
    in_graph[c] = all && any;
  }
  // The root: the coarse cell with a tool cell nearest the start.
  const auto dist = bfs(g, start, nullptr);
  std::size_t root = kNone, best = kNone;
  for (std::size_t c = 0; c < n_coarse; ++c)
    if (in_graph[c])
      for (int k = 0; k < 4; ++k)
        if (dist[tool(c, k)] < best) best = dist[tool(c, k)], root = c, plan.entry = tool(c, k);
  if (root == kNone) return plan;
  std::vector<WeightedEdge> edges;
  for (std::size_t c = 0; c < n_coarse; ++c) {
    if (!in_graph[c]) continue;
    const std::size_t i = c % cc, j = c / cc;
    if (i + 1 < cc && in_graph[c + 1]) edges.push_back({c, c + 1, 1.0});
    if (j + 1 < static_cast<std::size_t>(plan.coarse_rows) && in_graph[c + cc])
      edges.push_back({c, c + cc, 1.0});
  }
  const SpanningTree tree = minimum_spanning_tree(n_coarse, edges, root);
  // Tree adjacency: per coarse cell, whether it has a tree edge to the S, E, N, W neighbour.
  std::vector<std::array<bool, 4>> link(n_coarse, {false, false, false, false});
  for (std::size_t c = 0; c < n_coarse; ++c) {
    if (tree.parent[c] == SpanningTree::kNone) continue;
    plan.coarse_cells.push_back(c);
    const std::size_t p = tree.parent[c];
    if (p == c) continue;
    plan.tree_edges.emplace_back(p, c);
    const auto side = [&](std::size_t from, std::size_t to) {
      return to + cc == from ? 0 : to == from + 1 ? 1 : to == from + cc ? 2 : 3;  // S E N W
    };
    link[c][static_cast<std::size_t>(side(c, p))] = true;
    link[p][static_cast<std::size_t>(side(p, c))] = true;
  }
  // The successor of a corner: the next corner counter-clockwise in its coarse cell, unless a
  // tree edge leaves that side, in which case the path crosses into the neighbour (the tree
  // stays on the left).
  const long long neighbour_offset[4] = {-static_cast<long long>(cc), 1, static_cast<long long>(cc),
                                         -1};
  const int enter_corner[4] = {kNW, kSW, kSE, kNE};  // entering the S, E, N, W neighbour
  auto next = [&](std::size_t c, int corner) -> std::pair<std::size_t, int> {
    if (link[c][static_cast<std::size_t>(corner)])  // corner k's side: SW->S, SE->E, NE->N, NW->W
      return {static_cast<std::size_t>(static_cast<long long>(c) + neighbour_offset[corner]),
              enter_corner[corner]};
    return {c, (corner + 1) % 4};
  };
  // Transit to the entry, then around the tree back to it.
  plan.path = grid_path(g, start, plan.entry);
  int corner = 0;
  for (int k = 0; k < 4; ++k)
    if (tool(root, k) == plan.entry) corner = k;
  std::pair<std::size_t, int> at{root, corner};
  do {
    at = next(at.first, at.second);
    plan.path.push_back(tool(at.first, at.second));
  } while (!(at.first == root && at.second == corner));
  return plan;
}

}  // namespace tabletop::explore
