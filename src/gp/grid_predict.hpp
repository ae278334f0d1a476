#pragma once
// Internal: a GP's predictive mean and variance at test points that lie on a product grid (every
// point's coordinates among a few distinct values per axis, as a map's cells are), for a kernel
// that factors over its two input dimensions (SE, SEARD).
#include <Eigen/Core>
#include <optional>

#include "tabletop/gp/kernels.hpp"

namespace tabletop::gp::detail {

/// The two data-dependent terms of a GP prediction at x*_i: the mean K(x*_i, X) a and the
/// variance's reduction |L^-1 diag(s) K(X, x*_i)|^2, so that the latent variance is
/// k(x*_i, x*_i) minus it (alg. 3.2: a = d log p / df at the mode, s = W^1/2, L = chol(B)).
struct GridTerms {
  Eigen::VectorXd mean, reduction;
  double flops = 0;  // of the dense algebra: L's inverse and the products that replace the solve
};

/// The terms through the grid's factors: with M = L^-1 diag(s) formed once and the training
/// points grouped by their value on one axis, the reduction of every grid point costs two
/// products with the axes' factors instead of a triangular solve of n^2 flops per test point.
/// Forming L^-1 loses nothing here: B = I + W^1/2 K W^1/2 has every eigenvalue at least 1, so
/// |L^-1| <= 1 (for a regression's chol(K + sn^2 I) it would be 1 / sn, and this is not used).
/// Empty (nothing computed) when the kernel does not factor, the inputs are not 2-D or not
/// finite, or the grid way would not take under half the direct way's time (estimated).
std::optional<GridTerms> grid_terms(const Kernel& kernel, const Eigen::MatrixXd& x,
                                    const Eigen::VectorXd& a, const Eigen::VectorXd& s,
                                    const Eigen::MatrixXd& l, const Eigen::MatrixXd& x_star);

}  // namespace tabletop::gp::detail
