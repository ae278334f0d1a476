#pragma once
// Sparse GP regression on a map: FITC or SR (see sparse_regression.hpp) with the inducing inputs
// on a regular gx x gy grid and the separable SE kernel
//   k(p, q) = sf^2 exp(-(px - qx)^2 / (2 lx^2)) exp(-(py - qy)^2 / (2 ly^2)),
// for data on the cells of a lattice (column coordinates x_w, row coordinates y_v) and prediction
// at every cell of that lattice. Then K_uu = Kx (x) Ky and k_u(x_w, y_v) = ax_w (x) ay_v are
// Kronecker products, so with Vx = Lx^-1 Ax and Vy = Ly^-1 Ay (Lx, Ly the Cholesky factors of Kx,
// Ky):
//   Q_ff diagonal   = |vx_w|^2 |vy_v|^2,
//   B = I + V Lambda^-1 V' = I + sum_w (vx_w vx_w') (x) G_w,  G_w = sum_v lambda_wv^-1 vy_v vy_v',
//   mean(w, v)      = (vx_w (x) vy_v)' B^-1 V Lambda^-1 y,
//   var(w, v)       = sf^2 - |vx_w|^2 |vy_v|^2 + (vx_w (x) vy_v)' B^-1 (vx_w (x) vy_v)   (FITC)
//                   = (vx_w (x) vy_v)' B^-1 (vx_w (x) vy_v)                               (SR),
// with lambda = max(sf^2 - Q_ff, 0) + sigma^2 (FITC) or sigma^2 (SR), exactly the equations of
// fitc_posterior / sr_posterior with U = the grid (tested against them). The cost is
// O(n g^2 + (columns) g^4 + g^6) for the fit and O((columns + rows) g^4 + cells g^2) for the mean
// and variance of every cell, with g^2 = gx gy inducing inputs: no n x m or cells x m kernel
// matrix is ever formed. No I/O; bad arguments throw std::invalid_argument.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/gp/sparse_regression.hpp"

namespace tabletop::gp {

struct GridSeParams {
  double length_scale_x = 0.05;  // lx [input units]
  double length_scale_y = 0.05;  // ly
  double signal_std = 0.1;       // sf
  double noise_std = 0.01;       // sigma > 0
};

enum class GridApproximation { kFitc, kSr };

struct GridGpResult {
  bool ok = false;      // false: a factor of K_uu could not be factorised (see message)
  std::string message;  // why not ok
  // Over every cell of the lattice, index v * nx + w (empty unless ok).
  Eigen::VectorXd mean;
  Eigen::VectorXd variance;            // of f* (add sigma^2 for a noisy y*)
  double log_marginal_likelihood = 0;  // log N(y | 0, Q_ff + Lambda)
  // Jitter added to diag(Kx) and diag(Ky) (so K_uu + jitter is (Kx + jx I) (x) (Ky + jy I), not
  // K_uu + j I as in fitc_posterior), and the Cholesky attempts on each.
  double jitter_x = 0, jitter_y = 0;
  int attempts_x = 0, attempts_y = 0;
};

/// FITC or SR on the lattice (lattice_x: nx column coordinates, lattice_y: ny row coordinates)
/// with data y at `cells` (indices v * nx + w; a cell may repeat) and inducing inputs on the grid
/// inducing_x x inducing_y. Throws std::invalid_argument for empty lattice or inducing axes,
/// non-finite coordinates, a cell index out of range, y of another size than cells or non-finite,
/// length scales, signal or noise std not finite and > 0, or bad jitter options.
GridGpResult grid_gp_regression(const GridSeParams& params, GridApproximation approximation,
                                const Eigen::VectorXd& lattice_x, const Eigen::VectorXd& lattice_y,
                                const std::vector<std::size_t>& cells, const Eigen::VectorXd& y,
                                const Eigen::VectorXd& inducing_x,
                                const Eigen::VectorXd& inducing_y,
                                const JitterOptions& jitter = {});

/// `count` inducing coordinates spread evenly over [lo, hi]: the centres lo + (a + 0.5) (hi - lo)
/// / count. Throws std::invalid_argument for count < 1 or lo, hi not finite with lo <= hi.
Eigen::VectorXd inducing_axis(double lo, double hi, int count);

}  // namespace tabletop::gp
