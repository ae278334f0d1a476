#pragma once
// Energy minimisation by graph cuts (Boykov & Kolmogorov 2004, through Boost.Graph's
// boykov_kolmogorov_max_flow): the s-t max flow / min cut itself, exact minimisation of a binary
// energy with submodular pairwise terms (Kolmogorov & Zabih 2004's construction), and
// alpha-expansion (Boykov, Veksler & Zabih 2001) for more than two labels under a Potts
// smoothness term.
#include <vector>

#include <Eigen/Core>

namespace tabletop::segment {

/// A directed edge with a non-negative capacity.
struct FlowEdge {
  int from = 0, to = 0;
  double capacity = 0;
};

struct MaxFlow {
  double value = 0;               // the maximum flow = the minimum cut's capacity
  std::vector<bool> source_side;  // per node: on the source side of a minimum cut
};

/// The maximum s-t flow of the graph on `nodes` nodes. Parallel edges add up; an edge from a
/// node to itself is ignored. Throws tabletop::DataError for a node out of range, s == t, or a
/// negative or non-finite capacity.
MaxFlow max_flow(int nodes, const std::vector<FlowEdge>& edges, int source, int sink);

/// E(x) = sum_i unary_i(x_i) + sum_pairs E_ij(x_i, x_j) over x in {0, 1}^n.
struct BinaryEnergy {
  std::vector<Eigen::Vector2d> unary;  // per node: the cost of label 0 and of label 1
  struct Pair {
    int i = 0, j = 0;
    double e00 = 0, e01 = 0, e10 = 0, e11 = 0;  // E_ij(x_i, x_j)
  };
  std::vector<Pair> pairs;
  /// The energy of a labelling (0 / 1 per node).
  double evaluate(const std::vector<int>& labels) const;
};

struct BinaryMinimum {
  std::vector<int> labels;  // 0 / 1 per node
  double energy = 0;        // E(labels)
};

/// The exact minimiser of a binary energy whose pairs are all submodular (e01 + e10 >= e00 + e11,
/// up to 1e-12 relative): one min cut. Ties between equal-energy labellings are broken by the
/// cut (label 0 = source side). Throws tabletop::DataError for a non-submodular pair, a node out
/// of range or a non-finite cost.
BinaryMinimum minimize_binary(const BinaryEnergy& energy);

/// A multi-label energy with Potts smoothness:
///   E(l) = sum_i unary(i, l_i) + sum_edges weight * [l_a != l_b].
struct PottsEnergy {
  Eigen::MatrixXd unary;  // nodes x labels
  struct Edge {
    int a = 0, b = 0;
    double weight = 0;  // >= 0
  };
  std::vector<Edge> edges;
  double evaluate(const std::vector<int>& labels) const;
};

struct ExpansionResult {
  std::vector<int> labels;
  double energy = 0;
  int sweeps = 0;          // passes over all labels made
  bool converged = false;  // the last sweep changed no label
};

/// Minimises a Potts energy from `initial` labels: with two labels exactly by one binary cut
/// (sweeps = 1, converged = true); with more, by alpha-expansion moves over the labels in order,
/// sweeping until a whole sweep lowers the energy by no more than 1e-12 relative, at most
/// max_sweeps times. Each accepted move never raises the energy. Throws tabletop::DataError for
/// mismatched sizes, labels out of range, negative weights, non-finite costs or max_sweeps < 1.
ExpansionResult minimize_potts(const PottsEnergy& energy, const std::vector<int>& initial,
                               int max_sweeps);

}  // namespace tabletop::segment
