#include "tabletop/gp/classifier.hpp"

#include "lbfgs.hpp"

#include <ceres/ceres.h>

#include <cmath>
#include <stdexcept>

namespace tabletop::gp {
namespace {

// -log q(y | X, theta) and its gradient; Newton is warm-started from the last evaluation.
class NegativeLogMarginal final : public ceres::FirstOrderFunction {
 public:
  NegativeLogMarginal(Kernel& kernel, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                      Likelihood lik, const HyperFitOptions& options, WarmStart& warm,
                      HyperFitReport& counts)
      : kernel_(kernel), x_(x), y_(y), lik_(lik), options_(options), warm_(warm), counts_(counts) {}

  bool Evaluate(const double* params, double* cost, double* gradient) const override {
    const Eigen::Map<const Eigen::VectorXd> theta(params, kernel_.num_params());
    if ((theta.array().abs() > options_.log_param_bound).any() || !theta.allFinite()) return false;
    kernel_.set_params(theta);
    LaplaceFit fit =
        laplace_fit(kernel_, x_, y_, lik_, gradient != nullptr, &warm_, options_.laplace);
    ++counts_.evaluations;
    counts_.newton_iterations += fit.newton_iterations;
    if (!std::isfinite(fit.log_marginal_likelihood)) return false;
    if (gradient && !fit.lml_gradient.allFinite()) return false;
    warm_.alpha = fit.alpha;
    warm_.f = fit.f_hat;
    *cost = -fit.log_marginal_likelihood;
    if (gradient)
      for (int k = 0; k < kernel_.num_params(); ++k) gradient[k] = -fit.lml_gradient(k);
    return true;
  }
  int NumParameters() const override { return kernel_.num_params(); }

 private:
  Kernel& kernel_;
  const Eigen::MatrixXd& x_;
  const Eigen::VectorXd& y_;
  Likelihood lik_;
  const HyperFitOptions& options_;
  WarmStart& warm_;         // the last mode, shared with the final fit
  HyperFitReport& counts_;  // evaluations and Newton steps, outliving the function
};

}  // namespace

std::string ceres_version() { return CERES_VERSION_STRING; }

GpClassifier::GpClassifier(std::unique_ptr<Kernel> kernel, Likelihood likelihood)
    : kernel_(std::move(kernel)), likelihood_(likelihood) {
  if (!kernel_) throw std::invalid_argument("GpClassifier: no kernel");
}

HyperFitReport GpClassifier::fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                 const HyperFitOptions& options) {
  x_ = x;
  HyperFitReport report;
  const Eigen::VectorXd theta0 = kernel_->params();
  WarmStart warm;
  if (options.optimise) {
    // Ceres takes ownership of the function; it lives until minimise_lbfgs returns.
    HyperFitReport counts;
    auto* objective = new NegativeLogMarginal(*kernel_, x_, y, likelihood_, options, warm, counts);
    Eigen::VectorXd theta = theta0;
    report = detail::minimise_lbfgs(objective, theta, options);
    report.evaluations = counts.evaluations;
    report.newton_iterations = counts.newton_iterations;
    kernel_->set_params(theta);
  } else {
    report.status = "FIXED";
  }
  // The final mode starts from the optimiser's last one (used only if better than f = 0).
  posterior_ = laplace_fit(*kernel_, x_, y, likelihood_, false, &warm, options.laplace);
  if (!options.optimise) report.initial_lml = posterior_.log_marginal_likelihood;
  report.final_lml = posterior_.log_marginal_likelihood;
  report.newton_iterations += posterior_.newton_iterations;
  report.laplace_converged = posterior_.converged;
  return report;
}

LaplacePrediction GpClassifier::predict(const Eigen::MatrixXd& x_star) const {
  if (posterior_.chol_b.size() == 0 && x_.rows() > 0)
    throw std::logic_error("GpClassifier::predict before a successful fit");
  return laplace_predict(*kernel_, x_, posterior_, x_star, likelihood_);
}

}  // namespace tabletop::gp
