#pragma once
// Bayesian linear regression y = w x + b with the evidence approximation (MacKay 1992; Bishop,
// PRML 3.5): prior w ~ N(0, 1 / lambda), noise N(0, 1 / alpha), both precisions chosen by
// maximising the marginal likelihood under Gamma(1e-6, 1e-6) hyperpriors. The same estimator as
// scikit-learn's BayesianRidge (data centred, so the intercept is not penalised), so its answers
// can be checked against it.
#include <vector>

namespace tabletop {

struct BayesLinearFit {
  double slope = 0, intercept = 0;
  double slope_std = 0;  // posterior standard deviation of the slope
  double alpha = 0;      // noise precision
  double lambda = 0;     // weight precision
  double x_mean = 0;     // of the data (the prediction's variance grows away from it)
  int iterations = 0;
  bool converged = false;
  /// Posterior predictive mean and standard deviation at x: sqrt((x - x_mean)^2 slope_std^2 +
  /// 1 / alpha), the slope's uncertainty about the centred data plus the noise (BayesianRidge's
  /// predict uses x^2 for (x - x_mean)^2; the intercept's own uncertainty is left out as there).
  double mean(double x) const { return slope * x + intercept; }
  double std(double x) const;
};

/// Fits at least 2 points with distinct x (std::invalid_argument otherwise, and for non-finite
/// values or size mismatch). Iterates to |change of slope| < 1e-3 or 300 iterations.
BayesLinearFit bayes_linear_fit(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace tabletop
