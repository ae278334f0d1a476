#pragma once
// The planner's variance over a map explored by direct measurements (the height maps of study 3
// explored by touch): a GP regressor's predictive variance at fixed query points, conditioned
// one measurement at a time without refitting. A GP's variance does not depend on the measured
// values, so each new point at query q with noise variance r is an exact rank-one downdate:
//   k_j(., q) = k_0(., q) - sum_{i<j} u_i u_i(q),   u_j = k_j(., q) / sqrt(k_j(q, q) + r),
//   var_{j+1} = var_j - u_j^2,
// where k_0 is the regressor's posterior covariance, k(., q) - K*^T (K + s^2 I)^-1 k(X, q).
#include <Eigen/Core>
#include <vector>

#include "tabletop/gp/kernels.hpp"
#include "tabletop/gp/regression.hpp"

namespace tabletop::explore {

class VarianceField {
 public:
  /// The regressor on `x_train` (its posterior: the Cholesky factor of K + s^2 I) at the
  /// `x_query` points. `base_variance`: the regressor's latent predictive variance at them when
  /// already computed (e.g. by the prediction being scored); empty: computed here. The kernel
  /// and the posterior are kept by reference: they must outlive the field.
  VarianceField(const gp::Kernel& kernel, const Eigen::MatrixXd& x_train,
                const gp::RegressionPosterior& posterior, Eigen::MatrixXd x_query,
                Eigen::VectorXd base_variance = {});

  /// A measurement at query point q with noise variance `noise_variance` (> 0).
  void add(Eigen::Index q, double noise_variance);

  /// The latent predictive variance at every query point, given the data and the points added.
  const Eigen::VectorXd& variance() const { return variance_; }
  std::size_t added() const { return u_.size(); }

 private:
  const gp::Kernel& kernel_;
  const gp::RegressionPosterior& posterior_;
  Eigen::MatrixXd x_query_;
  Eigen::MatrixXd k_query_train_;  // K* (query x train)
  Eigen::VectorXd variance_;
  std::vector<Eigen::VectorXd> u_;
};

}  // namespace tabletop::explore
