#include "tabletop/explore/incremental_gpc.hpp"

#include <chrono>
#include <stdexcept>

namespace tabletop::explore {

IncrementalGpc::IncrementalGpc(std::unique_ptr<gp::Kernel> kernel, gp::Likelihood likelihood,
                               gp::LaplaceOptions options)
    : kernel_(std::move(kernel)), likelihood_(likelihood), options_(options) {}

GpUpdate IncrementalGpc::add(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, bool warm) {
  if (x.rows() != y.size()) throw std::invalid_argument("IncrementalGpc::add: x and y differ");
  if (x_.size() && x.cols() != x_.cols())
    throw std::invalid_argument("IncrementalGpc::add: input dimension changed");
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Index n = y_.size(), m = y.size();
  // K grows by the new rows and columns; the old block is kept as it is.
  Eigen::MatrixXd k(n + m, n + m);
  k.topLeftCorner(n, n) = k_;
  if (n > 0) {
    const Eigen::MatrixXd cross = kernel_->cross(x_, x);  // n x m
    k.topRightCorner(n, m) = cross;
    k.bottomLeftCorner(m, n) = cross.transpose();
  }
  k.bottomRightCorner(m, m) = kernel_->matrix(x);
  gp::WarmStart start;
  const bool use_warm = warm && n > 0 && fit_.alpha.size() == n;
  if (use_warm) {
    // The previous mode, and at the new points the previous model's latent mean K_new,old alpha.
    start.alpha = Eigen::VectorXd::Zero(n + m);
    start.alpha.head(n) = fit_.alpha;
    start.f.resize(n + m);
    start.f.head(n) = fit_.f_hat;
    start.f.tail(m) = k.bottomLeftCorner(m, n) * fit_.alpha;
  }
  Eigen::MatrixXd xs(n + m, x.cols());
  if (n > 0) xs.topRows(n) = x_;
  xs.bottomRows(m) = x;
  Eigen::VectorXd ys(n + m);
  ys.head(n) = y_;
  ys.tail(m) = y;
  fit_ = gp::laplace_fit_gram(k, ys, likelihood_, use_warm ? &start : nullptr, options_);
  x_ = std::move(xs);
  y_ = std::move(ys);
  k_ = std::move(k);
  GpUpdate u;
  u.points = static_cast<std::size_t>(y_.size());
  u.newton_iterations = fit_.newton_iterations;
  u.converged = fit_.converged;
  u.positive_definite = fit_.chol_b.size() > 0;
  u.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return u;
}

IncrementalGpc::IncrementalGpc(const IncrementalGpc& o)
    : kernel_(o.kernel_->clone()),
      likelihood_(o.likelihood_),
      options_(o.options_),
      x_(o.x_),
      k_(o.k_),
      y_(o.y_),
      fit_(o.fit_) {}

gp::LaplacePrediction IncrementalGpc::predict(const Eigen::MatrixXd& x_star) const {
  return gp::laplace_predict(*kernel_, x_, fit_, x_star, likelihood_);
}

}  // namespace tabletop::explore
