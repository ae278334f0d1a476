#include "grid_predict.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "tabletop/gp/linalg.hpp"
#include "tabletop/gp/profile.hpp"

namespace tabletop::gp::detail {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// The distinct values of one coordinate (ascending) and each point's position among them.
struct Axis {
  VectorXd values;
  std::vector<Index> index;
};

std::optional<Axis> axis_of(const MatrixXd& points, Index d) {
  std::vector<double> v(static_cast<std::size_t>(points.rows()));
  for (Index i = 0; i < points.rows(); ++i) {
    v[static_cast<std::size_t>(i)] = points(i, d);
    if (!std::isfinite(v[static_cast<std::size_t>(i)])) return std::nullopt;
  }
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  Axis a;
  a.values = Eigen::Map<const VectorXd>(v.data(), static_cast<Index>(v.size()));
  a.index.resize(static_cast<std::size_t>(points.rows()));
  for (Index i = 0; i < points.rows(); ++i)
    a.index[static_cast<std::size_t>(i)] =
        std::lower_bound(v.begin(), v.end(), points(i, d)) - v.begin();
  return a;
}

// Flops of the grid way when the training points are grouped by their value on axis g (the
// other axis o): L's inverse, the groups' products (2 n^2 n_o in all) and the contraction with
// the g-factor (2 n n_o c_g n_g).
double grid_flops(double n, double groups, double n_g, double n_o) {
  return n * n * n / 3.0 + 2.0 * n * n * n_o + 2.0 * n * n_o * groups * n_g;
}

// Numbers in a block of P or v: 8 MB each, so that a block is written and read in the cache,
// not through memory. tabletop_bench_gpc, fixed hyperparameters, fit + predict after the first
// repetition: 0.100 s with 0.5 MB blocks, 0.094 s at 2 MB, 0.089 s at 8 MB, 0.091 s at 32 MB;
// the first repetition (fresh memory) 0.109 s at 8 MB and 0.135 s at 32 MB.
constexpr Index kBlockNumbers = Index{1} << 20;

}  // namespace

std::optional<GridTerms> grid_terms(const Kernel& kernel, const MatrixXd& x, const VectorXd& a,
                                    const VectorXd& s, const MatrixXd& l, const MatrixXd& x_star) {
  const Index n = x.rows(), m = x_star.rows();
  if (!kernel.separable() || x.cols() != 2 || x_star.cols() != 2 || n == 0 || m == 0 ||
      l.rows() != n || l.cols() != n || a.size() != n || s.size() != n)
    return std::nullopt;  // (sizes that do not agree are left to the direct way, as before)
  std::optional<Axis> test[2] = {axis_of(x_star, 0), axis_of(x_star, 1)};
  std::optional<Axis> train[2] = {axis_of(x, 0), axis_of(x, 1)};
  if (!test[0] || !test[1] || !train[0] || !train[1]) return std::nullopt;
  const double nd = static_cast<double>(n);
  double flops[2];
  for (int g = 0; g < 2; ++g)
    flops[g] = grid_flops(nd, static_cast<double>(train[g]->values.size()),
                          static_cast<double>(test[g]->values.size()),
                          static_cast<double>(test[1 - g]->values.size()));
  const int g = flops[0] <= flops[1] ? 0 : 1, o = 1 - g;
  const Axis &tg = *test[g], &to = *test[o], &cg = *train[g];
  const Index ng = tg.values.size(), no = to.values.size(), groups = cg.values.size();
  // The direct way's cost in flops of dense algebra: the solve's n^2 per test point and the n
  // kernel entries of each, one entry (its distance and exponential) taking about the time of
  // 400 flops at OpenBLAS's rate here (tabletop_bench_gpc: 60-100 M entries/s against 37-41
  // GFLOP/s). The grid way must take under half of that.
  const double direct = nd * static_cast<double>(m) * (nd + 400.0);
  if (flops[g] >= 0.5 * direct) return std::nullopt;

  GridTerms out;
  out.flops = flops[g];
  MatrixXd kg, ko, kg_train;  // groups x n_g, n x n_o, n x n_g
  {
    const ProfileTimer timer(&LaplaceProfile::predict_kernel_s);
    kg = kernel.axis_cross(cg.values, tg.values, g);
    ko = kernel.axis_cross(x.col(o), to.values, o);
    kg_train.resize(n, ng);
    for (Index i = 0; i < n; ++i) kg_train.row(i) = kg.row(cg.index[static_cast<std::size_t>(i)]);
    if (LaplaceProfile* prof = laplace_profile()) prof->kernel_entries += kg.size() + ko.size();
  }
  // mean(t_g, t_o) = sum_i a_i kg(x_i, t_g) ko(x_i, t_o).
  const MatrixXd mean_grid = multiply(kg_train, true, a.asDiagonal() * ko, false);  // n_g x n_o
  const ProfileTimer timer(&LaplaceProfile::predict_solve_s);

  // M = L^-1 diag(s), its columns ordered by the training points' group on axis g.
  MatrixXd m_inv = inverse_lower(l);
  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Index i, Index j) {
    return cg.index[static_cast<std::size_t>(i)] < cg.index[static_cast<std::size_t>(j)];
  });
  MatrixXd mp(n, n), kop(n, no);
  for (Index k = 0; k < n; ++k) {
    const Index i = order[static_cast<std::size_t>(k)];
    mp.col(k) = m_inv.col(i) * s(i);
    kop.row(k) = ko.row(i);
  }
  m_inv.resize(0, 0);
  // The training points of group c are columns group_start[c] .. group_start[c + 1] - 1 of mp
  // (every group has one at least: the groups are the training points' own values).
  std::vector<Index> group_start(static_cast<std::size_t>(groups) + 1, n);
  for (Index k = n; k-- > 0;)
    group_start[static_cast<std::size_t>(
        cg.index[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])])] = k;
  // A few t_o at a time, so that the block's numbers stay in the cache:
  //   P(j + n b, c) = sum_{i in group c} M(j, i) ko(x_i, t_o + b)  (one product per group),
  //   v(j + n b, t_g) = sum_c P(j + n b, c) kg(c, t_g),
  // and the reduction is the sum over j of v^2.
  MatrixXd reduction(ng, no);
  const Index per_block =
      std::max<Index>(1, kBlockNumbers / std::max<Index>(1, n * std::max(ng, groups)));
  MatrixXd p, v;
  for (Index b0 = 0; b0 < no; b0 += per_block) {
    const Index nb = std::min(per_block, no - b0);
    p.resize(n * nb, groups);
    v.resize(n * nb, ng);
    for (Index c = 0; c < groups; ++c) {
      const Index k = group_start[static_cast<std::size_t>(c)];
      const Index cnt = group_start[static_cast<std::size_t>(c) + 1] - k;
      Eigen::Map<MatrixXd> pc(p.col(c).data(), n, nb);
      multiply_into(mp.middleCols(k, cnt), false, kop.block(k, b0, cnt, nb), false, pc);
    }
    multiply_into(p, false, kg, false, v);
    for (Index t = 0; t < ng; ++t)
      for (Index b = 0; b < nb; ++b)
        reduction(t, b0 + b) = v.col(t).segment(n * b, n).squaredNorm();
  }
  out.mean.resize(m);
  out.reduction.resize(m);
  for (Index i = 0; i < m; ++i) {
    const Index ig = tg.index[static_cast<std::size_t>(i)],
                io = to.index[static_cast<std::size_t>(i)];
    out.mean(i) = mean_grid(ig, io);
    out.reduction(i) = reduction(ig, io);
  }
  return out;
}

}  // namespace tabletop::gp::detail
