#pragma once
// Covariance functions of the thesis's appendix A, each with a signal variance, and their
// analytic gradients with respect to the log hyperparameters (the parametrisation used for
// optimisation, as in GPML). Inputs are the rows of an n x d matrix.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace tabletop::gp {

/// Starting values of the hyperparameters (natural units, not logs).
struct KernelInit {
  double length_scale = 3.0;  // [input units] SE, SEARD (every dimension), Matern, RQ
  double signal_std = 1.0;    // sf: k(x, x) = sf^2 for the stationary kernels
  double rq_alpha = 1.0;      // RQ shape
  double nn_sigma0 = 1.0;     // NN: prior std of the bias weight (augmented input 1)
  double nn_sigma = 0.05;     // NN: prior std of the input weights [1 / input units]
};

class Kernel {
 public:
  virtual ~Kernel() = default;
  virtual std::string name() const = 0;
  /// Names of the log hyperparameters, e.g. {"log_ell", "log_sf"}.
  virtual std::vector<std::string> param_names() const = 0;
  virtual std::unique_ptr<Kernel> clone() const = 0;

  const Eigen::VectorXd& params() const { return theta_; }
  void set_params(const Eigen::VectorXd& theta);
  int num_params() const { return static_cast<int>(theta_.size()); }

  /// K(A, B): rows of A against rows of B.
  virtual Eigen::MatrixXd cross(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const = 0;
  Eigen::MatrixXd matrix(const Eigen::MatrixXd& x) const { return cross(x, x); }
  /// k(x_i, x_i) for each row.
  virtual Eigen::VectorXd diag(const Eigen::MatrixXd& x) const = 0;
  /// dK(X, X) / d theta_k for every log hyperparameter k, in param_names() order.
  virtual std::vector<Eigen::MatrixXd> gradients(const Eigen::MatrixXd& x) const = 0;
  /// K(X, X) and its gradients together (kernels override it to share the distance work).
  virtual void matrix_and_gradients(const Eigen::MatrixXd& x, Eigen::MatrixXd& k,
                                    std::vector<Eigen::MatrixXd>& g) const {
    k = matrix(x);
    g = gradients(x);
  }
  /// True for kernels that factor over the input dimensions, k(x, x') = prod_d k_d(x_d, x'_d)
  /// (SE and SEARD); then axis_cross gives the factors.
  virtual bool separable() const { return false; }
  /// k_d(a_i, b_j) for values a, b of input dimension d, the signal variance folded into d = 0,
  /// so that K(A, B)_ij = prod_d axis_cross(A.col(d), B.col(d), d)_ij up to rounding. Throws for
  /// a kernel that is not separable.
  virtual Eigen::MatrixXd axis_cross(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                     int d) const;

 protected:
  Eigen::VectorXd theta_;
};

/// The kernel names accepted by make_kernel, in the thesis's order.
const std::vector<std::string>& kernel_names();
/// SE, SEARD, Mat1, Mat3, Mat5, RQ or NN for inputs of dimension `input_dim`.
std::unique_ptr<Kernel> make_kernel(const std::string& name, int input_dim,
                                    const KernelInit& init = {});

}  // namespace tabletop::gp
