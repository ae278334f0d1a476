#pragma once
// Where the time of a Laplace GP classification goes: CPU time of the calling thread per part,
// and the work done (factorisations, solves), for benchmarks. Off unless a sink is set on the
// calling thread; then each part adds its thread CPU time to the sink.
#include <cstdint>

namespace tabletop::gp {

struct LaplaceProfile {
  double kernel_s = 0;              // Gram matrix and its derivatives (laplace_fit)
  double factor_s = 0;              // forming and factoring B = I + sW K sW (every Newton step)
  double mode_other_s = 0;          // the rest of mode finding: products, solves, likelihood terms
  double gradient_s = 0;            // alg. 5.1: B's inverse, the traces, the products
  double predict_kernel_s = 0;      // the cross-covariance of the test points
  double predict_solve_s = 0;       // the predictive variance's solve (or its grid products)
  double predict_other_s = 0;       // the mean, the rest of the variance, the probabilities
  std::int64_t factorizations = 0;  // Cholesky factorisations of an n x n B
  std::int64_t inverses = 0;        // inverses of B from its factor (gradients)
  double predict_flops = 0;         // of the predictive variance's dense algebra (solve or grid)
  std::int64_t kernel_entries = 0;  // kernel values computed (the symmetric half counted once)
};

/// Sets (or, with nullptr, clears) the calling thread's sink; returns the previous one.
LaplaceProfile* set_laplace_profile(LaplaceProfile* sink);
LaplaceProfile* laplace_profile();

/// Adds the thread CPU time of its lifetime to `*slot` when a sink is set, less the time of the
/// timers nested inside it (each part counts its own time only; nested parts are not counted
/// twice).
class ProfileTimer {
 public:
  explicit ProfileTimer(double LaplaceProfile::*slot);
  ~ProfileTimer();
  ProfileTimer(const ProfileTimer&) = delete;
  ProfileTimer& operator=(const ProfileTimer&) = delete;

 private:
  LaplaceProfile* sink_;
  double LaplaceProfile::*slot_;
  ProfileTimer* parent_ = nullptr;  // the enclosing timer, if any
  double start_ = 0, nested_ = 0;   // nested_: the time of the timers inside this one
};

}  // namespace tabletop::gp
