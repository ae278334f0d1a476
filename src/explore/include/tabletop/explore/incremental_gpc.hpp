#pragma once
// The GP map of exploration: a Laplace GP classifier whose hyperparameters are learned once (on
// the camera's training cells) and then kept, while the haptic measurements arrive. Each update
// extends the Gram matrix by the new points' rows only, and finds the new mode starting from the
// previous one (its alpha, and the previous model's latent mean at the new points), so a step
// costs a few Newton iterations instead of a fit from scratch.
#include <Eigen/Core>
#include <cstddef>
#include <memory>

#include "tabletop/gp/kernels.hpp"
#include "tabletop/gp/laplace.hpp"

namespace tabletop::explore {

/// What an update cost and how it ended (recorded per step by the study).
struct GpUpdate {
  std::size_t points = 0;         // training points after the update
  int newton_iterations = 0;      // B factorisations spent on the mode
  bool converged = false;         // Newton's objective change fell below the tolerance
  bool positive_definite = true;  // B factored at the mode (it always is with W >= 0)
  double seconds = 0;
};

class IncrementalGpc {
 public:
  /// `kernel` holds the hyperparameters (learned beforehand); they are never changed.
  IncrementalGpc(std::unique_ptr<gp::Kernel> kernel, gp::Likelihood likelihood,
                 gp::LaplaceOptions options = {});
  /// A copy holding its own kernel (the same hyperparameters): the map before a step, kept.
  IncrementalGpc(const IncrementalGpc& other);
  IncrementalGpc& operator=(const IncrementalGpc&) = delete;
  IncrementalGpc(IncrementalGpc&&) = default;
  IncrementalGpc& operator=(IncrementalGpc&&) = default;

  /// Adds labelled points (labels -1 / +1) and finds the mode again. `warm` false: from f = 0
  /// (the from-scratch fit, for comparison).
  GpUpdate add(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, bool warm = true);

  gp::LaplacePrediction predict(const Eigen::MatrixXd& x_star) const;
  std::size_t size() const { return static_cast<std::size_t>(y_.size()); }
  const gp::LaplaceFit& fit() const { return fit_; }
  const gp::Kernel& kernel() const { return *kernel_; }

 private:
  std::unique_ptr<gp::Kernel> kernel_;
  gp::Likelihood likelihood_;
  gp::LaplaceOptions options_;
  Eigen::MatrixXd x_, k_;
  Eigen::VectorXd y_;
  gp::LaplaceFit fit_;
};

}  // namespace tabletop::explore
