#include "tabletop/gp/laplace.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "grid_predict.hpp"
#include "tabletop/gp/linalg.hpp"
#include "tabletop/gp/profile.hpp"

namespace tabletop::gp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kLogSqrt2Pi = 0.91893853320467274178;

double normal_cdf(double z) { return 0.5 * std::erfc(-z / M_SQRT2); }

// log Phi(z) and r(z) = N(z) / Phi(z), stable for very negative z (asymptotic series).
void probit_terms(double z, double& log_phi, double& ratio) {
  if (z > -25.0) {
    const double phi = normal_cdf(z);
    log_phi = std::log(phi);
    ratio = std::exp(-0.5 * z * z - kLogSqrt2Pi - log_phi);
    return;
  }
  // Phi(z) ~ N(z)/(-z) (1 - 1/z^2 + 3/z^4) for z -> -inf.
  const double z2 = z * z;
  const double series = 1.0 - 1.0 / z2 + 3.0 / (z2 * z2);
  log_phi = -0.5 * z2 - kLogSqrt2Pi - std::log(-z) + std::log(series);
  ratio = -z / series;
}

// Log likelihood terms at f: sum log p, first derivative, W = -second derivative, third
// derivative (for the gradient of the marginal likelihood).
struct LikTerms {
  double log_p = 0;
  VectorXd d1, w, d3;
};

LikTerms likelihood_terms(Likelihood lik, const VectorXd& y, const VectorXd& f) {
  const Eigen::Index n = f.size();
  LikTerms t;
  t.d1.resize(n), t.w.resize(n), t.d3.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (lik == Likelihood::kProbit) {
      // R&W eq. 3.16 with z = y f: d/df = y r, W = r (z + r), d3 = -y dW/dz.
      const double z = y(i) * f(i);
      double log_phi, r;
      probit_terms(z, log_phi, r);
      t.log_p += log_phi;
      t.d1(i) = y(i) * r;
      t.w(i) = r * (z + r);
      t.d3(i) = -y(i) * r * (1.0 - (z + r) * (z + 2.0 * r));
    } else {
      // R&W eq. 3.15 with t = (y + 1) / 2 and pi = sigmoid(f).
      const double target = 0.5 * (y(i) + 1.0);
      const double pi =
          f(i) >= 0 ? 1.0 / (1.0 + std::exp(-f(i))) : std::exp(f(i)) / (1.0 + std::exp(f(i)));
      const double yf = y(i) * f(i);
      t.log_p += yf >= 0 ? -std::log1p(std::exp(-yf)) : yf - std::log1p(std::exp(yf));
      t.d1(i) = target - pi;
      t.w(i) = pi * (1.0 - pi);
      t.d3(i) = -pi * (1.0 - pi) * (1.0 - 2.0 * pi);
    }
  }
  return t;
}

// B = I + sW K sW, factored; false when not positive definite (it always is in exact
// arithmetic, W >= 0 for both log-concave likelihoods).
bool factor_b(const MatrixXd& k, const VectorXd& sw, MatrixXd& l) {
  ProfileTimer timer(&LaplaceProfile::factor_s);
  if (LaplaceProfile* p = laplace_profile()) ++p->factorizations;
  // Only the lower triangle is formed: potrf reads nothing else.
  const Eigen::Index n = k.rows();
  l.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    l.col(j).tail(n - j) = sw(j) * sw.tail(n - j).cwiseProduct(k.col(j).tail(n - j));
    l(j, j) += 1.0;
  }
  return cholesky_lower(l);
}

}  // namespace

Likelihood parse_likelihood(const std::string& name) {
  if (name == "probit") return Likelihood::kProbit;
  if (name == "logistic") return Likelihood::kLogistic;
  throw std::invalid_argument("unknown likelihood '" + name + "' (probit or logistic)");
}

std::string to_string(Likelihood l) { return l == Likelihood::kProbit ? "probit" : "logistic"; }

