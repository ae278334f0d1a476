#pragma once
// Spanning-tree coverage (Gabriely & Rimon 2001) of the unknown part of a table-top grid, with a
// tool of one cell: coarse cells of 2 x 2 tool cells over the unknown area, Prim's minimum
// spanning tree of their 4-neighbour graph, and the counter-clockwise circumnavigation of the
// tree on the tool-cell grid, which visits every tool cell of the tree's coarse cells exactly
// once and returns to where it began.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace tabletop::explore {

/// What a planner knows of the table: which cells the tool may enter (not known to be
/// occupied) and which it has no evidence for yet. Index = v * cols + w.
struct CoverageGrid {
  int cols = 0, rows = 0;
  std::vector<std::uint8_t> traversable, unknown;
  std::size_t index(int w, int v) const { return static_cast<std::size_t>(v) * cols + w; }
};

/// The tool cells from `from` to `to` along a shortest 4-connected path through traversable
/// cells (breadth first), `to` included and `from` not; empty when unreachable or equal.
std::vector<std::size_t> grid_path(const CoverageGrid& g, std::size_t from, std::size_t to);

/// Breadth-first distances [cells] from `from` over traversable cells (SIZE_MAX: unreachable)
/// and the predecessor of every reached cell: a shortest-path tree.
struct GridTree {
  std::size_t root = 0;
  std::vector<std::size_t> distance, predecessor;
  /// The cells from the root (excluded) to `to` (included); empty when unreachable.
  std::vector<std::size_t> path_to(std::size_t to) const;
};
GridTree grid_tree(const CoverageGrid& g, std::size_t from);

struct StcPlan {
  /// The tool cells to visit in order: the transit from the start to the tree (when the start
  /// is not in it), then the whole circumnavigation back to the tree's entry cell.
  std::vector<std::size_t> path;
  /// The spanning tree: coarse cells (index j * coarse_cols + i) and edges between them.
  int coarse_cols = 0, coarse_rows = 0;
  std::vector<std::size_t> coarse_cells;
  std::vector<std::pair<std::size_t, std::size_t>> tree_edges;
  std::size_t entry = 0;  // the tool cell where the circumnavigation begins and ends
};

/// Plans spanning-tree coverage from tool cell `start`: the coarse cells whose four tool cells
/// are all traversable and at least one unknown make the graph; the tree spans the component
/// nearest the start (by grid path). Empty path when no such coarse cell is reachable.
StcPlan plan_stc(const CoverageGrid& g, std::size_t start);

}  // namespace tabletop::explore
