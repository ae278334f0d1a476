#include "tabletop/gp/regression.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lbfgs.hpp"
#include "tabletop/gp/blocks.hpp"
#include "tabletop/gp/linalg.hpp"

namespace tabletop::gp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kLog2Pi = 1.8378770664093454836;

class NegativeLogMarginal final : public ceres::FirstOrderFunction {
 public:
  NegativeLogMarginal(Kernel& kernel, double& noise_std, const MatrixXd& x, const VectorXd& y,
                      const HyperFitOptions& options, int& evaluations)
      : kernel_(kernel),
        noise_std_(noise_std),
        x_(x),
        y_(y),
        options_(options),
        evaluations_(evaluations) {}
  bool Evaluate(const double* params, double* cost, double* gradient) const override {
    const int p = kernel_.num_params();
    const Eigen::Map<const VectorXd> theta(params, p + 1);
    if ((theta.array().abs() > options_.log_param_bound).any() || !theta.allFinite()) return false;
    kernel_.set_params(theta.head(p));
    noise_std_ = std::exp(theta(p));
    const RegressionPosterior post = regression_posterior(kernel_, noise_std_, x_, y_, gradient);
    ++evaluations_;
    if (!post.ok || !std::isfinite(post.log_marginal_likelihood)) return false;
    *cost = -post.log_marginal_likelihood;
    if (gradient)
      for (int k = 0; k <= p; ++k) gradient[k] = -post.lml_gradient(k);
    return true;
  }
  int NumParameters() const override { return kernel_.num_params() + 1; }

 private:
  Kernel& kernel_;
  double& noise_std_;
  const MatrixXd& x_;
  const VectorXd& y_;
  const HyperFitOptions& options_;
  int& evaluations_;  // outlives the function (Ceres deletes it)
};

}  // namespace

RegressionPosterior regression_posterior(const Kernel& kernel, double noise_std, const MatrixXd& x,
                                         const VectorXd& y, bool with_gradient) {
  const Eigen::Index n = x.rows();
  if (y.size() != n) throw std::invalid_argument("regression_posterior: sizes differ");
  RegressionPosterior post;
  MatrixXd k;
  std::vector<MatrixXd> dk;
  if (with_gradient)
    kernel.matrix_and_gradients(x, k, dk);
  else
    k = kernel.matrix(x);
  const double noise_var = noise_std * noise_std;
  post.chol = k;
  post.chol.diagonal().array() += noise_var;
  if (!cholesky_lower(post.chol)) return post;
  MatrixXd a = y;
  solve_lower(post.chol, a);
  solve_lower_transposed(post.chol, a);
  post.alpha = a.col(0);
  post.log_marginal_likelihood = -0.5 * y.dot(post.alpha) -
                                 post.chol.diagonal().array().log().sum() -
                                 0.5 * static_cast<double>(n) * kLog2Pi;
  post.ok = true;
  if (!with_gradient) return post;
  // Eq. 5.9: d lml / d theta_j = 1/2 tr((alpha alpha' - Ky^-1) dKy/dtheta_j).
  const MatrixXd ky_inv = inverse_from_cholesky(post.chol);
  const MatrixXd q = post.alpha * post.alpha.transpose() - ky_inv;
  post.lml_gradient.resize(static_cast<Eigen::Index>(dk.size()) + 1);
  for (std::size_t j = 0; j < dk.size(); ++j)
    post.lml_gradient(static_cast<Eigen::Index>(j)) = 0.5 * (q.array() * dk[j].array()).sum();
  // dKy / d log sigma_n = 2 sigma_n^2 I.
  post.lml_gradient(static_cast<Eigen::Index>(dk.size())) = noise_var * q.trace();
  return post;
}

RegressionPrediction regression_predict(const Kernel& kernel, const MatrixXd& x,
                                        const RegressionPosterior& posterior,
                                        const MatrixXd& x_star) {
  if (!posterior.ok) throw std::logic_error("regression_predict without a posterior");
  RegressionPrediction p;
  // A block of test points at a time: the n x block cross-covariance stays in memory once
  // (a 500 x 500 map against 1000 training points would otherwise take 2 GB, three times over,
  // and most of the time went to faulting it in).
  const Eigen::Index m = x_star.rows();
  p.mean.resize(m);
  p.variance = kernel.diag(x_star);
  for (Eigen::Index start = 0; start < m; start += kExactPredictionBlock) {
    const Eigen::Index rows = std::min(kExactPredictionBlock, m - start);
    MatrixXd ks = kernel.cross(x, x_star.middleRows(start, rows));  // n x rows
    p.mean.segment(start, rows) = ks.transpose() * posterior.alpha;
    solve_lower(posterior.chol, ks);
    p.variance.segment(start, rows) =
        (p.variance.segment(start, rows) - ks.colwise().squaredNorm().transpose()).cwiseMax(0.0);
  }
  return p;
}

GpRegressor::GpRegressor(std::unique_ptr<Kernel> kernel, double noise_std)
    : kernel_(std::move(kernel)), noise_std_(noise_std) {
  if (!kernel_) throw std::invalid_argument("GpRegressor: no kernel");
  if (!(noise_std > 0)) throw std::invalid_argument("GpRegressor: noise_std must be > 0");
}

HyperFitReport GpRegressor::fit(const MatrixXd& x, const VectorXd& y,
                                const HyperFitOptions& options) {
  x_ = x;
  HyperFitReport report;
  if (options.optimise) {
    int evaluations = 0;
    auto* objective = new NegativeLogMarginal(*kernel_, noise_std_, x_, y, options, evaluations);
    VectorXd theta(kernel_->num_params() + 1);
    theta << kernel_->params(), std::log(noise_std_);
    report = detail::minimise_lbfgs(objective, theta, options);
    report.evaluations = evaluations;
    kernel_->set_params(theta.head(kernel_->num_params()));
    noise_std_ = std::exp(theta(kernel_->num_params()));
  } else {
    report.status = "FIXED";
  }
  posterior_ = regression_posterior(*kernel_, noise_std_, x_, y, false);
  report.final_lml = posterior_.log_marginal_likelihood;
  if (!options.optimise) report.initial_lml = report.final_lml;
  return report;
}

RegressionPrediction GpRegressor::predict(const MatrixXd& x_star) const {
  return regression_predict(*kernel_, x_, posterior_, x_star);
}

}  // namespace tabletop::gp
