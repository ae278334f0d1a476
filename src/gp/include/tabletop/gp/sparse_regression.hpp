#pragma once
// Approximate and sparse GP regression with Gaussian noise at fixed hyperparameters (kernel and
// noise std sigma), each with predictive mean and variance of f* (add sigma^2 for a noisy y*).
// Zero prior mean, as regression.hpp: centre y first if it has an offset.
//  * Subset of regressors (SR; Quinonero-Candela & Rasmussen 2005, sec. 4; thesis eq.
//    4.35-4.38): inducing inputs U (m rows, the active set) and all n data.
//    Sigma = (sigma^-2 K_uf K_fu + K_uu)^-1, mean = sigma^-2 K_*u Sigma K_uf y,
//    var = K_*u Sigma K_u*. O(n m^2) time, O(n m) memory.
//  * FITC (Snelson & Ghahramani 2006; Quinonero-Candela & Rasmussen 2005, sec. 6):
//    Lambda = diag(K_ff - Q_ff) + sigma^2 I, Q_ff = K_fu K_uu^-1 K_uf,
//    Sigma = (K_uu + K_uf Lambda^-1 K_fu)^-1, mean = K_*u Sigma K_uf Lambda^-1 y,
//    var = K_** - Q_** + K_*u Sigma K_u*, and log N(y | 0, Q_ff + Lambda). O(n m^2).
//  * Exact GP with a compactly supported kernel (CompactKernel) by sparse Cholesky (CHOLMOD,
//    supernodal) of K + sigma^2 I assembled from the pairs closer than the support radius.
// No I/O; bad arguments throw std::invalid_argument; numerical outcomes (jitter needed, matrix
// not positive definite) come back in the result structs.
#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "tabletop/gp/compact_kernel.hpp"
#include "tabletop/gp/kernels.hpp"
#include "tabletop/gp/regression.hpp"

namespace tabletop::gp {

/// Jitter on the diagonal of K_uu when a Cholesky factorisation fails. Attempt 0 uses none; then
/// first_relative * s, ten times more on each retry, while <= max_relative * s, with s the mean
/// of diag(K_uu). A factorisation counts as failed when LAPACK rejects it or when its smallest
/// squared pivot is below min_pivot_relative times the largest diagonal entry (condition number
/// beyond ~1 / min_pivot_relative: the solves would keep no reliable digit).
struct JitterOptions {
  double first_relative = 1e-10;
  double max_relative = 1e-4;
  double min_pivot_relative = 1e-12;
};

struct SrPosterior {
  // A = sigma^2 (K_uu + jitter I) + K_uf K_fu, so Sigma = sigma^2 A^-1.
  Eigen::MatrixXd chol;     // lower Cholesky factor of A (m x m)
  Eigen::VectorXd weights;  // A^-1 K_uf y: mean = K_*u weights
  double noise_std = 0;
  double jitter = 0;  // absolute jitter added to diag(K_uu) (0 when none was needed)
  int attempts = 0;   // Cholesky attempts made (1 when no jitter was needed)
  bool ok = false;    // false: A was not positive definite even at the largest jitter
};

/// SR posterior: `u` (m x d) inducing inputs, `x` (n x d) and `y` (n) the data, noise_std > 0.
SrPosterior sr_posterior(const Kernel& kernel, double noise_std, const Eigen::MatrixXd& u,
                         const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                         const JitterOptions& jitter = {});
/// SR prediction at the rows of x_star; `u` as given to sr_posterior. O(m^2) per query.
RegressionPrediction sr_predict(const Kernel& kernel, const Eigen::MatrixXd& u,
                                const SrPosterior& posterior, const Eigen::MatrixXd& x_star);

struct FitcPosterior {
  Eigen::MatrixXd chol_uu;  // lower Cholesky factor of K_uu + jitter I
  Eigen::MatrixXd chol_b;   // lower Cholesky factor of B = I + V Lambda^-1 V', V = L_uu^-1 K_uf
  Eigen::VectorXd weights;  // Sigma K_uf Lambda^-1 y: mean = K_*u weights
  Eigen::VectorXd lambda;   // diag(K_ff - Q_ff) (clamped at 0) + sigma^2, one per datum
  double log_marginal_likelihood = 0;  // log N(y | 0, Q_ff + Lambda)
  double jitter = 0;                   // absolute jitter added to diag(K_uu)
  int attempts = 0;                    // Cholesky attempts on K_uu
  bool ok = false;                     // false: no factorisation succeeded
};

/// FITC posterior and log marginal likelihood; arguments as sr_posterior.
FitcPosterior fitc_posterior(const Kernel& kernel, double noise_std, const Eigen::MatrixXd& u,
                             const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                             const JitterOptions& jitter = {});
RegressionPrediction fitc_predict(const Kernel& kernel, const Eigen::MatrixXd& u,
                                  const FitcPosterior& posterior, const Eigen::MatrixXd& x_star);

enum class SparseSolveStatus {
  kOk,
  kNotPositiveDefinite,  // CHOLMOD met a non-positive pivot (message names the column)
  kFailed,               // any other CHOLMOD failure (e.g. out of memory); see message
};
const char* to_string(SparseSolveStatus status);

struct CompactGpOptions {
  /// false: mean (and log marginal likelihood) only, skipping the per-query variance solves.
  bool with_variance = true;
  /// Queries whose variance right-hand sides are solved together: memory n x batch doubles.
  int variance_batch = 32;
};

struct CompactGpResult {
  SparseSolveStatus status = SparseSolveStatus::kFailed;
  std::string message;
  Eigen::VectorXd mean;                // predictive mean of f* (empty unless kOk)
  Eigen::VectorXd variance;            // predictive variance of f* (empty unless kOk and asked)
  double log_marginal_likelihood = 0;  // log N(y | 0, K + sigma^2 I) (when kOk)
  std::size_t nnz_lower = 0;           // stored entries of the lower triangle of K + sigma^2 I
  double nnz_factor = 0;               // nonzeros of the Cholesky factor (CHOLMOD's lnz)
};

/// Exact GP regression with a compact kernel, K + sigma^2 I sparse. Inputs of dimension 1 to 3
/// (neighbour search on a grid of cells one support radius wide, O(n * neighbours) rather than
/// O(n^2)); noise_std >= 0. Cost: analysis and supernodal factorisation (fill-reducing ordering
/// chosen by CHOLMOD), one solve for the mean, O(neighbours) per query for the mean; the
/// variance k** - k*' (K + sigma^2 I)^-1 k* needs ||L^-1 P k*||^2, one forward solve per query
/// with the sparse k* as a dense right-hand side: O(nnz(L)) each, O(queries * nnz(L)) in all,
/// usually far more than the fit: use with_variance = false when only the mean is needed.
CompactGpResult compact_gp_regression(const CompactKernel& kernel, double noise_std,
                                      const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                      const Eigen::MatrixXd& x_star,
                                      const CompactGpOptions& options = {});

}  // namespace tabletop::gp
