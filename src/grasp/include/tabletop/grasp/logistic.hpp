#pragma once
// L2-regularised logistic regression (the thesis's "OrigLog" classifier, after Saxena et al.),
// fitted by Newton's method: minimises 1/2 |w|^2 + C sum_i log(1 + exp(-s_i (w . x_i + b))) with
// s_i = +-1 and the intercept b not penalised - the objective of scikit-learn's
// LogisticRegression(penalty="l2", C=C), so its answers can be checked against it.
#include <vector>

#include <Eigen/Core>

namespace tabletop::grasp {

struct LogisticParams {
  double c = 1.0;            // inverse regularisation strength (scikit-learn's C)
  int max_iterations = 100;  // Newton steps
  double tolerance = 1e-10;  // stop when the largest |Newton step| is below this
};

struct LogisticModel {
  Eigen::VectorXd w;
  double b = 0;
  int iterations = 0;
  bool converged = false;
  double decision(const Eigen::VectorXd& x) const { return w.dot(x) + b; }
  double probability(const Eigen::VectorXd& x) const;  // of the positive class
};

/// Rows of X are samples; labels are 0 or 1. Throws std::invalid_argument for no samples, a size
/// mismatch, a label other than 0 / 1, non-finite features, or c not > 0. One class only is fine
/// (the regulariser keeps w finite).
LogisticModel fit_logistic(const Eigen::MatrixXd& x, const std::vector<int>& labels,
                           const LogisticParams& params);

}  // namespace tabletop::grasp