namespace {

// Alg. 3.1 on the Gram matrix k: the mode, W and B's factor in `fit`; the final likelihood
// terms in `t`, the objective Psi in `psi`. False when B is not positive definite at the mode.
bool find_mode(const MatrixXd& k, const VectorXd& y, Likelihood lik, const WarmStart* warm,
               const LaplaceOptions& options, LaplaceFit& fit, LikTerms& t, double& psi,
               MatrixXd& l) {
  const Eigen::Index n = k.rows();
  // The Newton point from f (alg. 3.1 lines 4-8), with B factored at f into l; false when B is
  // not positive definite.
  auto newton_point = [&](const VectorXd& f_from, const LikTerms& t_from, VectorXd& a_out) {
    const VectorXd sw = t_from.w.array().sqrt().matrix();
    if (!factor_b(k, sw, l)) return false;
    const VectorXd b = t_from.w.cwiseProduct(f_from) + t_from.d1;
    MatrixXd rhs = sw.cwiseProduct(symmetric_times(k, b));
    solve_lower(l, rhs);
    solve_lower_transposed(l, rhs);
    a_out = b - sw.cwiseProduct(rhs.col(0));
    return true;
  };
  auto objective = [&](const VectorXd& a_at, VectorXd& f_out, LikTerms& t_out) {
    f_out = symmetric_times(k, a_at);
    t_out = likelihood_terms(lik, y, f_out);
    return -0.5 * a_at.dot(f_out) + t_out.log_p;
  };
  // The start with the highest objective among: f = 0; f = K alpha of a previous mode; and one
  // Newton step from that mode's latent values (the mode moves little when the hyperparameters
  // do, while alpha = K^-1 f can change a lot).
  VectorXd a = VectorXd::Zero(n);
  VectorXd f = VectorXd::Zero(n);
  t = likelihood_terms(lik, y, f);
  psi = t.log_p;
  auto offer = [&](VectorXd a_c) {
    VectorXd f_c;
    LikTerms t_c;
    const double psi_c = objective(a_c, f_c, t_c);
    if (psi_c > psi) a = std::move(a_c), f = std::move(f_c), t = std::move(t_c), psi = psi_c;
  };
  if (warm && warm->alpha.size() == n && warm->f.size() == n) {
    offer(warm->alpha);
    VectorXd a_s;
    if (newton_point(warm->f, likelihood_terms(lik, y, warm->f), a_s)) {
      ++fit.newton_iterations;
      offer(std::move(a_s));
    }
  }
  for (int it = 0; it < options.max_newton_iterations; ++it) {
    VectorXd a_new;
    if (!newton_point(f, t, a_new)) break;
    // Step halving keeps the objective from decreasing.
    double psi_new = 0;
    VectorXd f_new;
    LikTerms t_new;
    for (int halving = 0; halving < 30; ++halving) {
      psi_new = objective(a_new, f_new, t_new);
      if (psi_new >= psi - 1e-12 * std::fabs(psi)) break;
      a_new = 0.5 * (a + a_new);
    }
    const double change = psi_new - psi;
    a = std::move(a_new), f = std::move(f_new), t = std::move(t_new), psi = psi_new;
    ++fit.newton_iterations;
    // Quadratic convergence: after a step that gained `change`, the remaining gap is
    // O(change^2), so a gain below sqrt(tolerance) leaves Psi within the tolerance.
    if (std::fabs(change) < std::sqrt(options.objective_tolerance)) {
      fit.converged = true;
      break;
    }
  }
  fit.alpha = a;
  fit.f_hat = f;
  fit.dlogp = t.d1;
  fit.sqrt_w = t.w.array().sqrt().matrix();
  if (!factor_b(k, fit.sqrt_w, l)) {
    fit.converged = false;
    fit.log_marginal_likelihood = -std::numeric_limits<double>::infinity();
    return false;
  }
  fit.chol_b = l;
  fit.log_marginal_likelihood = psi - l.diagonal().array().log().sum();
  return true;
}

}  // namespace

LaplaceFit laplace_fit_gram(const MatrixXd& k, const VectorXd& y, Likelihood lik,
                            const WarmStart* warm, const LaplaceOptions& options) {
  if (k.rows() != k.cols() || y.size() != k.rows())
    throw std::invalid_argument("laplace_fit_gram: labels and Gram matrix differ in size");
  LaplaceFit fit;
  LikTerms t;
  double psi = 0;
  MatrixXd l;
  const ProfileTimer timer(&LaplaceProfile::mode_other_s);  // factorisations count apart
  find_mode(k, y, lik, warm, options, fit, t, psi, l);
  return fit;
}

