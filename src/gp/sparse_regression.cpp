#include "tabletop/gp/sparse_regression.hpp"

#include <suitesparse/cholmod.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "jitter.hpp"
#include "tabletop/gp/blocks.hpp"
#include "tabletop/gp/linalg.hpp"

namespace tabletop::gp {
namespace {

using detail::factor_with_jitter;
using detail::Factored;
using detail::jitter_scale;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kLog2Pi = 1.8378770664093454836;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void check_finite(const MatrixXd& m, const std::string& who, const char* field) {
  if (!m.allFinite()) throw std::invalid_argument(who + ": " + field + " has non-finite entries");
}

void check_inducing_arguments(const std::string& who, double noise_std, const MatrixXd& u,
                              const MatrixXd& x, const VectorXd& y, const JitterOptions& jitter) {
  if (!(noise_std > 0) || !std::isfinite(noise_std))
    throw std::invalid_argument(who + ": noise_std must be finite and > 0, got " + num(noise_std));
  if (u.rows() < 1) throw std::invalid_argument(who + ": u must have at least one row, got 0");
  if (x.cols() != u.cols())
    throw std::invalid_argument(who + ": x has " + std::to_string(x.cols()) + " columns, u has " +
                                std::to_string(u.cols()));
  if (y.size() != x.rows())
    throw std::invalid_argument(who + ": y has " + std::to_string(y.size()) + " entries, x has " +
                                std::to_string(x.rows()) + " rows");
  check_finite(u, who, "u");
  check_finite(x, who, "x");
  check_finite(y, who, "y");
  if (!(jitter.first_relative > 0) || !std::isfinite(jitter.first_relative))
    throw std::invalid_argument(who + ": jitter.first_relative must be > 0, got " +
                                num(jitter.first_relative));
  if (!(jitter.max_relative >= 0) || !std::isfinite(jitter.max_relative))
    throw std::invalid_argument(who + ": jitter.max_relative must be >= 0, got " +
                                num(jitter.max_relative));
  if (!(jitter.min_pivot_relative >= 0) || !std::isfinite(jitter.min_pivot_relative))
    throw std::invalid_argument(who + ": jitter.min_pivot_relative must be >= 0, got " +
                                num(jitter.min_pivot_relative));
}

void check_prediction_arguments(const std::string& who, const MatrixXd& u, Eigen::Index m,
                                const MatrixXd& x_star, bool ok) {
  if (!ok) throw std::invalid_argument(who + ": posterior.ok is false (no factorisation)");
  if (u.rows() != m)
    throw std::invalid_argument(who + ": u has " + std::to_string(u.rows()) +
                                " rows, the posterior was built with " + std::to_string(m));
  if (x_star.cols() != u.cols())
    throw std::invalid_argument(who + ": x_star has " + std::to_string(x_star.cols()) +
                                " columns, u has " + std::to_string(u.cols()));
  check_finite(x_star, who, "x_star");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Subset of regressors.

SrPosterior sr_posterior(const Kernel& kernel, double noise_std, const MatrixXd& u,
                         const MatrixXd& x, const VectorXd& y, const JitterOptions& jitter) {
  check_inducing_arguments("sr_posterior", noise_std, u, x, y, jitter);
  SrPosterior post;
  post.noise_std = noise_std;
  const double noise_var = noise_std * noise_std;
  const MatrixXd kuu = kernel.matrix(u);
  // A = sigma^2 K_uu + K_uf K_fu; then Sigma = sigma^2 A^-1 and the mean weights are
  // sigma^-2 Sigma K_uf y = A^-1 K_uf y. K_fu is built a block of data rows at a time, so
  // memory stays O(block m) however many data there are.
  MatrixXd a = noise_var * kuu;
  VectorXd kuf_y = VectorXd::Zero(u.rows());
  for (Eigen::Index start = 0; start < x.rows(); start += kSparseBlock) {
    const Eigen::Index rows = std::min(kSparseBlock, x.rows() - start);
    const MatrixXd kfu = kernel.cross(x.middleRows(start, rows), u);  // rows x m
    a += gram(kfu);
    kuf_y += kfu.transpose() * y.segment(start, rows);
  }
  Factored f = factor_with_jitter(a, noise_var, jitter_scale(kuu), jitter);
  post.attempts = f.attempts;
  post.jitter = f.jitter;
  if (!f.ok) return post;
  post.chol = std::move(f.l);
  MatrixXd w = kuf_y;
  solve_lower(post.chol, w);
  solve_lower_transposed(post.chol, w);
  post.weights = w.col(0);
  post.ok = true;
  return post;
}

RegressionPrediction sr_predict(const Kernel& kernel, const MatrixXd& u,
                                const SrPosterior& posterior, const MatrixXd& x_star) {
  check_prediction_arguments("sr_predict", u, posterior.chol.rows(), x_star, posterior.ok);
  RegressionPrediction p;
  p.mean.resize(x_star.rows());
  p.variance.resize(x_star.rows());
  for (Eigen::Index start = 0; start < x_star.rows(); start += kSparseBlock) {
    const Eigen::Index rows = std::min(kSparseBlock, x_star.rows() - start);
    MatrixXd kus = kernel.cross(u, x_star.middleRows(start, rows));  // m x rows
    p.mean.segment(start, rows) = kus.transpose() * posterior.weights;
    // var = K_*u Sigma K_u* = sigma^2 ||L_A^-1 K_u*||^2.
    solve_lower(posterior.chol, kus);
    p.variance.segment(start, rows) =
        posterior.noise_std * posterior.noise_std * kus.colwise().squaredNorm().transpose();
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// FITC.

FitcPosterior fitc_posterior(const Kernel& kernel, double noise_std, const MatrixXd& u,
                             const MatrixXd& x, const VectorXd& y, const JitterOptions& jitter) {
  check_inducing_arguments("fitc_posterior", noise_std, u, x, y, jitter);
  FitcPosterior post;
  const MatrixXd kuu = kernel.matrix(u);
  Factored f = factor_with_jitter(kuu, 1.0, jitter_scale(kuu), jitter);
  post.attempts = f.attempts;
  post.jitter = f.jitter;
  if (!f.ok) return post;
  post.chol_uu = std::move(f.l);
  const Eigen::Index n = x.rows(), m = u.rows();
  // V = L_uu^-1 K_uf, so Q_ff = V' V; built a block of data at a time: B = I + V Lambda^-1 V'
  // (eigenvalues >= 1) and r = V Lambda^-1 y accumulate over the blocks.
  post.lambda.resize(n);
  post.chol_b = MatrixXd::Identity(m, m);
  MatrixXd beta = MatrixXd::Zero(m, 1);
  for (Eigen::Index start = 0; start < n; start += kSparseBlock) {
    const Eigen::Index rows = std::min(kSparseBlock, n - start);
    const MatrixXd xb = x.middleRows(start, rows);
    MatrixXd v = kernel.cross(u, xb);  // m x rows
    solve_lower(post.chol_uu, v);
    const VectorXd q_diag = v.colwise().squaredNorm().transpose();
    post.lambda.segment(start, rows) =
        (kernel.diag(xb) - q_diag).cwiseMax(0.0).array() + noise_std * noise_std;
    const VectorXd inv_sqrt_lambda = post.lambda.segment(start, rows).cwiseSqrt().cwiseInverse();
    post.chol_b += gram((v * inv_sqrt_lambda.asDiagonal()).transpose());
    beta += v * y.segment(start, rows).cwiseQuotient(post.lambda.segment(start, rows));
  }
  if (!cholesky_lower(post.chol_b) || !post.chol_b.allFinite()) {
    post.chol_b.resize(0, 0);
    return post;
  }
  // beta = L_B^-1 r; weights = L_uu^-T L_B^-T beta.
  const VectorXd y_over_lambda = y.cwiseQuotient(post.lambda);
  solve_lower(post.chol_b, beta);
  MatrixXd w = beta;
  solve_lower_transposed(post.chol_b, w);
  solve_lower_transposed(post.chol_uu, w);
  post.weights = w.col(0);
  // Woodbury and the determinant lemma on Q_ff + Lambda = V'V + Lambda:
  // y'(Q + Lambda)^-1 y = y' Lambda^-1 y - |beta|^2, log|Q + Lambda| = log|Lambda| + log|B|.
  post.log_marginal_likelihood = -0.5 * (y.dot(y_over_lambda) - beta.col(0).squaredNorm()) -
                                 0.5 * post.lambda.array().log().sum() -
                                 post.chol_b.diagonal().array().log().sum() -
                                 0.5 * static_cast<double>(n) * kLog2Pi;
  post.ok = true;
  return post;
}

RegressionPrediction fitc_predict(const Kernel& kernel, const MatrixXd& u,
                                  const FitcPosterior& posterior, const MatrixXd& x_star) {
  check_prediction_arguments("fitc_predict", u, posterior.chol_uu.rows(), x_star, posterior.ok);
  RegressionPrediction p;
  p.mean.resize(x_star.rows());
  p.variance.resize(x_star.rows());
  for (Eigen::Index start = 0; start < x_star.rows(); start += kSparseBlock) {
    const Eigen::Index rows = std::min(kSparseBlock, x_star.rows() - start);
    const MatrixXd xs = x_star.middleRows(start, rows);
    MatrixXd a = kernel.cross(u, xs);  // m x rows
    p.mean.segment(start, rows) = a.transpose() * posterior.weights;
    // var = K_** - Q_** + K_*u Sigma K_u*, Sigma = L_uu^-T B^-1 L_uu^-1: with a = L_uu^-1 K_u*,
    // Q_** = |a|^2 and K_*u Sigma K_u* = |L_B^-1 a|^2.
    solve_lower(posterior.chol_uu, a);
    const VectorXd q_diag = a.colwise().squaredNorm().transpose();
    solve_lower(posterior.chol_b, a);
    p.variance.segment(start, rows) =
        (kernel.diag(xs) - q_diag + a.colwise().squaredNorm().transpose()).cwiseMax(0.0);
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// Exact GP with a compact kernel, by CHOLMOD.

namespace {

// Points of dimension 1 to 3 bucketed into cubic cells of edge `cell`; finds every point within
// a distance < cell of a query by visiting the query's cell and its 3^d - 1 neighbours.
class CellGrid {
 public:
  CellGrid(const MatrixXd& x, double cell, const char* who) : dim_(static_cast<int>(x.cols())) {
    const Eigen::Index n = x.rows();
    cell_ = cell;
    points_.resize(static_cast<std::size_t>(n) * 3, 0.0);
    for (Eigen::Index i = 0; i < n; ++i)
      for (int k = 0; k < dim_; ++k) points_[static_cast<std::size_t>(i) * 3 + k] = x(i, k);
    double cells = 1;
    for (int k = 0; k < dim_; ++k) {
      origin_[k] = x.col(k).minCoeff();
      const double extent = x.col(k).maxCoeff() - origin_[k];
      const double c = std::floor(extent / cell_) + 1;
      cells *= c;
      if (cells > 1e18)
        throw std::invalid_argument(std::string(who) + ": support radius " + num(cell_) +
                                    " is too small for the input extent " + num(extent));
      count_[k] = static_cast<std::int64_t>(c);
    }
    std::vector<std::pair<std::uint64_t, Eigen::Index>> keyed(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) {
      std::array<std::int64_t, 3> c{0, 0, 0};
      for (int k = 0; k < dim_; ++k)
        c[k] = std::min<std::int64_t>(
            count_[k] - 1, static_cast<std::int64_t>(std::floor((x(i, k) - origin_[k]) / cell_)));
      keyed[static_cast<std::size_t>(i)] = {key(c), i};
    }
    std::sort(keyed.begin(), keyed.end());
    order_.resize(keyed.size());
    for (std::size_t s = 0; s < keyed.size(); ++s) {
      order_[s] = keyed[s].second;
      auto [it, inserted] = buckets_.try_emplace(keyed[s].first, s, s + 1);
      if (!inserted) it->second.second = s + 1;
    }
  }

  // visit(index, distance) for every point at Euclidean distance < cell from q (length dim).
  template <class Visit>
  void for_each_within(const double* q, Visit&& visit) const {
    std::array<std::int64_t, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int k = 0; k < dim_; ++k) {
      const double c = std::floor((q[k] - origin_[k]) / cell_);
      if (c < -1.0 || c > static_cast<double>(count_[k])) return;  // no cell within reach
      const auto ci = static_cast<std::int64_t>(c);
      lo[k] = std::max<std::int64_t>(0, ci - 1);
      hi[k] = std::min<std::int64_t>(count_[k] - 1, ci + 1);
      if (lo[k] > hi[k]) return;
    }
    const double cell2 = cell_ * cell_;
    std::array<std::int64_t, 3> c{};
    for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2])
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
        for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0]) {
          const auto it = buckets_.find(key(c));
          if (it == buckets_.end()) continue;
          for (std::size_t s = it->second.first; s < it->second.second; ++s) {
            const Eigen::Index j = order_[s];
            const double* p = &points_[static_cast<std::size_t>(j) * 3];
            // Summed in dimension order, as CompactKernel::cross, so values agree exactly.
            double d2 = 0;
            for (int k = 0; k < dim_; ++k) {
              const double t = q[k] - p[k];
              d2 += t * t;
            }
            if (d2 < cell2) visit(j, std::sqrt(d2));
          }
        }
  }

 private:
  std::uint64_t key(const std::array<std::int64_t, 3>& c) const {
    return static_cast<std::uint64_t>(c[0] + count_[0] * (c[1] + count_[1] * c[2]));
  }
  int dim_;
  double cell_ = 1;
  std::array<double, 3> origin_{0, 0, 0};
  std::array<std::int64_t, 3> count_{1, 1, 1};
  std::vector<double> points_;  // n x 3, row-major, unused dimensions 0
  std::vector<Eigen::Index> order_;
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> buckets_;
};

std::array<double, 3> row_of(const MatrixXd& x, Eigen::Index i) {
  std::array<double, 3> r{0, 0, 0};
  for (Eigen::Index k = 0; k < x.cols(); ++k) r[static_cast<std::size_t>(k)] = x(i, k);
  return r;
}

// CHOLMOD objects owned for the duration of one call (64-bit index interface).
class Cholmod {
 public:
  Cholmod() {
    cholmod_l_start(&common_);
    common_.print = 0;  // no I/O: failures are reported through the result struct
    common_.error_handler = nullptr;
    common_.supernodal = CHOLMOD_SUPERNODAL;
  }
  ~Cholmod() {
    if (factor_) cholmod_l_free_factor(&factor_, &common_);
    if (matrix_) cholmod_l_free_sparse(&matrix_, &common_);
    cholmod_l_finish(&common_);
  }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;

  cholmod_common* common() { return &common_; }
  cholmod_sparse*& matrix() { return matrix_; }
  cholmod_factor*& factor() { return factor_; }

  struct DenseDeleter {
    cholmod_common* c = nullptr;
    void operator()(cholmod_dense* d) const { cholmod_l_free_dense(&d, c); }
  };
  using Dense = std::unique_ptr<cholmod_dense, DenseDeleter>;
  Dense zeros(std::size_t rows, std::size_t cols) {
    return Dense(cholmod_l_zeros(rows, cols, CHOLMOD_REAL, &common_), DenseDeleter{&common_});
  }
  Dense solve(int system, cholmod_dense* b) {
    return Dense(cholmod_l_solve(system, factor_, b, &common_), DenseDeleter{&common_});
  }

 private:
  cholmod_common common_;
  cholmod_sparse* matrix_ = nullptr;
  cholmod_factor* factor_ = nullptr;
};

// log det(L L') from a CHOLMOD factor (supernodal LL', or simplicial LL' or LDL').
double log_determinant(const cholmod_factor& f) {
  const double* lx = static_cast<const double*>(f.x);
  double s = 0;
  if (f.is_super) {
    const auto* super = static_cast<const SuiteSparse_long*>(f.super);
    const auto* pi = static_cast<const SuiteSparse_long*>(f.pi);
    const auto* px = static_cast<const SuiteSparse_long*>(f.px);
    for (std::size_t k = 0; k < f.nsuper; ++k) {
      // Supernode k: columns super[k] .. super[k+1]-1, stored column-major with nsrow rows whose
      // first ncols are those same columns, so column c's diagonal is at row c.
      const SuiteSparse_long ncols = super[k + 1] - super[k], nsrow = pi[k + 1] - pi[k];
      for (SuiteSparse_long c = 0; c < ncols; ++c) s += 2.0 * std::log(lx[px[k] + c + c * nsrow]);
    }
    return s;
  }
  const auto* p = static_cast<const SuiteSparse_long*>(f.p);
  for (std::size_t j = 0; j < f.n; ++j) {
    const double d = lx[p[j]];  // the diagonal is each column's first entry
    s += f.is_ll ? 2.0 * std::log(d) : std::log(d);
  }
  return s;
}

std::string cholmod_status_message(int status) {
  switch (status) {
    case CHOLMOD_OUT_OF_MEMORY:
      return "CHOLMOD: out of memory";
    case CHOLMOD_TOO_LARGE:
      return "CHOLMOD: problem too large";
    case CHOLMOD_INVALID:
      return "CHOLMOD: invalid input";
    case CHOLMOD_NOT_INSTALLED:
      return "CHOLMOD: method not installed";
    default:
      return "CHOLMOD: status " + std::to_string(status);
  }
}

}  // namespace

const char* to_string(SparseSolveStatus status) {
  switch (status) {
    case SparseSolveStatus::kOk:
      return "ok";
    case SparseSolveStatus::kNotPositiveDefinite:
      return "not_positive_definite";
    case SparseSolveStatus::kFailed:
      return "failed";
  }
  return "failed";
}

namespace {

void check_compact_inputs(const CompactKernel& kernel, double noise_std, const MatrixXd& x,
                          const VectorXd& y, const MatrixXd& x_star,
                          const CompactGpOptions& options) {
  const std::string who = "compact_gp_regression";
  if (!(noise_std >= 0) || !std::isfinite(noise_std))
    throw std::invalid_argument(who + ": noise_std must be finite and >= 0, got " + num(noise_std));
  if (x.rows() < 1) throw std::invalid_argument(who + ": x must have at least one row, got 0");
  if (x.cols() != kernel.input_dim())
    throw std::invalid_argument(who + ": x has " + std::to_string(x.cols()) +
                                " columns, the kernel expects " +
                                std::to_string(kernel.input_dim()));
  if (x.cols() < 1 || x.cols() > 3)
    throw std::invalid_argument(who + ": x has " + std::to_string(x.cols()) +
                                " columns, the neighbour search supports 1 to 3");
  if (y.size() != x.rows())
    throw std::invalid_argument(who + ": y has " + std::to_string(y.size()) + " entries, x has " +
                                std::to_string(x.rows()) + " rows");
  if (x_star.cols() != x.cols())
    throw std::invalid_argument(who + ": x_star has " + std::to_string(x_star.cols()) +
                                " columns, x has " + std::to_string(x.cols()));
  if (options.variance_batch < 1)
    throw std::invalid_argument(who + ": options.variance_batch must be >= 1, got " +
                                std::to_string(options.variance_batch));
  check_finite(x, who, "x");
  check_finite(y, who, "y");
  check_finite(x_star, who, "x_star");
}

// The lower triangle of K + sigma^2 I as a CHOLMOD sparse matrix in `cm`: every pair (i, j),
// j < i, closer than the support radius. "" on success, else what failed.
std::string assemble_lower(const CompactKernel& kernel, double noise_std, const MatrixXd& x,
                           const CellGrid& grid, Cholmod& cm, std::size_t& nnz_lower) {
  const Eigen::Index n = x.rows();
  const double sf2 = kernel.signal_variance();
  std::vector<SuiteSparse_long> rows, cols;
  std::vector<double> vals;
  rows.reserve(static_cast<std::size_t>(n));
  cols.reserve(static_cast<std::size_t>(n));
  vals.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    rows.push_back(i);
    cols.push_back(i);
    vals.push_back(sf2 + noise_std * noise_std);
    const auto xi = row_of(x, i);
    grid.for_each_within(xi.data(), [&](Eigen::Index j, double r) {
      if (j >= i) return;
      rows.push_back(i);
      cols.push_back(j);
      vals.push_back(kernel.at_distance(r));
    });
  }
  nnz_lower = vals.size();
  cholmod_common* c = cm.common();
  cholmod_triplet* t = cholmod_l_allocate_triplet(static_cast<std::size_t>(n),
                                                  static_cast<std::size_t>(n), vals.size(),
                                                  /*stype=*/-1, CHOLMOD_REAL, c);
  if (!t) return cholmod_status_message(c->status) + " (allocating the triplet matrix)";
  std::copy(rows.begin(), rows.end(), static_cast<SuiteSparse_long*>(t->i));
  std::copy(cols.begin(), cols.end(), static_cast<SuiteSparse_long*>(t->j));
  std::copy(vals.begin(), vals.end(), static_cast<double*>(t->x));
  t->nnz = vals.size();
  cm.matrix() = cholmod_l_triplet_to_sparse(t, vals.size(), c);
  cholmod_l_free_triplet(&t, c);
  if (!cm.matrix()) return cholmod_status_message(c->status) + " (assembling K + sigma^2 I)";
  return "";
}

// The sparse Cholesky factor of the assembled matrix; the result's status and message say why
// when there is none.
bool factorize(Cholmod& cm, CompactGpResult& result) {
  cholmod_common* c = cm.common();
  cm.factor() = cholmod_l_analyze(cm.matrix(), c);
  if (!cm.factor()) {
    result.message = cholmod_status_message(c->status) + " (cholmod_l_analyze)";
    return false;
  }
  result.nnz_factor = c->lnz;
  const int ok = cholmod_l_factorize(cm.matrix(), cm.factor(), c);
  if (c->status == CHOLMOD_NOT_POSDEF) {
    result.status = SparseSolveStatus::kNotPositiveDefinite;
    result.message = "K + sigma^2 I is not positive definite (non-positive pivot at column " +
                     std::to_string(cm.factor()->minor) + " of the permuted matrix)";
    return false;
  }
  if (!ok || c->status < CHOLMOD_OK) {
    result.message = cholmod_status_message(c->status) + " (cholmod_l_factorize)";
    return false;
  }
  return true;
}

// var = k** - ||L^-1 P k*||^2 with P A P' = L L', batching queries per dense right-hand side.
// "" on success, else what failed.
std::string predictive_variance(const CompactKernel& kernel, const MatrixXd& x_star,
                                const CellGrid& grid, Eigen::Index n, Eigen::Index batch,
                                Cholmod& cm, VectorXd& variance) {
  cholmod_common* c = cm.common();
  const Eigen::Index s = x_star.rows();
  const double sf2 = kernel.signal_variance();
  variance.resize(s);
  for (Eigen::Index first = 0; first < s; first += batch) {
    const Eigen::Index count = std::min<Eigen::Index>(batch, s - first);
    Cholmod::Dense rhs = cm.zeros(static_cast<std::size_t>(n), static_cast<std::size_t>(count));
    if (!rhs) return cholmod_status_message(c->status) + " (allocating k*)";
    double* bx = static_cast<double*>(rhs->x);
    for (Eigen::Index col = 0; col < count; ++col) {
      const auto xq = row_of(x_star, first + col);
      grid.for_each_within(xq.data(), [&](Eigen::Index j, double r) {
        bx[col * static_cast<Eigen::Index>(rhs->d) + j] = kernel.at_distance(r);
      });
    }
    Cholmod::Dense permuted = cm.solve(CHOLMOD_P, rhs.get());
    Cholmod::Dense forward;
    if (permuted) forward = cm.solve(CHOLMOD_L, permuted.get());
    if (!forward) return cholmod_status_message(c->status) + " (variance solves)";
    const Eigen::Map<const MatrixXd, 0, Eigen::OuterStride<>> z(
        static_cast<const double*>(forward->x), n, count,
        Eigen::OuterStride<>(static_cast<Eigen::Index>(forward->d)));
    variance.segment(first, count) =
        (sf2 - z.colwise().squaredNorm().transpose().array()).cwiseMax(0.0).matrix();
  }
  return "";
}

}  // namespace

CompactGpResult compact_gp_regression(const CompactKernel& kernel, double noise_std,
                                      const MatrixXd& x, const VectorXd& y, const MatrixXd& x_star,
                                      const CompactGpOptions& options) {
  check_compact_inputs(kernel, noise_std, x, y, x_star, options);
  const Eigen::Index n = x.rows(), s = x_star.rows();
  const CellGrid grid(x, kernel.support_radius(), "compact_gp_regression");
  CompactGpResult result;
  Cholmod cm;
  cholmod_common* c = cm.common();
  result.message = assemble_lower(kernel, noise_std, x, grid, cm, result.nnz_lower);
  if (!result.message.empty() || !factorize(cm, result)) return result;

  // alpha = (K + sigma^2 I)^-1 y.
  Cholmod::Dense b = cm.zeros(static_cast<std::size_t>(n), 1);
  if (!b) {
    result.message = cholmod_status_message(c->status) + " (allocating y)";
    return result;
  }
  std::copy(y.data(), y.data() + n, static_cast<double*>(b->x));
  Cholmod::Dense solved = cm.solve(CHOLMOD_A, b.get());
  if (!solved) {
    result.message = cholmod_status_message(c->status) + " (solving for alpha)";
    return result;
  }
  const Eigen::Map<const VectorXd> alpha(static_cast<const double*>(solved->x), n);
  result.log_marginal_likelihood = -0.5 * y.dot(alpha) - 0.5 * log_determinant(*cm.factor()) -
                                   0.5 * static_cast<double>(n) * kLog2Pi;

  result.mean = VectorXd::Zero(s);
  for (Eigen::Index q = 0; q < s; ++q) {
    const auto xq = row_of(x_star, q);
    double m = 0;
    grid.for_each_within(xq.data(),
                         [&](Eigen::Index j, double r) { m += kernel.at_distance(r) * alpha(j); });
    result.mean(q) = m;
  }
  if (options.with_variance) {
    result.message =
        predictive_variance(kernel, x_star, grid, n, options.variance_batch, cm, result.variance);
    if (!result.message.empty()) {
      result.mean.resize(0);
      result.variance.resize(0);
      return result;
    }
  }
  result.status = SparseSolveStatus::kOk;
  return result;
}

}  // namespace tabletop::gp
