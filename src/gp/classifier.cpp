#include "tabletop/gp/classifier.hpp"

#include <ceres/ceres.h>

#include <cmath>
#include <stdexcept>

namespace tabletop::gp {
namespace {

// -log q(y | X, theta) and its gradient; Newton is warm-started from the last evaluation.
class NegativeLogMarginal final : public ceres::FirstOrderFunction {
 public:
  NegativeLogMarginal(Kernel& kernel, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                      Likelihood lik, const HyperFitOptions& options, WarmStart& warm)
      : kernel_(kernel), x_(x), y_(y), lik_(lik), options_(options), warm_(warm) {}

  bool Evaluate(const double* params, double* cost, double* gradient) const override {
    const Eigen::Map<const Eigen::VectorXd> theta(params, kernel_.num_params());
    if ((theta.array().abs() > options_.log_param_bound).any() || !theta.allFinite()) return false;
    kernel_.set_params(theta);
    LaplaceFit fit =
        laplace_fit(kernel_, x_, y_, lik_, gradient != nullptr, &warm_, options_.laplace);
    ++evaluations_;
    newton_iterations_ += fit.newton_iterations;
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
  int evaluations() const { return evaluations_; }
  int newton_iterations() const { return newton_iterations_; }

 private:
  Kernel& kernel_;
  const Eigen::MatrixXd& x_;
  const Eigen::VectorXd& y_;
  Likelihood lik_;
  const HyperFitOptions& options_;
  WarmStart& warm_;  // the last mode, shared with the final fit
  mutable int evaluations_ = 0;
  mutable int newton_iterations_ = 0;
};

std::string termination_name(ceres::TerminationType t) {
  switch (t) {
    case ceres::CONVERGENCE:
      return "CONVERGENCE";
    case ceres::NO_CONVERGENCE:
      return "NO_CONVERGENCE";
    case ceres::FAILURE:
      return "FAILURE";
    case ceres::USER_SUCCESS:
      return "USER_SUCCESS";
    case ceres::USER_FAILURE:
      return "USER_FAILURE";
  }
  return "UNKNOWN";
}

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
    // Ceres takes ownership of the function.
    auto* objective = new NegativeLogMarginal(*kernel_, x_, y, likelihood_, options, warm);
    ceres::GradientProblem problem(objective);
    ceres::GradientProblemSolver::Options solver;
    solver.line_search_direction_type = ceres::LBFGS;
    solver.max_num_iterations = options.max_iterations;
    solver.gradient_tolerance = options.gradient_tolerance;
    solver.function_tolerance = options.function_tolerance;
    solver.logging_type = ceres::SILENT;
    solver.minimizer_progress_to_stdout = false;
    Eigen::VectorXd theta = theta0;
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(solver, problem, theta.data(), &summary);
    report.status = termination_name(summary.termination_type);
    report.message = summary.message;
    report.iterations = static_cast<int>(summary.iterations.size()) - 1;
    report.evaluations = objective->evaluations();
    report.newton_iterations = objective->newton_iterations();
    report.initial_lml = -summary.initial_cost;
    // Ceres returns the best point it accepted.
    if (!theta.allFinite()) theta = theta0;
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