LaplaceFit laplace_fit(const Kernel& kernel, const MatrixXd& x, const VectorXd& y, Likelihood lik,
                       bool with_gradient, const WarmStart* warm, const LaplaceOptions& options) {
  const Eigen::Index n = x.rows();
  if (y.size() != n) throw std::invalid_argument("laplace_fit: labels and inputs differ in size");
  MatrixXd k;
  std::vector<MatrixXd> dk;
  {
    ProfileTimer timer(&LaplaceProfile::kernel_s);
    if (with_gradient)
      kernel.matrix_and_gradients(x, k, dk);
    else
      k = kernel.matrix(x);
    if (LaplaceProfile* p = laplace_profile()) p->kernel_entries += n * (n + 1) / 2;
  }
  LaplaceFit fit;
  LikTerms t;
  double psi = 0;
  MatrixXd l;
  bool found = false;
  {
    const ProfileTimer timer(&LaplaceProfile::mode_other_s);  // factorisations count apart
    found = find_mode(k, y, lik, warm, options, fit, t, psi, l);
  }
  if (!found || !with_gradient) return fit;
  ProfileTimer timer(&LaplaceProfile::gradient_s);
  if (LaplaceProfile* p = laplace_profile()) ++p->inverses;
  const VectorXd& a = fit.alpha;

  // Alg. 5.1 with R = sW B^-1 sW from one inverse (instead of two triangular solves with n
  // right-hand sides). diag((K^-1 + W)^-1) = (1 - diag(B^-1)) / W, from
  // K = sW^-1 (B - I) sW^-1; its rounding error, ~eps / W_i, is multiplied by d3_i = O(W_i).
  const VectorXd& sw = fit.sqrt_w;
  const MatrixXd b_inv = inverse_from_cholesky(l);
  const MatrixXd r = sw.asDiagonal() * b_inv * sw.asDiagonal();
  VectorXd sigma_diag(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = sw(i) * sw(i);
    sigma_diag(i) = w > 1e-300 ? (1.0 - b_inv(i, i)) / w : k(i, i);
  }
  // s2 = d log q / d f_hat = +1/2 diag((K^-1 + W)^-1) * d3: the -1/2 log|B| term gives
  // -1/2 [(K^-1 + W)^-1]_ii dW_ii/df_i with dW_ii/df_i = -d3_i. (Alg. 5.1 prints the sign with
  // W's derivative folded in; GPML and scikit-learn use this form, and the finite-difference
  // test pins it.)
  const VectorXd s2 = 0.5 * sigma_diag.cwiseProduct(t.d3);
  fit.lml_gradient.resize(static_cast<Eigen::Index>(dk.size()));
  for (std::size_t j = 0; j < dk.size(); ++j) {
    const MatrixXd& cj = dk[j];
    const double s1 = 0.5 * a.dot(symmetric_times(cj, a)) - 0.5 * (r.array() * cj.array()).sum();
    const VectorXd bj = symmetric_times(cj, t.d1);
    const VectorXd s3 = bj - symmetric_times(k, symmetric_times(r, bj));
    fit.lml_gradient(static_cast<Eigen::Index>(j)) = s1 + s2.dot(s3);
  }
  return fit;
}

LaplacePrediction laplace_predict(const Kernel& kernel, const MatrixXd& x, const LaplaceFit& fit,
                                  const MatrixXd& x_star, Likelihood lik) {
  const ProfileTimer timer(&LaplaceProfile::predict_other_s);  // kernel and solve count apart
  LaplacePrediction p;
  if (auto grid = detail::grid_terms(kernel, x, fit.dlogp, fit.sqrt_w, fit.chol_b, x_star)) {
    p.mean = std::move(grid->mean);
    p.variance = (kernel.diag(x_star) - grid->reduction).cwiseMax(0.0);
    if (LaplaceProfile* prof = laplace_profile()) prof->predict_flops += grid->flops;
  } else {
    MatrixXd ks;  // n x m
    {
      const ProfileTimer kernel_timer(&LaplaceProfile::predict_kernel_s);
      ks = kernel.cross(x, x_star);
      if (LaplaceProfile* prof = laplace_profile()) prof->kernel_entries += ks.size();
    }
    p.mean = ks.transpose() * fit.dlogp;
    MatrixXd v = fit.sqrt_w.asDiagonal() * ks;
    {
      const ProfileTimer solve_timer(&LaplaceProfile::predict_solve_s);
      solve_lower(fit.chol_b, v);
      if (LaplaceProfile* prof = laplace_profile())
        prof->predict_flops += static_cast<double>(v.cols()) * static_cast<double>(v.rows()) *
                               static_cast<double>(v.rows());
    }
    p.variance = (kernel.diag(x_star) - v.colwise().squaredNorm().transpose()).cwiseMax(0.0);
  }
  p.probability.resize(p.mean.size());
  // Logistic: sigmoid(f) ~ sum_i c_i Phi(kappa_i f) with kappa_i = sqrt(2) lambda_i, whose
  // Gaussian average is sum_i c_i Phi(kappa_i mu / sqrt(1 + kappa_i^2 s^2)).
  static constexpr double kLambda[5] = {0.41, 0.4, 0.37, 0.44, 0.39};
  static constexpr double kCoef[5] = {-1854.8214151, 3516.89893646, 221.29346712, 128.12323805,
                                      -2010.49422654};
  for (Eigen::Index i = 0; i < p.mean.size(); ++i) {
    const double mu = p.mean(i), s2 = p.variance(i);
    if (lik == Likelihood::kProbit) {
      p.probability(i) = normal_cdf(mu / std::sqrt(1.0 + s2));
    } else {
      double sum = 0;
      for (int j = 0; j < 5; ++j) {
        const double kappa = M_SQRT2 * kLambda[j];
        sum += kCoef[j] * normal_cdf(kappa * mu / std::sqrt(1.0 + kappa * kappa * s2));
      }
      p.probability(i) = std::clamp(sum, 0.0, 1.0);
    }
  }
  return p;
}

}  // namespace tabletop::gp
