#include "tabletop/grasp/logistic.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tabletop::grasp {
namespace {

double sigmoid(double z) {
  return z >= 0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z));
}

// log(1 + exp(z)) without overflow.
double softplus(double z) { return z > 0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z)); }

}  // namespace

double LogisticModel::probability(const Eigen::VectorXd& x) const { return sigmoid(decision(x)); }

LogisticModel fit_logistic(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                           const LogisticParams& params) {
  const Eigen::Index n = x.rows(), d = x.cols();
  if (n == 0) throw std::invalid_argument("fit_logistic: no samples");
  if (static_cast<std::size_t>(n) != labels.size())
    throw std::invalid_argument("fit_logistic: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(n) + " samples");
  if (!(params.c > 0) || !std::isfinite(params.c))
    throw std::invalid_argument("fit_logistic: c = " + std::to_string(params.c) +
                                " (must be finite and > 0)");
  if (!x.allFinite()) throw std::invalid_argument("fit_logistic: non-finite feature");
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int l = labels[static_cast<std::size_t>(i)];
    if (l != 0 && l != 1)
      throw std::invalid_argument("fit_logistic: label " + std::to_string(i) + " = " +
                                  std::to_string(l) + " (must be 0 or 1)");
    y(i) = l;
  }
  // Parameters theta = (w, b); X1 = [X 1].
  Eigen::MatrixXd x1(n, d + 1);
  x1.leftCols(d) = x;
  x1.col(d).setOnes();
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(d + 1);
  auto objective = [&](const Eigen::VectorXd& t) {
    const Eigen::VectorXd z = x1 * t;
    double loss = 0;
    for (Eigen::Index i = 0; i < n; ++i) loss += softplus(z(i)) - y(i) * z(i);
    return 0.5 * t.head(d).squaredNorm() + params.c * loss;
  };
  LogisticModel m;
  double f = objective(theta);
  for (int it = 0; it < params.max_iterations; ++it) {
    const Eigen::VectorXd z = x1 * theta;
    Eigen::VectorXd p(n), dw(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      p(i) = sigmoid(z(i));
      dw(i) = p(i) * (1 - p(i));
    }
    Eigen::VectorXd g = params.c * (x1.transpose() * (p - y));
    g.head(d) += theta.head(d);
    Eigen::MatrixXd h = params.c * (x1.transpose() * dw.asDiagonal() * x1);
    h.topLeftCorner(d, d).diagonal().array() += 1.0;
    h(d, d) += 1e-12;  // the intercept's curvature vanishes only if every p is 0 or 1
    const Eigen::VectorXd step = h.ldlt().solve(g);
    // Backtracking (rarely needed: Newton on this convex objective usually takes full steps).
    double t = 1.0;
    Eigen::VectorXd next = theta - step;
    double fn = objective(next);
    while (fn > f && t > 1e-8) {
      t *= 0.5;
      next = theta - t * step;
      fn = objective(next);
    }
    theta = next;
    f = fn;
    m.iterations = it + 1;
    if ((t * step).cwiseAbs().maxCoeff() < params.tolerance) {
      m.converged = true;
      break;
    }
  }
  m.w = theta.head(d);
  m.b = theta(d);
  return m;
}

}  // namespace tabletop::grasp
