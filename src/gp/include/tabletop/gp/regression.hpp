#pragma once
// Exact GP regression with Gaussian noise (Rasmussen & Williams 2006, algorithm 2.1; marginal
// likelihood gradient eq. 5.9) and hyperparameter learning with Ceres' L-BFGS. The
// hyperparameters are the kernel's log parameters followed by log sigma_n (noise std).
#include <Eigen/Core>
#include <memory>

#include "tabletop/gp/classifier.hpp"
#include "tabletop/gp/kernels.hpp"

namespace tabletop::gp {

struct RegressionPosterior {
  Eigen::VectorXd alpha;  // (K + sigma_n^2 I)^-1 y
  Eigen::MatrixXd chol;   // lower Cholesky factor of K + sigma_n^2 I
  double log_marginal_likelihood = 0;
  Eigen::VectorXd lml_gradient;  // d/d[kernel log params..., log sigma_n], if requested
  bool ok = false;               // false: K + sigma_n^2 I was not positive definite
};

/// Alg. 2.1 at fixed hyperparameters (zero prior mean: centre y first if it has an offset).
RegressionPosterior regression_posterior(const Kernel& kernel, double noise_std,
                                         const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                         bool with_gradient);

struct RegressionPrediction {
  Eigen::VectorXd mean;      // predictive mean of f*
  Eigen::VectorXd variance;  // predictive variance of f* (add sigma_n^2 for a noisy y*)
};
RegressionPrediction regression_predict(const Kernel& kernel, const Eigen::MatrixXd& x,
                                        const RegressionPosterior& posterior,
                                        const Eigen::MatrixXd& x_star);

class GpRegressor {
 public:
  GpRegressor(std::unique_ptr<Kernel> kernel, double noise_std);
  /// Learns the hyperparameters (when options.optimise) and the posterior.
  HyperFitReport fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                     const HyperFitOptions& options = {});
  RegressionPrediction predict(const Eigen::MatrixXd& x_star) const;
  const Kernel& kernel() const { return *kernel_; }
  double noise_std() const { return noise_std_; }
  const RegressionPosterior& posterior() const { return posterior_; }

 private:
  std::unique_ptr<Kernel> kernel_;
  double noise_std_;
  Eigen::MatrixXd x_;
  RegressionPosterior posterior_;
};

}  // namespace tabletop::gp
