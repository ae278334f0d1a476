#include "tabletop/gp/compact_kernel.hpp"

#include <cmath>
#include <stdexcept>

namespace tabletop::gp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

void check_columns(const MatrixXd& a, const MatrixXd& b, int dim, const char* who) {
  if (a.cols() != dim || b.cols() != dim)
    throw std::invalid_argument(std::string(who) + ": inputs have " + std::to_string(a.cols()) +
                                " and " + std::to_string(b.cols()) + " columns, kernel expects " +
                                std::to_string(dim));
}

// Euclidean distance between row i of a and row j of b, summed directly (no |a|^2 + |b|^2 - 2ab
// cancellation).
double distance(const MatrixXd& a, Eigen::Index i, const MatrixXd& b, Eigen::Index j) {
  double s = 0;
  for (Eigen::Index k = 0; k < a.cols(); ++k) {
    const double t = a(i, k) - b(j, k);
    s += t * t;
  }
  return std::sqrt(s);
}

}  // namespace

CompactKernel::CompactKernel(int input_dim, int q, const KernelInit& init)
    : dim_(input_dim), q_(q) {
  if (input_dim < 1)
    throw std::invalid_argument("CompactKernel: input_dim must be >= 1, got " +
                                std::to_string(input_dim));
  if (q < 0 || q > 3)
    throw std::invalid_argument("CompactKernel: q must be 0, 1, 2 or 3, got " + std::to_string(q));
  if (!(init.length_scale > 0) || !std::isfinite(init.length_scale))
    throw std::invalid_argument("CompactKernel: length_scale (support radius) must be > 0, got " +
                                std::to_string(init.length_scale));
  if (!(init.signal_std > 0) || !std::isfinite(init.signal_std))
    throw std::invalid_argument("CompactKernel: signal_std must be > 0, got " +
                                std::to_string(init.signal_std));
  // R&W eq. 4.21 with j = floor(D / 2) + q + 1.
  const double j = static_cast<double>(dim_ / 2 + q_ + 1);
  exponent_ = dim_ / 2 + 2 * q_ + 1;
  coef_ = {1.0, 0.0, 0.0, 0.0};
  if (q_ == 1) {
    coef_[1] = j + 1;
  } else if (q_ == 2) {
    coef_[1] = j + 2;
    coef_[2] = (j * j + 4 * j + 3) / 3.0;
  } else if (q_ == 3) {
    coef_[1] = j + 3;
    coef_[2] = (6 * j * j + 36 * j + 45) / 15.0;
    coef_[3] = (j * j * j + 9 * j * j + 23 * j + 15) / 15.0;
  }
  theta_.resize(2);
  theta_ << std::log(init.length_scale), std::log(init.signal_std);
}

std::unique_ptr<Kernel> CompactKernel::clone() const {
  return std::make_unique<CompactKernel>(*this);
}

double CompactKernel::support_radius() const { return std::exp(theta_(0)); }
double CompactKernel::signal_variance() const { return std::exp(2.0 * theta_(1)); }

double CompactKernel::profile(double t) const {
  const double f = coef_[0] + t * (coef_[1] + t * (coef_[2] + t * coef_[3]));
  return std::pow(1.0 - t, exponent_) * f;
}

double CompactKernel::derivative(double t) const {
  // d/dt [(1 - t)^p f] = (1 - t)^(p - 1) [(1 - t) f' - p f].
  const double f = coef_[0] + t * (coef_[1] + t * (coef_[2] + t * coef_[3]));
  const double df = coef_[1] + t * (2 * coef_[2] + t * 3 * coef_[3]);
  return std::pow(1.0 - t, exponent_ - 1) * ((1.0 - t) * df - exponent_ * f);
}

double CompactKernel::at_distance(double r) const {
  const double t = r / support_radius();
  return t < 1.0 ? signal_variance() * profile(t) : 0.0;
}

MatrixXd CompactKernel::cross(const MatrixXd& a, const MatrixXd& b) const {
  check_columns(a, b, dim_, "CompactKernel::cross");
  MatrixXd k(a.rows(), b.rows());
  for (Eigen::Index j = 0; j < b.rows(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) k(i, j) = at_distance(distance(a, i, b, j));
  return k;
}

VectorXd CompactKernel::diag(const MatrixXd& x) const {
  check_columns(x, x, dim_, "CompactKernel::diag");
  return VectorXd::Constant(x.rows(), signal_variance());
}

std::vector<MatrixXd> CompactKernel::gradients(const MatrixXd& x) const {
  MatrixXd k;
  std::vector<MatrixXd> g;
  matrix_and_gradients(x, k, g);
  return g;
}

void CompactKernel::matrix_and_gradients(const MatrixXd& x, MatrixXd& k,
                                         std::vector<MatrixXd>& g) const {
  check_columns(x, x, dim_, "CompactKernel::matrix_and_gradients");
  const Eigen::Index n = x.rows();
  const double ell = support_radius(), sf2 = signal_variance();
  k.resize(n, n);
  MatrixXd d_log_ell(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const double r = distance(x, i, x, j);
      const double t = r / ell;
      if (t < 1.0) {
        k(i, j) = sf2 * profile(t);
        d_log_ell(i, j) = -sf2 * t * derivative(t);  // dt / d log ell = -t
      } else {
        k(i, j) = 0.0;
        d_log_ell(i, j) = 0.0;
      }
    }
  g.clear();
  g.push_back(std::move(d_log_ell));
  g.push_back(2.0 * k);
}

std::unique_ptr<CompactKernel> make_compact_kernel(int q, int input_dim, const KernelInit& init) {
  return std::make_unique<CompactKernel>(input_dim, q, init);
}

}  // namespace tabletop::gp
