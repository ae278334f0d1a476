#include "tabletop/explore/variance_field.hpp"

#include <cmath>
#include <stdexcept>

#include "tabletop/gp/linalg.hpp"

namespace tabletop::explore {

VarianceField::VarianceField(const gp::Kernel& kernel, const Eigen::MatrixXd& x_train,
                             const gp::RegressionPosterior& posterior, Eigen::MatrixXd x_query,
                             Eigen::VectorXd base_variance)
    : kernel_(kernel), posterior_(posterior), x_query_(std::move(x_query)) {
  if (!posterior.ok) throw std::invalid_argument("VarianceField: the regressor has no posterior");
  k_query_train_ = kernel.cross(x_query_, x_train);
  if (base_variance.size() == 0) {
    Eigen::MatrixXd v = k_query_train_.transpose();
    gp::solve_lower(posterior.chol, v);
    base_variance = (kernel.diag(x_query_) - v.colwise().squaredNorm().transpose()).cwiseMax(0.0);
  }
  if (base_variance.size() != x_query_.rows())
    throw std::invalid_argument("VarianceField: base variance and query points differ in size");
  variance_ = std::move(base_variance);
}

void VarianceField::add(Eigen::Index q, double noise_variance) {
  if (q < 0 || q >= x_query_.rows()) throw std::out_of_range("VarianceField::add: no such point");
  if (!(noise_variance > 0)) throw std::invalid_argument("VarianceField::add: noise must be > 0");
  // The regressor's posterior covariance between every query point and q.
  Eigen::MatrixXd a = k_query_train_.row(q).transpose();
  gp::solve_lower(posterior_.chol, a);
  gp::solve_lower_transposed(posterior_.chol, a);
  Eigen::VectorXd k = kernel_.cross(x_query_, x_query_.row(q)).col(0) - k_query_train_ * a.col(0);
  // ... and given the points added since.
  for (const Eigen::VectorXd& u : u_) k -= u * u(q);
  const double s = variance_(q) + noise_variance;
  Eigen::VectorXd u = k / std::sqrt(s);
  variance_ = (variance_ - u.cwiseAbs2()).cwiseMax(0.0);
  u_.push_back(std::move(u));
}

}  // namespace tabletop::explore
