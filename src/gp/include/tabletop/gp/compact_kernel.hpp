#pragma once
// Compactly supported piecewise-polynomial (Wendland) covariance k_pp{D,q} of Rasmussen &
// Williams 2006, eq. 4.21: k(r) = sf^2 (1 - t)_+^(j + q) f_q(t), t = r / ell, j = floor(D / 2)
// + q + 1, with D the input dimension. It is positive definite in R^D, 2q times differentiable
// at the origin, and exactly zero for r >= ell, so K(X, X) is sparse when ell is small against
// the spread of X (the exact sparse GP of sparse_regression.hpp). For D = 2: q = 2 is Wendland's
// (1 - t)^6 (35 t^2 + 18 t + 3) / 3, q = 3 is (1 - t)^8 (32 t^3 + 25 t^2 + 8 t + 1).
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tabletop/gp/kernels.hpp"

namespace tabletop::gp {

class CompactKernel final : public Kernel {
 public:
  /// `q` in {0, 1, 2, 3}; init.length_scale is the support radius ell [input units] and
  /// init.signal_std is sf. theta = [log ell, log sf].
  CompactKernel(int input_dim, int q, const KernelInit& init = {});

  std::string name() const override { return "PP" + std::to_string(q_); }
  std::vector<std::string> param_names() const override { return {"log_ell", "log_sf"}; }
  std::unique_ptr<Kernel> clone() const override;

  Eigen::MatrixXd cross(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const override;
  Eigen::VectorXd diag(const Eigen::MatrixXd& x) const override;
  std::vector<Eigen::MatrixXd> gradients(const Eigen::MatrixXd& x) const override;
  void matrix_and_gradients(const Eigen::MatrixXd& x, Eigen::MatrixXd& k,
                            std::vector<Eigen::MatrixXd>& g) const override;

  int input_dim() const { return dim_; }
  int smoothness() const { return q_; }
  /// ell: k vanishes for Euclidean distances r >= ell.
  double support_radius() const;
  double signal_variance() const;
  /// k at Euclidean distance r >= 0 (exactly 0 for r >= support_radius()). cross() evaluates
  /// this same expression, so sparse and dense assemblies agree to the last bit.
  double at_distance(double r) const;

 private:
  double profile(double t) const;     // (1 - t)^(j + q) f_q(t) for t in [0, 1)
  double derivative(double t) const;  // d profile / dt for t in [0, 1)
  int dim_, q_;
  int exponent_;                  // j + q
  std::array<double, 4> coef_{};  // f_q(t) = sum_i coef_[i] t^i
};

/// A CompactKernel (k_pp{D,q}, D = input_dim) behind the Kernel interface. Throws
/// std::invalid_argument for q outside {0, 1, 2, 3} or input_dim < 1.
std::unique_ptr<CompactKernel> make_compact_kernel(int q, int input_dim = 2,
                                                   const KernelInit& init = {});

}  // namespace tabletop::gp
