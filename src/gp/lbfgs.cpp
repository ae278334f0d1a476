#include "lbfgs.hpp"

#include <string>

namespace tabletop::gp::detail {
namespace {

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

HyperFitReport minimise_lbfgs(ceres::FirstOrderFunction* objective, Eigen::VectorXd& theta,
                              const HyperFitOptions& options) {
  const Eigen::VectorXd theta0 = theta;
  ceres::GradientProblem problem(objective);
  ceres::GradientProblemSolver::Options solver;
  solver.line_search_direction_type = ceres::LBFGS;
  solver.max_num_iterations = options.max_iterations;
  solver.gradient_tolerance = options.gradient_tolerance;
  solver.function_tolerance = options.function_tolerance;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(solver, problem, theta.data(), &summary);
  HyperFitReport report;
  report.status = termination_name(summary.termination_type);
  report.message = summary.message;
  report.iterations = static_cast<int>(summary.iterations.size()) - 1;
  report.initial_lml = -summary.initial_cost;
  if (!theta.allFinite()) theta = theta0;
  return report;
}

}  // namespace tabletop::gp::detail
