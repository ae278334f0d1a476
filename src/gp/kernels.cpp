#include "tabletop/gp/kernels.hpp"

#include <cmath>
#include <stdexcept>

#include "vector_exp.hpp"

namespace tabletop::gp {
namespace {

using Eigen::ArrayXXd;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Sum over dimensions of ((a_k - b_k) * inv_ell_k)^2, computed directly (no |a|^2 + |b|^2 - 2ab
// cancellation), so close points keep full relative accuracy.
MatrixXd scaled_sq_dist(const MatrixXd& a, const MatrixXd& b, const VectorXd& inv_ell) {
  MatrixXd d = MatrixXd::Zero(a.rows(), b.rows());
  for (Eigen::Index k = 0; k < a.cols(); ++k) {
    const double s = inv_ell(k);
    for (Eigen::Index j = 0; j < b.rows(); ++j) {
      const double bj = b(j, k);
      for (Eigen::Index i = 0; i < a.rows(); ++i) {
        const double t = (a(i, k) - bj) * s;
        d(i, j) += t * t;
      }
    }
  }
  return d;
}

MatrixXd sq_dist_dim(const MatrixXd& a, const MatrixXd& b, Eigen::Index k, double inv_ell) {
  MatrixXd d(a.rows(), b.rows());
  for (Eigen::Index j = 0; j < b.rows(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const double t = (a(i, k) - b(j, k)) * inv_ell;
      d(i, j) = t * t;
    }
  return d;
}

// One input dimension's factor of an SE kernel: scale * exp(-((a_i - b_j) inv_ell)^2 / 2).
MatrixXd se_axis(const VectorXd& a, const VectorXd& b, double inv_ell, double scale) {
  return scale * detail::exp_of_scaled(sq_dist_dim(a, b, 0, inv_ell), -0.5).matrix();
}

void check_axis(int d, int dim, const std::string& who) {
  if (d < 0 || d >= dim)
    throw std::invalid_argument(who + ": axis " + std::to_string(d) + " of " + std::to_string(dim) +
                                " input dimensions");
}

void check_dims(const MatrixXd& a, const MatrixXd& b, Eigen::Index d, const std::string& who) {
  if (a.cols() != d || b.cols() != d)
    throw std::invalid_argument(who + ": inputs have " + std::to_string(a.cols()) + " and " +
                                std::to_string(b.cols()) + " columns, kernel expects " +
                                std::to_string(d));
}

// Isotropic stationary kernels: k = sf^2 g(r / ell) with theta = [log ell, log sf] (+ extras).
class Isotropic : public Kernel {
 public:
  Isotropic(int dim, const KernelInit& init, int extra) : dim_(dim) {
    theta_.resize(2 + extra);
    theta_(0) = std::log(init.length_scale);
    theta_(1) = std::log(init.signal_std);
  }
  MatrixXd cross(const MatrixXd& a, const MatrixXd& b) const override {
    check_dims(a, b, dim_, name());
    const ArrayXXd d = scaled_sq_dist(a, b, VectorXd::Constant(dim_, std::exp(-theta_(0))));
    return sf2() * profile(d).matrix();
  }
  VectorXd diag(const MatrixXd& x) const override {
    return VectorXd::Constant(x.rows(), sf2() * profile(ArrayXXd::Zero(1, 1))(0, 0));
  }
  std::vector<MatrixXd> gradients(const MatrixXd& x) const override {
    MatrixXd k;
    std::vector<MatrixXd> g;
    matrix_and_gradients(x, k, g);
    return g;
  }
  void matrix_and_gradients(const MatrixXd& x, MatrixXd& k,
                            std::vector<MatrixXd>& g) const override {
    check_dims(x, x, dim_, name());
    const ArrayXXd d = scaled_sq_dist(x, x, VectorXd::Constant(dim_, std::exp(-theta_(0))));
    const ArrayXXd p = profile(d);
    k = sf2() * p.matrix();
    g.clear();
    g.push_back(sf2() * dprofile_dlogell(d, p).matrix());
    g.push_back(2.0 * k);
    extra_gradients(d, p, g);
  }

 protected:
  double sf2() const { return std::exp(2.0 * theta_(1)); }
  // g as a function of the scaled squared distance D = r^2 / ell^2, and d g / d log ell given
  // g itself (so no second pass of exponentials).
  virtual ArrayXXd profile(const ArrayXXd& d) const = 0;
  virtual ArrayXXd dprofile_dlogell(const ArrayXXd& d, const ArrayXXd& g) const = 0;
  virtual void extra_gradients(const ArrayXXd&, const ArrayXXd&, std::vector<MatrixXd>&) const {}
  int dim_;
};

class SquaredExponential : public Isotropic {
 public:
  SquaredExponential(int dim, const KernelInit& init) : Isotropic(dim, init, 0) {}
  std::string name() const override { return "SE"; }
  std::vector<std::string> param_names() const override { return {"log_ell", "log_sf"}; }
  std::unique_ptr<Kernel> clone() const override {
    return std::make_unique<SquaredExponential>(*this);
  }
  bool separable() const override { return true; }
  MatrixXd axis_cross(const VectorXd& a, const VectorXd& b, int d) const override {
    check_axis(d, dim_, name());
    return se_axis(a, b, std::exp(-theta_(0)), d == 0 ? sf2() : 1.0);
  }

 protected:
  ArrayXXd profile(const ArrayXXd& d) const override { return detail::exp_of_scaled(d, -0.5); }
  ArrayXXd dprofile_dlogell(const ArrayXXd& d, const ArrayXXd& g) const override { return d * g; }
};

// Matern with nu = 1/2, 3/2, 5/2 (R&W eq. 4.17), t = sqrt(2 nu) r / ell.
class Matern : public Isotropic {
 public:
  Matern(int dim, const KernelInit& init, int twice_nu)
      : Isotropic(dim, init, 0), twice_nu_(twice_nu) {}
  std::string name() const override { return "Mat" + std::to_string(twice_nu_); }
  std::vector<std::string> param_names() const override { return {"log_ell", "log_sf"}; }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<Matern>(*this); }

 protected:
  ArrayXXd profile(const ArrayXXd& d) const override {
    const ArrayXXd t = std::sqrt(double(twice_nu_)) * d.sqrt();
    ArrayXXd e = detail::exp_of_scaled(t, -1.0);
    if (twice_nu_ == 1) return e;
    if (twice_nu_ == 3) return (1.0 + t) * e;
    return (1.0 + t + t.square() / 3.0) * e;
  }
  ArrayXXd dprofile_dlogell(const ArrayXXd& d, const ArrayXXd& g) const override {
    // dt / d log ell = -t, so d g / d log ell = -t g'(t); with e = exp(-t) recovered from g.
    const ArrayXXd t = std::sqrt(double(twice_nu_)) * d.sqrt();
    if (twice_nu_ == 1) return t * g;
    if (twice_nu_ == 3) return t.square() * g / (1.0 + t);
    return t.square() * (1.0 + t) * g / (3.0 * (1.0 + t + t.square() / 3.0));
  }
  int twice_nu_;
};

// Rational quadratic (R&W eq. 4.19): g = (1 + D / (2 alpha))^-alpha, theta += log alpha.
class RationalQuadratic : public Isotropic {
 public:
  RationalQuadratic(int dim, const KernelInit& init) : Isotropic(dim, init, 1) {
    theta_(2) = std::log(init.rq_alpha);
  }
  std::string name() const override { return "RQ"; }
  std::vector<std::string> param_names() const override {
    return {"log_ell", "log_sf", "log_alpha"};
  }
  std::unique_ptr<Kernel> clone() const override {
    return std::make_unique<RationalQuadratic>(*this);
  }

 protected:
  double alpha() const { return std::exp(theta_(2)); }
  ArrayXXd profile(const ArrayXXd& d) const override {
    return (1.0 + d / (2.0 * alpha())).pow(-alpha());
  }
  ArrayXXd dprofile_dlogell(const ArrayXXd& d, const ArrayXXd& g) const override {
    const ArrayXXd u = 1.0 + d / (2.0 * alpha());
    return g / u * d;  // u^(-alpha - 1) D
  }
  void extra_gradients(const ArrayXXd& d, const ArrayXXd& p,
                       std::vector<MatrixXd>& g) const override {
    const double a = alpha();
    const ArrayXXd u = 1.0 + d / (2.0 * a);
    g.push_back(sf2() * (p * (-a * u.log() + d / (2.0 * u))).matrix());
  }
};

// SE with one length scale per input dimension: theta = [log ell_1..d, log sf].
class SquaredExponentialArd : public Kernel {
 public:
  SquaredExponentialArd(int dim, const KernelInit& init) : dim_(dim) {
    theta_ = VectorXd::Constant(dim + 1, std::log(init.length_scale));
    theta_(dim) = std::log(init.signal_std);
  }
  std::string name() const override { return "SEARD"; }
  std::vector<std::string> param_names() const override {
    std::vector<std::string> n;
    for (int k = 0; k < dim_; ++k) n.push_back("log_ell" + std::to_string(k + 1));
    n.push_back("log_sf");
    return n;
  }
  std::unique_ptr<Kernel> clone() const override {
    return std::make_unique<SquaredExponentialArd>(*this);
  }
  MatrixXd cross(const MatrixXd& a, const MatrixXd& b) const override {
    check_dims(a, b, dim_, name());
    return sf2() * detail::exp_of_scaled(scaled_sq_dist(a, b, inv_ell()), -0.5).matrix();
  }
  VectorXd diag(const MatrixXd& x) const override { return VectorXd::Constant(x.rows(), sf2()); }
  bool separable() const override { return true; }
  MatrixXd axis_cross(const VectorXd& a, const VectorXd& b, int d) const override {
    check_axis(d, dim_, name());
    return se_axis(a, b, std::exp(-theta_(d)), d == 0 ? sf2() : 1.0);
  }
  std::vector<MatrixXd> gradients(const MatrixXd& x) const override {
    check_dims(x, x, dim_, name());
    const VectorXd s = inv_ell();
    const MatrixXd k = cross(x, x);
    std::vector<MatrixXd> g;
    for (int d = 0; d < dim_; ++d)
      g.push_back((k.array() * sq_dist_dim(x, x, d, s(d)).array()).matrix());
    g.push_back(2.0 * k);
    return g;
  }

 private:
  double sf2() const { return std::exp(2.0 * theta_(dim_)); }
  VectorXd inv_ell() const { return (-theta_.head(dim_).array()).exp().matrix(); }
  int dim_;
};

// Neural-network (arcsine) kernel, R&W eq. 4.29, on augmented inputs (1, x) with
// Sigma = diag(sigma0^2, sigma^2 I): k = sf^2 (2/pi) asin(2 x~'S z~ / sqrt((1 + 2 x~'S x~)(1 + 2
// z~'S z~))). theta = [log sigma0, log sigma, log sf].
class NeuralNetwork : public Kernel {
 public:
  NeuralNetwork(int dim, const KernelInit& init) : dim_(dim) {
    theta_.resize(3);
    theta_ << std::log(init.nn_sigma0), std::log(init.nn_sigma), std::log(init.signal_std);
  }
  std::string name() const override { return "NN"; }
  std::vector<std::string> param_names() const override {
    return {"log_sigma0", "log_sigma", "log_sf"};
  }
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<NeuralNetwork>(*this); }
  MatrixXd cross(const MatrixXd& a, const MatrixXd& b) const override {
    check_dims(a, b, dim_, name());
    Parts p = parts(a, b);
    return sf2() * (2.0 / M_PI) * p.z.asin().matrix();
  }
  VectorXd diag(const MatrixXd& x) const override {
    const double s02 = std::exp(2 * theta_(0)), s2 = std::exp(2 * theta_(1));
    const Eigen::ArrayXd q = 2.0 * (s02 + s2 * x.rowwise().squaredNorm().array());
    return (sf2() * (2.0 / M_PI) * (q / (1.0 + q)).asin()).matrix();
  }
  std::vector<MatrixXd> gradients(const MatrixXd& x) const override {
    check_dims(x, x, dim_, name());
    const Parts p = parts(x, x);
    const double s02 = std::exp(2 * theta_(0)), s2 = std::exp(2 * theta_(1));
    const ArrayXXd dk_dz = sf2() * (2.0 / M_PI) / (1.0 - p.z.square()).sqrt();
    const ArrayXXd sqrt_bc = (p.b.replicate(1, p.c.cols()) * p.c.replicate(p.b.rows(), 1)).sqrt();
    auto dz = [&](const ArrayXXd& da, const Eigen::ArrayXd& db, const Eigen::RowVectorXd& dc) {
      return ArrayXXd(da / sqrt_bc - 0.5 * p.z *
                                         ((db / p.b.col(0)).replicate(1, p.c.cols()) +
                                          (dc.array() / p.c.row(0)).replicate(p.b.rows(), 1)));
    };
    // d(sigma0^2)/d log sigma0 = 2 sigma0^2: a, b, c each gain 2 * 2 sigma0^2.
    const Eigen::Index n = x.rows();
    const ArrayXXd da0 = ArrayXXd::Constant(n, n, 4 * s02);
    const Eigen::ArrayXd db0 = Eigen::ArrayXd::Constant(n, 4 * s02);
    const ArrayXXd dot = (x * x.transpose()).array();
    const Eigen::ArrayXd sq = x.rowwise().squaredNorm().array();
    std::vector<MatrixXd> g;
    g.push_back((dk_dz * dz(da0, db0, db0.matrix().transpose())).matrix());
    g.push_back(
        (dk_dz * dz(4 * s2 * dot, 4 * s2 * sq, (4 * s2 * sq).matrix().transpose())).matrix());
    g.push_back(2.0 * sf2() * (2.0 / M_PI) * p.z.asin().matrix());
    return g;
  }

 private:
  struct Parts {
    ArrayXXd z;         // the asin argument
    Eigen::ArrayXXd b;  // 1 + 2 x~'S x~ per row of a (column vector)
    Eigen::ArrayXXd c;  // 1 + 2 z~'S z~ per row of b (row vector)
  };
  Parts parts(const MatrixXd& a, const MatrixXd& b) const {
    const double s02 = std::exp(2 * theta_(0)), s2 = std::exp(2 * theta_(1));
    Parts p;
    const ArrayXXd num = 2.0 * (s02 + s2 * (a * b.transpose()).array());
    p.b = (1.0 + 2.0 * (s02 + s2 * a.rowwise().squaredNorm().array())).matrix();
    p.c = (1.0 + 2.0 * (s02 + s2 * b.rowwise().squaredNorm().array())).matrix().transpose();
    p.z = num / (p.b.replicate(1, b.rows()) * p.c.replicate(a.rows(), 1)).sqrt();
    return p;
  }
  double sf2() const { return std::exp(2.0 * theta_(2)); }
  int dim_;
};

}  // namespace

MatrixXd Kernel::axis_cross(const VectorXd&, const VectorXd&, int) const {
  throw std::logic_error(name() + " does not factor over the input dimensions");
}

void Kernel::set_params(const VectorXd& theta) {
  if (theta.size() != theta_.size())
    throw std::invalid_argument(name() + ": expected " + std::to_string(theta_.size()) +
                                " hyperparameters, got " + std::to_string(theta.size()));
  theta_ = theta;
}

const std::vector<std::string>& kernel_names() {
  static const std::vector<std::string> kNames{"SE", "SEARD", "Mat1", "Mat3", "Mat5", "RQ", "NN"};
  return kNames;
}

std::unique_ptr<Kernel> make_kernel(const std::string& name, int input_dim,
                                    const KernelInit& init) {
  if (name == "SE") return std::make_unique<SquaredExponential>(input_dim, init);
  if (name == "SEARD") return std::make_unique<SquaredExponentialArd>(input_dim, init);
  if (name == "Mat1") return std::make_unique<Matern>(input_dim, init, 1);
  if (name == "Mat3") return std::make_unique<Matern>(input_dim, init, 3);
  if (name == "Mat5") return std::make_unique<Matern>(input_dim, init, 5);
  if (name == "RQ") return std::make_unique<RationalQuadratic>(input_dim, init);
  if (name == "NN") return std::make_unique<NeuralNetwork>(input_dim, init);
  throw std::invalid_argument("make_kernel: unknown kernel '" + name + "'");
}

}  // namespace tabletop::gp
