#include "jitter.hpp"

#include <cmath>

#include "tabletop/gp/linalg.hpp"

namespace tabletop::gp::detail {

using Eigen::MatrixXd;

double jitter_scale(const MatrixXd& kuu) {
  const double s = kuu.diagonal().mean();
  return s > 0 && std::isfinite(s) ? s : 1.0;
}

Factored factor_with_jitter(const MatrixXd& base, double diag_factor, double scale,
                            const JitterOptions& options) {
  Factored f;
  auto attempt = [&](double jitter) {
    ++f.attempts;
    f.l = base;
    f.l.diagonal().array() += diag_factor * jitter;
    const double max_diag = f.l.diagonal().maxCoeff();
    if (!cholesky_lower(f.l) || !f.l.allFinite()) return false;
    const double min_pivot = f.l.diagonal().minCoeff();
    if (min_pivot * min_pivot < options.min_pivot_relative * max_diag) return false;
    f.jitter = jitter;
    f.ok = true;
    return true;
  };
  if (attempt(0.0)) return f;
  // The small slack lets max_relative = first_relative * 10^k be reached despite rounding.
  for (double rel = options.first_relative; rel <= options.max_relative * (1 + 1e-9); rel *= 10)
    if (attempt(rel * scale)) return f;
  f.l.resize(0, 0);
  return f;
}

}  // namespace tabletop::gp::detail
