#include "tabletop/segment/graph_cut.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <string>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

#include "tabletop/core/error.hpp"

namespace tabletop::segment {
namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_index_t, long,
                    boost::property<boost::vertex_color_t, boost::default_color_type,
                                    boost::property<boost::vertex_distance_t, long,
                                                    boost::property<boost::vertex_predecessor_t,
                                                                    Traits::edge_descriptor>>>>,
    boost::property<
        boost::edge_capacity_t, double,
        boost::property<boost::edge_residual_capacity_t, double,
                        boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

[[noreturn]] void fail_with(const std::string& what) { throw DataError("graph cut: " + what); }

// A residual capacity at or below this share of the largest capacity counts as saturated when
// collecting the source side (floating-point flows leave tiny remainders).
constexpr double kSaturatedShare = 1e-12;

// Source side of a minimum cut: the nodes reachable from the source over unsaturated edges.
std::vector<bool> reachable_from(const Graph& g, int source, double tolerance) {
  std::vector<bool> seen(boost::num_vertices(g), false);
  std::deque<int> queue{source};
  seen[source] = true;
  const auto residual = boost::get(boost::edge_residual_capacity, g);
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop_front();
    for (auto [e, end] = boost::out_edges(u, g); e != end; ++e) {
      const int v = static_cast<int>(boost::target(*e, g));
      if (!seen[v] && residual[*e] > tolerance) {
        seen[v] = true;
        queue.push_back(v);
      }
    }
  }
  return seen;
}

// Builds the min-cut graph of a binary energy: node i on the sink side <=> x_i = 1 (cutting
// s -> i costs the label-1 cost, i -> t the label-0 cost). Returns the constant offset of the
// energy not represented by cut edges.
double binary_edges(const BinaryEnergy& energy, int s, int t, std::vector<FlowEdge>& edges) {
  const int n = static_cast<int>(energy.unary.size());
  std::vector<double> c0(n), c1(n);  // cost of x_i = 0, 1 after reparametrisation
  for (int i = 0; i < n; ++i) {
    if (!(energy.unary[i].allFinite()))
      fail_with("node " + std::to_string(i) + " has a non-finite cost");
    c0[i] = energy.unary[i][0];
    c1[i] = energy.unary[i][1];
  }
  double constant = 0;
  for (const BinaryEnergy::Pair& p : energy.pairs) {
    if (!(p.i >= 0 && p.i < n && p.j >= 0 && p.j < n))
      fail_with("pair (" + std::to_string(p.i) + ", " + std::to_string(p.j) + ") is out of range");
    if (!(std::isfinite(p.e00) && std::isfinite(p.e01) && std::isfinite(p.e10) &&
          std::isfinite(p.e11)))
      fail_with("pair (" + std::to_string(p.i) + ", " + std::to_string(p.j) +
                ") has a non-finite cost");
    // E = e00 + (e10 - e00) x_i + (e11 - e10) x_j + (e01 + e10 - e00 - e11) (1 - x_i) x_j.
    const double w = p.e01 + p.e10 - p.e00 - p.e11;
    const double scale =
        std::max({std::abs(p.e00), std::abs(p.e01), std::abs(p.e10), std::abs(p.e11), 1.0});
    if (!(w >= -1e-12 * scale))
      fail_with("pair (" + std::to_string(p.i) + ", " + std::to_string(p.j) +
                ") is not submodular (e01 + e10 < e00 + e11)");
    constant += p.e00;
    c1[p.i] += p.e10 - p.e00;
    c1[p.j] += p.e11 - p.e10;
    // (1 - x_i) x_j: i on the source side, j on the sink side cuts the edge i -> j.
    if (p.i != p.j && w > 0) edges.push_back({p.i, p.j, w});
  }
  for (int i = 0; i < n; ++i) {
    const double m = std::min(c0[i], c1[i]);
    constant += m;
    if (c1[i] - m > 0) edges.push_back({s, i, c1[i] - m});  // cut when x_i = 1 (sink side)
    if (c0[i] - m > 0) edges.push_back({i, t, c0[i] - m});  // cut when x_i = 0 (source side)
  }
  return constant;
}

}  // namespace

MaxFlow max_flow(int nodes, const std::vector<FlowEdge>& edges, int source, int sink) {
  if (!(nodes >= 2))
    fail_with("a flow network needs at least 2 nodes, got " + std::to_string(nodes));
  if (!(source >= 0 && source < nodes && sink >= 0 && sink < nodes && source != sink))
    fail_with("source " + std::to_string(source) + " / sink " + std::to_string(sink) +
              " invalid for " + std::to_string(nodes) + " nodes");
  Graph g(static_cast<std::size_t>(nodes));
  auto capacity = boost::get(boost::edge_capacity, g);
  auto reverse = boost::get(boost::edge_reverse, g);
  double largest = 0;
  for (const FlowEdge& e : edges) {
    if (!(e.from >= 0 && e.from < nodes && e.to >= 0 && e.to < nodes))
      fail_with("edge (" + std::to_string(e.from) + ", " + std::to_string(e.to) +
                ") is out of range");
    if (!(std::isfinite(e.capacity) && e.capacity >= 0))
      fail_with("edge (" + std::to_string(e.from) + ", " + std::to_string(e.to) +
                ") has capacity " + std::to_string(e.capacity));
    if (e.from == e.to || e.capacity == 0) continue;
    const auto forward = boost::add_edge(e.from, e.to, g).first;
    const auto backward = boost::add_edge(e.to, e.from, g).first;
    capacity[forward] = e.capacity;
    capacity[backward] = 0;
    reverse[forward] = backward;
    reverse[backward] = forward;
    largest = std::max(largest, e.capacity);
  }
  MaxFlow out;
  out.value = boost::boykov_kolmogorov_max_flow(g, source, sink);
  out.source_side = reachable_from(g, source, kSaturatedShare * largest);
  return out;
}

