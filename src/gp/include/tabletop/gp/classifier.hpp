#pragma once
// GP classifier: hyperparameters by maximising the Laplace-approximate log marginal likelihood
// (R&W alg. 5.1 gradients) with Ceres' L-BFGS line search, then prediction (alg. 3.2).
#include <Eigen/Core>
#include <memory>
#include <string>

#include "tabletop/gp/kernels.hpp"
#include "tabletop/gp/laplace.hpp"

namespace tabletop::gp {

struct HyperFitOptions {
  bool optimise = true;     // false: keep the kernel's current hyperparameters
  int max_iterations = 50;  // L-BFGS iterations
  double gradient_tolerance = 1e-5;
  double function_tolerance = 1e-7;  // relative change of -log q
  double log_param_bound = 10.0;     // |log hyperparameter| beyond this is treated as infeasible
  LaplaceOptions laplace;
};

/// How the optimiser ended (Ceres' summary, reduced to what a results table needs).
struct HyperFitReport {
  std::string status;  // CONVERGENCE, NO_CONVERGENCE, FAILURE, or FIXED when not optimised
  std::string message;
  int iterations = 0;
  int evaluations = 0;        // marginal-likelihood evaluations
  int newton_iterations = 0;  // Newton steps over all evaluations and the final fit
  double initial_lml = 0, final_lml = 0;
  bool laplace_converged = false;
};

/// The Ceres version this was built with (for run manifests).
std::string ceres_version();

class GpClassifier {
 public:
  GpClassifier(std::unique_ptr<Kernel> kernel, Likelihood likelihood);
  /// Learns the hyperparameters (when options.optimise) and the Laplace posterior.
  HyperFitReport fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                     const HyperFitOptions& options = {});
  LaplacePrediction predict(const Eigen::MatrixXd& x_star) const;

  const Kernel& kernel() const { return *kernel_; }
  const LaplaceFit& posterior() const { return posterior_; }

 private:
  std::unique_ptr<Kernel> kernel_;
  Likelihood likelihood_;
  Eigen::MatrixXd x_;
  LaplaceFit posterior_;
};

}  // namespace tabletop::gp
