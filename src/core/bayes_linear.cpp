#include "tabletop/core/bayes_linear.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tabletop {

double BayesLinearFit::std(double x) const {
  const double dx = x - x_mean;
  return std::sqrt(dx * dx * slope_std * slope_std + 1.0 / alpha);
}

BayesLinearFit bayes_linear_fit(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("bayes_linear_fit: " + std::to_string(x.size()) + " x for " +
                                std::to_string(y.size()) + " y");
  const std::size_t n = x.size();
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("bayes_linear_fit: point " + std::to_string(i) +
                                  " is not finite");
    mx += x[i], my += y[i];
  }
  if (n < 2) throw std::invalid_argument("bayes_linear_fit: needs at least 2 points");
  mx /= static_cast<double>(n), my /= static_cast<double>(n);
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - mx, dy = y[i] - my;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
  }
  if (!(sxx > 0)) throw std::invalid_argument("bayes_linear_fit: all x are equal");
  // One feature: X^T X = sxx is its only eigenvalue.
  constexpr double kA1 = 1e-6, kA2 = 1e-6, kL1 = 1e-6, kL2 = 1e-6, kTol = 1e-3;
  const double eps = 2.220446049250313e-16;  // numpy's float64 eps, as BayesianRidge uses
  const double nd = static_cast<double>(n);
  BayesLinearFit f;
  f.alpha = 1.0 / (syy / nd + eps);
  f.lambda = 1.0;
  f.x_mean = mx;
  double w_old = 0;
  auto solve = [&](double alpha, double lambda) { return sxy / (sxx + lambda / alpha); };
  for (int it = 0; it < 300; ++it) {
    const double w = solve(f.alpha, f.lambda);
    const double rss = syy - 2 * w * sxy + w * w * sxx;
    const double gamma = f.alpha * sxx / (f.lambda + f.alpha * sxx);
    f.lambda = (gamma + 2 * kL1) / (w * w + 2 * kL2);
    f.alpha = (nd - gamma + 2 * kA1) / (rss + 2 * kA2);
    f.iterations = it + 1;
    if (it != 0 && std::abs(w_old - w) < kTol) {
      f.converged = true;
      break;
    }
    w_old = w;
  }
  f.slope = solve(f.alpha, f.lambda);
  f.intercept = my - f.slope * mx;
  f.slope_std = std::sqrt(1.0 / (f.alpha * sxx + f.lambda));
  return f;
}

}  // namespace tabletop
