#pragma once
// Internal: the Cholesky factorisation with a jitter ladder shared by the sparse GP methods.
#include <Eigen/Core>

#include "tabletop/gp/sparse_regression.hpp"

namespace tabletop::gp::detail {

/// Mean of diag(K): the scale of the jitter ladder (1 when not positive and finite).
double jitter_scale(const Eigen::MatrixXd& k);

struct Factored {
  Eigen::MatrixXd l;  // lower Cholesky factor (empty unless ok)
  double jitter = 0;  // absolute jitter that was added
  int attempts = 0;
  bool ok = false;
};

/// Cholesky of base + diag_factor * jitter * I along the ladder of JitterOptions, where jitter is
/// the absolute amount on diag(K_uu): none first, then first_relative * scale, ten times more on
/// each retry up to max_relative * scale.
Factored factor_with_jitter(const Eigen::MatrixXd& base, double diag_factor, double scale,
                            const JitterOptions& options);

}  // namespace tabletop::gp::detail
