#include "tabletop/gp/grid_regression.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "jitter.hpp"
#include "tabletop/gp/linalg.hpp"

namespace tabletop::gp {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kLog2Pi = 1.8378770664093454836;
constexpr const char* kFn = "grid_gp_regression";

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void require_positive(const char* field, double v) {
  if (!(std::isfinite(v) && v > 0))
    throw std::invalid_argument(std::string(kFn) + ": " + field + " must be finite and > 0, got " +
                                num(v));
}

void require_axis(const char* field, const VectorXd& v) {
  if (v.size() < 1) throw std::invalid_argument(std::string(kFn) + ": " + field + " is empty");
  if (!v.allFinite())
    throw std::invalid_argument(std::string(kFn) + ": " + field + " has non-finite entries");
}

// scale * exp(-(a_i - b_j)^2 / (2 l^2)) for i over a, j over b.
MatrixXd se_cross(const VectorXd& a, const VectorXd& b, double length_scale, double scale) {
  MatrixXd k(a.size(), b.size());
  const double c = -0.5 / (length_scale * length_scale);
  for (Index j = 0; j < b.size(); ++j)
    for (Index i = 0; i < a.size(); ++i) {
      const double d = a(i) - b(j);
      k(i, j) = scale * std::exp(c * d * d);
    }
  return k;
}

// Rows vec(v_i v_i') of the columns v_i of v (g x n): an n x g^2 matrix, entry (i, a + g a').
MatrixXd outer_rows(const MatrixXd& v) {
  const Index g = v.rows();
  MatrixXd out(v.cols(), g * g);
  for (Index i = 0; i < v.cols(); ++i)
    for (Index a2 = 0; a2 < g; ++a2)
      for (Index a = 0; a < g; ++a) out(i, a + g * a2) = v(a, i) * v(a2, i);
  return out;
}

// The same fourth-order array in two layouts: pairs (a + gx a', b + gy b') of x and y factor
// indices, and inducing pairs (b + gy a, b' + gy a'). to_inducing maps the first to the second,
// else the second to the first.
MatrixXd regrouped(const MatrixXd& m, Index gx, Index gy, bool to_inducing) {
  MatrixXd out = to_inducing ? MatrixXd(gx * gy, gx * gy) : MatrixXd(gx * gx, gy * gy);
  for (Index a2 = 0; a2 < gx; ++a2)
    for (Index b2 = 0; b2 < gy; ++b2)
      for (Index a = 0; a < gx; ++a)
        for (Index bb = 0; bb < gy; ++bb) {
          const Index pr = a + gx * a2, pc = bb + gy * b2, ir = bb + gy * a, ic = b2 + gy * a2;
          if (to_inducing) {
            out(ir, ic) = m(pr, pc);
          } else {
            out(pr, pc) = m(ir, ic);
          }
        }
  return out;
}

}  // namespace

Eigen::VectorXd inducing_axis(double lo, double hi, int count) {
  if (count < 1)
    throw std::invalid_argument("inducing_axis: count must be >= 1, got " + std::to_string(count));
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi))
    throw std::invalid_argument("inducing_axis: need finite lo <= hi, got " + num(lo) + " and " +
                                num(hi));
  VectorXd u(count);
  for (int a = 0; a < count; ++a) u(a) = lo + (a + 0.5) * (hi - lo) / count;
  return u;
}