double BinaryEnergy::evaluate(const std::vector<int>& labels) const {
  double e = 0;
  for (std::size_t i = 0; i < unary.size(); ++i) e += unary[i][labels[i]];
  for (const Pair& p : pairs) {
    const int a = labels[p.i], b = labels[p.j];
    e += a == 0 ? (b == 0 ? p.e00 : p.e01) : (b == 0 ? p.e10 : p.e11);
  }
  return e;
}

BinaryMinimum minimize_binary(const BinaryEnergy& energy) {
  const int n = static_cast<int>(energy.unary.size());
  BinaryMinimum out;
  if (n == 0) return out;
  std::vector<FlowEdge> edges;
  const int s = n, t = n + 1;
  binary_edges(energy, s, t, edges);
  const MaxFlow flow = max_flow(n + 2, edges, s, t);
  out.labels.resize(n);
  for (int i = 0; i < n; ++i) out.labels[i] = flow.source_side[i] ? 0 : 1;
  out.energy = energy.evaluate(out.labels);
  return out;
}

double PottsEnergy::evaluate(const std::vector<int>& labels) const {
  double e = 0;
  for (int i = 0; i < unary.rows(); ++i) e += unary(i, labels[i]);
  for (const Edge& edge : edges) {
    if (labels[edge.a] != labels[edge.b]) e += edge.weight;
  }
  return e;
}

namespace {

void check_potts(const PottsEnergy& energy, const std::vector<int>& initial, int max_sweeps) {
  const int n = static_cast<int>(energy.unary.rows());
  const int k = static_cast<int>(energy.unary.cols());
  if (!(k >= 1)) fail_with("a Potts energy needs at least one label");
  if (!(static_cast<int>(initial.size()) == n))
    fail_with(std::to_string(initial.size()) + " initial labels for " + std::to_string(n) +
              " nodes");
  if (!(energy.unary.allFinite())) fail_with("a unary cost is not finite");
  if (!(max_sweeps >= 1))
    fail_with("max_sweeps = " + std::to_string(max_sweeps) + " must be at least 1");
  for (int i = 0; i < n; ++i) {
    if (!(initial[i] >= 0 && initial[i] < k))
      fail_with("initial label " + std::to_string(initial[i]) + " of node " + std::to_string(i) +
                " is not in [0, " + std::to_string(k) + ")");
  }
  for (const PottsEnergy::Edge& e : energy.edges) {
    if (!(e.a >= 0 && e.a < n && e.b >= 0 && e.b < n))
      fail_with("edge (" + std::to_string(e.a) + ", " + std::to_string(e.b) + ") is out of range");
    if (!(std::isfinite(e.weight) && e.weight >= 0))
      fail_with("edge (" + std::to_string(e.a) + ", " + std::to_string(e.b) + ") has weight " +
                std::to_string(e.weight));
  }
}

// The binary energy of expanding `alpha` from `labels`: x_i = 1 moves node i to alpha.
BinaryEnergy expansion_energy(const PottsEnergy& energy, const std::vector<int>& labels,
                              int alpha) {
  BinaryEnergy b;
  const int n = static_cast<int>(labels.size());
  b.unary.resize(n);
  for (int i = 0; i < n; ++i) {
    b.unary[i] = {energy.unary(i, labels[i]), energy.unary(i, alpha)};
  }
  b.pairs.reserve(energy.edges.size());
  for (const PottsEnergy::Edge& e : energy.edges) {
    const int la = labels[e.a], lb = labels[e.b];
    const double w = e.weight;
    b.pairs.push_back(
        {e.a, e.b, la != lb ? w : 0.0, la != alpha ? w : 0.0, alpha != lb ? w : 0.0, 0.0});
  }
  return b;
}

}  // namespace

ExpansionResult minimize_potts(const PottsEnergy& energy, const std::vector<int>& initial,
                               int max_sweeps) {
  check_potts(energy, initial, max_sweeps);
  const int n = static_cast<int>(energy.unary.rows());
  const int k = static_cast<int>(energy.unary.cols());
  ExpansionResult out;
  out.labels = initial;
  out.energy = energy.evaluate(out.labels);
  if (k == 1 || n == 0) {
    out.converged = true;
    return out;
  }
  if (k == 2) {
    BinaryEnergy b;
    b.unary.resize(n);
    for (int i = 0; i < n; ++i) b.unary[i] = {energy.unary(i, 0), energy.unary(i, 1)};
    for (const PottsEnergy::Edge& e : energy.edges) {
      b.pairs.push_back({e.a, e.b, 0.0, e.weight, e.weight, 0.0});
    }
    BinaryMinimum m = minimize_binary(b);
    out.labels = std::move(m.labels);
    out.energy = energy.evaluate(out.labels);
    out.sweeps = 1;
    out.converged = true;
    return out;
  }
  while (out.sweeps < max_sweeps) {
    ++out.sweeps;
    const double before = out.energy;
    for (int alpha = 0; alpha < k; ++alpha) {
      const BinaryMinimum move = minimize_binary(expansion_energy(energy, out.labels, alpha));
      std::vector<int> next = out.labels;
      for (int i = 0; i < n; ++i) {
        if (move.labels[i] == 1) next[i] = alpha;
      }
      const double e = energy.evaluate(next);
      if (e < out.energy) {
        out.labels = std::move(next);
        out.energy = e;
      }
    }
    if (before - out.energy <= 1e-12 * std::max(1.0, std::abs(before))) {
      out.converged = true;
      break;
    }
  }
  return out;
}

}  // namespace tabletop::segment
