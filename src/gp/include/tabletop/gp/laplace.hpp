#pragma once
// Binary GP classification with the Laplace approximation (Rasmussen & Williams 2006,
// algorithms 3.1 mode finding, 3.2 prediction, 5.1 marginal likelihood gradient).
// Labels are -1 / +1.
#include <Eigen/Core>
#include <string>

#include "tabletop/gp/kernels.hpp"

namespace tabletop::gp {

enum class Likelihood {
  kProbit,    // p(y | f) = Phi(y f)
  kLogistic,  // p(y | f) = 1 / (1 + exp(-y f))
};
Likelihood parse_likelihood(const std::string& name);  // "probit" | "logistic"
std::string to_string(Likelihood l);

struct LaplaceOptions {
  int max_newton_iterations = 100;
  // Newton stops when the objective Psi(f) = log p(y|f) - a'f/2 changes by less than this.
  double objective_tolerance = 1e-10;
};

/// The Laplace posterior at fixed hyperparameters.
struct LaplaceFit {
  Eigen::VectorXd f_hat;   // posterior mode of the latent function at the training inputs
  Eigen::VectorXd alpha;   // K^-1 f_hat (the warm start of the next fit)
  Eigen::VectorXd dlogp;   // d log p(y|f) / df at the mode
  Eigen::VectorXd sqrt_w;  // sqrt(-d^2 log p / df^2) at the mode
  Eigen::MatrixXd chol_b;  // lower Cholesky factor of B = I + W^1/2 K W^1/2
  double log_marginal_likelihood = 0;  // approximate log q(y | X, theta) (R&W eq. 3.32)
  Eigen::VectorXd lml_gradient;        // d log q / d theta (log hyperparameters), if requested
  int newton_iterations = 0;
  bool converged = false;
};

/// A previous mode (for other hyperparameters) to start Newton from.
struct WarmStart {
  Eigen::VectorXd alpha, f;
};

/// Finds the mode (alg. 3.1, with step halving when a Newton step lowers the objective) and the
/// approximate log marginal likelihood; its gradient (alg. 5.1) when `with_gradient`.
/// `warm` (optional) offers a previous mode as the start; it is used only where it beats f = 0.
LaplaceFit laplace_fit(const Kernel& kernel, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                       Likelihood likelihood, bool with_gradient, const WarmStart* warm = nullptr,
                       const LaplaceOptions& options = {});

/// The same on a given Gram matrix K (no gradient): for callers that keep K and grow it as data
/// arrive, instead of recomputing it (incremental exploration).
LaplaceFit laplace_fit_gram(const Eigen::MatrixXd& k, const Eigen::VectorXd& y,
                            Likelihood likelihood, const WarmStart* warm = nullptr,
                            const LaplaceOptions& options = {});

struct LaplacePrediction {
  Eigen::VectorXd mean;         // latent predictive mean
  Eigen::VectorXd variance;     // latent predictive variance
  Eigen::VectorXd probability;  // p(y* = +1): the likelihood averaged over the latent Gaussian
};
/// Alg. 3.2. Probit: exactly Phi(mu / sqrt(1 + s^2)). Logistic: the 5-term erf expansion of the
/// logistic function (Williams & Barber 1998), the approximation scikit-learn also uses.
LaplacePrediction laplace_predict(const Kernel& kernel, const Eigen::MatrixXd& x,
                                  const LaplaceFit& fit, const Eigen::MatrixXd& x_star,
                                  Likelihood likelihood);

}  // namespace tabletop::gp