namespace {

void check_grid_inputs(const GridSeParams& params, const VectorXd& lattice_x,
                       const VectorXd& lattice_y, const std::vector<std::size_t>& cells,
                       const VectorXd& y, const VectorXd& inducing_x, const VectorXd& inducing_y,
                       const JitterOptions& jitter) {
  require_positive("params.length_scale_x", params.length_scale_x);
  require_positive("params.length_scale_y", params.length_scale_y);
  require_positive("params.signal_std", params.signal_std);
  require_positive("params.noise_std", params.noise_std);
  require_axis("lattice_x", lattice_x);
  require_axis("lattice_y", lattice_y);
  require_axis("inducing_x", inducing_x);
  require_axis("inducing_y", inducing_y);
  const Index nx = lattice_x.size(), ny = lattice_y.size();
  const std::size_t lattice_cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  if (static_cast<std::size_t>(y.size()) != cells.size())
    throw std::invalid_argument(std::string(kFn) + ": y has " + std::to_string(y.size()) +
                                " entries, cells has " + std::to_string(cells.size()));
  if (!y.allFinite()) throw std::invalid_argument(std::string(kFn) + ": y has non-finite entries");
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (cells[k] >= lattice_cells)
      throw std::invalid_argument(std::string(kFn) + ": cells[" + std::to_string(k) +
                                  "] = " + std::to_string(cells[k]) + " is outside the " +
                                  std::to_string(nx) + " x " + std::to_string(ny) + " lattice");
  if (!(jitter.first_relative > 0) || !(jitter.max_relative >= 0) ||
      !(jitter.min_pivot_relative >= 0))
    throw std::invalid_argument(std::string(kFn) + ": jitter options must be >= 0 (first > 0)");
}

// The data grouped by lattice column w: per data column, vec(G_w) with G_w = Z Z' and
// Z = [vy_v / sqrt(lambda)], h_w = sum_v y / lambda vy_v, and vx_w; and y' Lambda^-1 y and
// log |Lambda| over all data.
struct ColumnSums {
  MatrixXd g_rows, h, vx_data;
  double y_over_lambda_y = 0, log_lambda = 0;
};

ColumnSums column_sums(GridApproximation approximation, const std::vector<std::size_t>& cells,
                       const VectorXd& y, Index nx, const MatrixXd& vx, const MatrixXd& vy,
                       const VectorXd& qx, const VectorXd& qy, double sf2, double noise2) {
  const Index gx = vx.rows(), gy = vy.rows();
  std::vector<std::vector<std::size_t>> by_column(static_cast<std::size_t>(nx));
  for (std::size_t k = 0; k < cells.size(); ++k)
    by_column[cells[k] % static_cast<std::size_t>(nx)].push_back(k);
  std::vector<Index> columns;
  for (Index w = 0; w < nx; ++w)
    if (!by_column[static_cast<std::size_t>(w)].empty()) columns.push_back(w);
  const Index nc = static_cast<Index>(columns.size());
  ColumnSums cs{MatrixXd(nc, gy * gy), MatrixXd(gy, nc), MatrixXd(gx, nc)};
  for (Index c = 0; c < nc; ++c) {
    const Index w = columns[static_cast<std::size_t>(c)];
    const auto& ks = by_column[static_cast<std::size_t>(w)];
    MatrixXd z(gy, static_cast<Index>(ks.size()));
    VectorXd hw = VectorXd::Zero(gy);
    for (std::size_t j = 0; j < ks.size(); ++j) {
      const std::size_t k = ks[j];
      const Index v = static_cast<Index>(cells[k] / static_cast<std::size_t>(nx));
      const double lambda = approximation == GridApproximation::kFitc
                                ? std::max(sf2 - qx(w) * qy(v), 0.0) + noise2
                                : noise2;
      z.col(static_cast<Index>(j)) = vy.col(v) / std::sqrt(lambda);
      hw += (y(static_cast<Index>(k)) / lambda) * vy.col(v);
      cs.y_over_lambda_y += y(static_cast<Index>(k)) * y(static_cast<Index>(k)) / lambda;
      cs.log_lambda += std::log(lambda);
    }
    const MatrixXd gw = multiply(z, false, z, true);
    cs.g_rows.row(c) = Eigen::Map<const Eigen::RowVectorXd>(gw.data(), gy * gy);
    cs.h.col(c) = hw;
    cs.vx_data.col(c) = vx.col(w);
  }
  return cs;
}

}  // namespace

GridGpResult grid_gp_regression(const GridSeParams& params, GridApproximation approximation,
                                const VectorXd& lattice_x, const VectorXd& lattice_y,
                                const std::vector<std::size_t>& cells, const VectorXd& y,
                                const VectorXd& inducing_x, const VectorXd& inducing_y,
                                const JitterOptions& jitter) {
  check_grid_inputs(params, lattice_x, lattice_y, cells, y, inducing_x, inducing_y, jitter);
  const Index nx = lattice_x.size(), ny = lattice_y.size();
  const std::size_t lattice_cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  GridGpResult out;
  const double sf2 = params.signal_std * params.signal_std;
  const double noise2 = params.noise_std * params.noise_std;
  const Index gx = inducing_x.size(), gy = inducing_y.size(), m = gx * gy;

  // K_uu = Kx (x) Ky with the signal variance in the x factor; likewise ax_w carries sf^2.
  const MatrixXd kx = se_cross(inducing_x, inducing_x, params.length_scale_x, sf2);
  const MatrixXd ky = se_cross(inducing_y, inducing_y, params.length_scale_y, 1.0);
  detail::Factored fx = detail::factor_with_jitter(kx, 1.0, detail::jitter_scale(kx), jitter);
  detail::Factored fy = detail::factor_with_jitter(ky, 1.0, detail::jitter_scale(ky), jitter);
  out.jitter_x = fx.jitter;
  out.jitter_y = fy.jitter;
  out.attempts_x = fx.attempts;
  out.attempts_y = fy.attempts;
  if (!fx.ok || !fy.ok) {
    out.message = std::string("the Cholesky factorisation of K") + (fx.ok ? "y" : "x") +
                  " failed even with the largest jitter";
    return out;
  }
  MatrixXd vx = se_cross(inducing_x, lattice_x, params.length_scale_x, sf2);  // gx x nx
  MatrixXd vy = se_cross(inducing_y, lattice_y, params.length_scale_y, 1.0);  // gy x ny
  solve_lower(fx.l, vx);
  solve_lower(fy.l, vy);
  const VectorXd qx = vx.colwise().squaredNorm().transpose();
  const VectorXd qy = vy.colwise().squaredNorm().transpose();

  const ColumnSums cs = column_sums(approximation, cells, y, nx, vx, vy, qx, qy, sf2, noise2);

  // B = I + sum_w (vx_w vx_w') (x) G_w, inducing index b + gy a (a over x, b over y).
  const MatrixXd s =
      multiply(outer_rows(cs.vx_data), true, cs.g_rows, false);  // (a + gx a', b + gy b')
  MatrixXd b = MatrixXd::Identity(m, m);
  b += regrouped(s, gx, gy, /*to_inducing=*/true);
  // r = V Lambda^-1 y = sum_w vx_w (x) h_w: as a gy x gx matrix, vec index b + gy a.
  const MatrixXd r_mat = multiply(cs.h, false, cs.vx_data, true);
  MatrixXd beta = Eigen::Map<const VectorXd>(r_mat.data(), m);
  MatrixXd chol_b = b;
  if (!cholesky_lower(chol_b) || !chol_b.allFinite()) {
    out.message = "the Cholesky factorisation of B = I + V Lambda^-1 V' failed";
    return out;
  }
  solve_lower(chol_b, beta);  // L_B^-1 r
  out.log_marginal_likelihood = -0.5 * (cs.y_over_lambda_y - beta.col(0).squaredNorm()) -
                                0.5 * cs.log_lambda - chol_b.diagonal().array().log().sum() -
                                0.5 * static_cast<double>(cells.size()) * kLog2Pi;
  solve_lower_transposed(chol_b, beta);  // B^-1 r

  // mean(w, v) = sum_{a, b} vx_w[a] vy_v[b] beta[b + gy a] = (Vx' Beta' Vy)(w, v).
  const Eigen::Map<const MatrixXd> beta_mat(beta.data(), gy, gx);
  const MatrixXd mean = multiply(multiply(vx, true, MatrixXd(beta_mat), true), false, vy, false);
  out.mean = Eigen::Map<const VectorXd>(mean.data(), static_cast<Index>(lattice_cells));

  // quad(w, v) = sum vx_w[a] vx_w[a'] vy_v[b] vy_v[b'] B^-1[b + gy a, b' + gy a'].
  const MatrixXd b_inv = inverse_from_cholesky(chol_b);
  const MatrixXd t = regrouped(b_inv, gx, gy, /*to_inducing=*/false);
  const MatrixXd quad =
      multiply(multiply(outer_rows(vx), false, t, false), false, outer_rows(vy), true);  // nx x ny
  out.variance.resize(static_cast<Index>(lattice_cells));
  for (Index v = 0; v < ny; ++v)
    for (Index w = 0; w < nx; ++w) {
      const double prior = approximation == GridApproximation::kFitc ? sf2 - qx(w) * qy(v) : 0.0;
      out.variance(v * nx + w) = std::max(prior + quad(w, v), 0.0);
    }
  out.ok = true;
  return out;
}

}  // namespace tabletop::gp
