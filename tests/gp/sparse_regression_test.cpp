#include "tabletop/gp/sparse_regression.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "tabletop/core/rng.hpp"
#include "tabletop/gp/compact_kernel.hpp"
#include "tabletop/gp/regression.hpp"

namespace tabletop::gp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kLog2Pi = 1.8378770664093454836;
// Dense references use Eigen inverses of matrices with condition numbers below ~1e4 (spread
// inducing inputs, noise 0.3): both sides agree to ~1e-12; 1e-8 is the agreement asked for.
constexpr double kDenseTolerance = 1e-8;
// With U = X the approximations are exact in exact arithmetic; SR forms K_uf K_fu, squaring the
// condition number of K (~1e2 here), so ~1e-11 is expected; 1e-6 is the agreement asked for.
constexpr double kExactTolerance = 1e-6;
// A duplicated inducing input needs jitter ~1e-9 sf^2, which moves Q_ff by ~jitter / lambda_min
// (K_uu) ~ 1e-8: predictions stay within 1e-6 of those without the duplicate.
constexpr double kDuplicateTolerance = 1e-6;
// Eigenvalues of a symmetric n x n matrix are computed to ~n eps ||K||: a PSD matrix may show
// eigenvalues down to about -1e-13 here.
constexpr double kPsdTolerance = 1e-12;
constexpr double kFdStep = 1e-6;
// Central differences of a C^2 function of log ell: O(h^2) ~ 1e-12 plus rounding ~eps / h.
constexpr double kFdTolerance = 1e-7;
// CHOLMOD and LAPACK factor the same matrix (condition ~1e2: sf^2 against noise 0.04) in
// different orders: agreement ~1e-13; 1e-8 is the agreement asked for.
constexpr double kCholmodTolerance = 1e-8;

MatrixXd random_inputs(int n, std::uint64_t seed, double lo, double hi) {
  Rng rng(seed);
  MatrixXd x(n, 2);
  for (int i = 0; i < n; ++i) x.row(i) << rng.uniform(lo, hi), rng.uniform(lo, hi);
  return x;
}

VectorXd targets(const MatrixXd& x, std::uint64_t seed) {
  Rng rng(seed);
  VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    y(i) = std::sin(0.6 * x(i, 0)) + 0.3 * std::cos(0.9 * x(i, 1)) + 0.1 * rng.normal();
  return y;
}

// Six inducing inputs 3.5 and 6 apart: K_uu is well conditioned for ell = 2.
MatrixXd spread_inducing_inputs() {
  MatrixXd u(6, 2);
  u << 1.5, 2, 5, 2, 8.5, 2, 1.5, 8, 5, 8, 8.5, 8;
  return u;
}

// A 4 x 3 grid (spacing 3) shifted by small random offsets: K is well conditioned for ell = 1.5.
MatrixXd jittered_grid(std::uint64_t seed) {
  Rng rng(seed);
  MatrixXd x(12, 2);
  int r = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j, ++r)
      x.row(r) << 1 + 3 * i + rng.uniform(-0.3, 0.3), 2 + 3 * j + rng.uniform(-0.3, 0.3);
  return x;
}

double max_abs(const VectorXd& a, const VectorXd& b) {
  EXPECT_EQ(a.size(), b.size());
  return (a - b).cwiseAbs().maxCoeff();
}

std::unique_ptr<Kernel> se_kernel(double ell, double sf) {
  KernelInit init;
  init.length_scale = ell;
  init.signal_std = sf;
  return make_kernel("SE", 2, init);
}

// ---------------------------------------------------------------------------------------------

class InducingTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    KernelInit init;
    init.length_scale = 2.0;
    init.signal_std = 1.2;
    kernel = make_kernel(GetParam(), 2, init);
    x = random_inputs(40, 1, 0, 10);
    y = targets(x, 2);
    u = spread_inducing_inputs();
    xs = random_inputs(15, 3, -1, 11);
  }
  std::unique_ptr<Kernel> kernel;
  MatrixXd x, u, xs;
  VectorXd y;
  const double noise = 0.3;
};

TEST_P(InducingTest, SubsetOfRegressorsMatchesItsEquationsComputedDensely) {
  const SrPosterior post = sr_posterior(*kernel, noise, u, x, y);
  ASSERT_TRUE(post.ok);
  EXPECT_EQ(post.jitter, 0.0);
  EXPECT_EQ(post.attempts, 1);
  const RegressionPrediction p = sr_predict(*kernel, u, post, xs);

  // Thesis eq. 4.35-4.38 / Quinonero-Candela & Rasmussen 2005 eq. 16b, literally.
  const double s2 = noise * noise;
  const MatrixXd kuu = kernel->matrix(u), kuf = kernel->cross(u, x), ksu = kernel->cross(xs, u);
  const MatrixXd sigma = (kuf * kuf.transpose() / s2 + kuu).inverse();
  const VectorXd mean = ksu * sigma * kuf * y / s2;
  const VectorXd var = (ksu * sigma * ksu.transpose()).diagonal();
  EXPECT_LE(max_abs(p.mean, mean), kDenseTolerance);
  EXPECT_LE(max_abs(p.variance, var), kDenseTolerance);
}

TEST_P(InducingTest, FitcMatchesItsEquationsComputedDensely) {
  const FitcPosterior post = fitc_posterior(*kernel, noise, u, x, y);
  ASSERT_TRUE(post.ok);
  EXPECT_EQ(post.jitter, 0.0);
  const RegressionPrediction p = fitc_predict(*kernel, u, post, xs);

  // Snelson & Ghahramani 2006; Quinonero-Candela & Rasmussen 2005 eq. 24b, literally.
  const double s2 = noise * noise;
  const MatrixXd kuu = kernel->matrix(u), kuf = kernel->cross(u, x), ksu = kernel->cross(xs, u);
  const MatrixXd kuu_inv = kuu.inverse();
  const MatrixXd q = kuf.transpose() * kuu_inv * kuf;
  const VectorXd lambda = (kernel->matrix(x) - q).diagonal().array() + s2;
  const MatrixXd lambda_inv = lambda.cwiseInverse().asDiagonal();
  const MatrixXd sigma = (kuu + kuf * lambda_inv * kuf.transpose()).inverse();
  const VectorXd mean = ksu * sigma * kuf * lambda_inv * y;
  const VectorXd var = kernel->diag(xs) - (ksu * kuu_inv * ksu.transpose()).diagonal() +
                       (ksu * sigma * ksu.transpose()).diagonal();
  EXPECT_LE(max_abs(p.mean, mean), kDenseTolerance);
  EXPECT_LE(max_abs(p.variance, var), kDenseTolerance);
  EXPECT_LE(max_abs(post.lambda, lambda), kDenseTolerance);

  // log N(y | 0, Q_ff + Lambda).
  MatrixXd c = q;
  c.diagonal() += lambda;
  const Eigen::LLT<MatrixXd> llt(c);
  ASSERT_EQ(llt.info(), Eigen::Success);
  const double lml = -0.5 * y.dot(llt.solve(y)) -
                     MatrixXd(llt.matrixL()).diagonal().array().log().sum() -
                     0.5 * static_cast<double>(x.rows()) * kLog2Pi;
  EXPECT_NEAR(post.log_marginal_likelihood, lml, kDenseTolerance);
}

TEST_P(InducingTest, DuplicatedInducingInputIsHandledByReportedJitter) {
  MatrixXd u_dup(u.rows() + 1, 2);
  u_dup << u, u.row(2);
  const FitcPosterior fitc = fitc_posterior(*kernel, noise, u_dup, x, y);
  ASSERT_TRUE(fitc.ok);
  EXPECT_GT(fitc.jitter, 0.0);
  EXPECT_GT(fitc.attempts, 1);
  const SrPosterior sr = sr_posterior(*kernel, noise, u_dup, x, y);
  ASSERT_TRUE(sr.ok);
  EXPECT_GT(sr.jitter, 0.0);
  EXPECT_GT(sr.attempts, 1);

  const RegressionPrediction fd = fitc_predict(*kernel, u_dup, fitc, xs);
  const RegressionPrediction f =
      fitc_predict(*kernel, u, fitc_posterior(*kernel, noise, u, x, y), xs);
  EXPECT_LE(max_abs(fd.mean, f.mean), kDuplicateTolerance);
  EXPECT_LE(max_abs(fd.variance, f.variance), kDuplicateTolerance);
  const RegressionPrediction sd = sr_predict(*kernel, u_dup, sr, xs);
  const RegressionPrediction s = sr_predict(*kernel, u, sr_posterior(*kernel, noise, u, x, y), xs);
  EXPECT_LE(max_abs(sd.mean, s.mean), kDuplicateTolerance);
  EXPECT_LE(max_abs(sd.variance, s.variance), kDuplicateTolerance);
}

INSTANTIATE_TEST_SUITE_P(Kernels, InducingTest, ::testing::Values("SE", "Mat3", "RQ"));

TEST(InducingEqualsExact, WhenTheInducingInputsAreTheData) {
  auto k = se_kernel(1.5, 1.0);
  const MatrixXd x = jittered_grid(4);
  const VectorXd y = targets(x, 5);
  const MatrixXd xs = random_inputs(20, 6, -1, 12);
  const double noise = 0.05;
  const RegressionPosterior exact = regression_posterior(*k, noise, x, y, false);
  ASSERT_TRUE(exact.ok);
  const RegressionPrediction pe = regression_predict(*k, x, exact, xs);
  const RegressionPrediction pe_train = regression_predict(*k, x, exact, x);

  // FITC with U = X: Q_ff = K_ff, Lambda = sigma^2 I, so FITC is the exact GP.
  const FitcPosterior fitc = fitc_posterior(*k, noise, x, x, y);
  ASSERT_TRUE(fitc.ok);
  EXPECT_EQ(fitc.jitter, 0.0);
  const RegressionPrediction pf = fitc_predict(*k, x, fitc, xs);
  EXPECT_LE(max_abs(pf.mean, pe.mean), kExactTolerance);
  EXPECT_LE(max_abs(pf.variance, pe.variance), kExactTolerance);
  EXPECT_NEAR(fitc.log_marginal_likelihood, exact.log_marginal_likelihood, kExactTolerance);

  // SR with U = X: the mean is exact everywhere; the variance is that of the degenerate prior
  // Q = K_*f K^-1 K_f*, so it equals the exact variance minus k** - Q** (zero at the data).
  const SrPosterior sr = sr_posterior(*k, noise, x, x, y);
  ASSERT_TRUE(sr.ok);
  EXPECT_EQ(sr.jitter, 0.0);
  const RegressionPrediction ps = sr_predict(*k, x, sr, xs);
  EXPECT_LE(max_abs(ps.mean, pe.mean), kExactTolerance);
  const RegressionPrediction ps_train = sr_predict(*k, x, sr, x);
  EXPECT_LE(max_abs(ps_train.variance, pe_train.variance), kExactTolerance);
  const MatrixXd ksx = k->cross(xs, x);
  const VectorXd q_ss = (ksx * k->matrix(x).inverse() * ksx.transpose()).diagonal();
  EXPECT_LE(max_abs(ps.variance, pe.variance - (k->diag(xs) - q_ss)), kExactTolerance);
}

TEST(InducingArguments, BadArgumentsThrow) {
  auto k = se_kernel(2.0, 1.0);
  const MatrixXd x = random_inputs(10, 7, 0, 10), u = spread_inducing_inputs();
  const VectorXd y = targets(x, 8);
  EXPECT_THROW(sr_posterior(*k, 0.0, u, x, y), std::invalid_argument);
  EXPECT_THROW(fitc_posterior(*k, -1.0, u, x, y), std::invalid_argument);
  EXPECT_THROW(sr_posterior(*k, 0.1, MatrixXd(0, 2), x, y), std::invalid_argument);
  EXPECT_THROW(fitc_posterior(*k, 0.1, u, x, VectorXd::Zero(3)), std::invalid_argument);
  MatrixXd bad = x;
  bad(3, 1) = std::nan("");
  EXPECT_THROW(sr_posterior(*k, 0.1, u, bad, y), std::invalid_argument);
  const SrPosterior post = sr_posterior(*k, 0.1, u, x, y);
  EXPECT_THROW(sr_predict(*k, u.topRows(3), post, x), std::invalid_argument);
  try {
    fitc_posterior(*k, -1.0, u, x, y);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fitc_posterior: noise_std"), std::string::npos);
  }
}

// ---------------------------------------------------------------------------------------------
// Compact (Wendland) kernel.

class CompactKernelTest : public ::testing::TestWithParam<int> {};

TEST_P(CompactKernelTest, IsPositiveSemidefiniteOnRandomInputs) {
  KernelInit init;
  init.length_scale = 1.5;
  init.signal_std = 1.3;
  const auto k = make_compact_kernel(GetParam(), 2, init);
  for (std::uint64_t seed = 20; seed < 25; ++seed) {
    const MatrixXd x = random_inputs(80, seed, 0, 4);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(k->matrix(x));
    EXPECT_GE(eig.eigenvalues().minCoeff(), -kPsdTolerance) << "q " << GetParam();
  }
}

TEST_P(CompactKernelTest, IsExactlyZeroBeyondTheSupport) {
  KernelInit init;
  init.length_scale = 1.2;
  const auto k = make_compact_kernel(GetParam(), 2, init);
  const MatrixXd a = random_inputs(50, 30, 0, 5), b = random_inputs(40, 31, 0, 5);
  const MatrixXd kab = k->cross(a, b);
  int inside = 0, outside = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.rows(); ++j) {
      if ((a.row(i) - b.row(j)).norm() >= 1.2) {
        EXPECT_EQ(kab(i, j), 0.0);
        ++outside;
      } else {
        EXPECT_GT(kab(i, j), 0.0);
        ++inside;
      }
    }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0);
  EXPECT_EQ(k->at_distance(1.2), 0.0);
  EXPECT_EQ(k->at_distance(5.0), 0.0);
  EXPECT_GT(k->at_distance(1.2 * (1 - 1e-3)), 0.0);
  EXPECT_EQ(k->at_distance(0.0), k->signal_variance());
}

TEST_P(CompactKernelTest, GradientsMatchCentralDifferences) {
  KernelInit init;
  init.length_scale = 1.7;
  init.signal_std = 0.8;
  auto k = make_compact_kernel(GetParam(), 2, init);
  const MatrixXd x = random_inputs(25, 40, 0, 3);
  const std::vector<MatrixXd> g = k->gradients(x);
  ASSERT_EQ(g.size(), 2u);
  const VectorXd theta = k->params();
  for (int p = 0; p < 2; ++p) {
    auto at = [&](double delta) {
      VectorXd t = theta;
      t(p) += delta;
      k->set_params(t);
      const MatrixXd m = k->matrix(x);
      k->set_params(theta);
      return m;
    };
    const MatrixXd fd = (at(kFdStep) - at(-kFdStep)) / (2 * kFdStep);
    EXPECT_LE((g[static_cast<std::size_t>(p)] - fd).cwiseAbs().maxCoeff(), kFdTolerance)
        << "q " << GetParam() << " parameter " << p;
  }
  MatrixXd km;
  std::vector<MatrixXd> gm;
  k->matrix_and_gradients(x, km, gm);
  EXPECT_EQ((km - k->matrix(x)).cwiseAbs().maxCoeff(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Smoothness, CompactKernelTest, ::testing::Values(0, 1, 2, 3));

TEST(CompactKernel, MatchesWendlandClosedFormsIn2D) {
  // D = 2: k_pp2 = (1 - t)^6 (35 t^2 + 18 t + 3) / 3, k_pp3 = (1 - t)^8 (32 t^3 + 25 t^2 + 8 t +
  // 1), from R&W eq. 4.21 with j = 4 and 5; both equal sf^2 at t = 0.
  KernelInit init;
  init.length_scale = 2.0;
  init.signal_std = 1.5;
  const auto k2 = make_compact_kernel(2, 2, init), k3 = make_compact_kernel(3, 2, init);
  // Closed forms evaluated in a different order: they agree to a few ulps.
  constexpr double kUlps = 1e-14;
  for (double t : {0.0, 0.1, 0.5, 0.9}) {
    const double pp2 = std::pow(1 - t, 6) * (35 * t * t + 18 * t + 3) / 3;
    const double pp3 = std::pow(1 - t, 8) * (32 * t * t * t + 25 * t * t + 8 * t + 1);
    EXPECT_NEAR(k2->at_distance(2.0 * t), 2.25 * pp2, kUlps) << t;
    EXPECT_NEAR(k3->at_distance(2.0 * t), 2.25 * pp3, kUlps) << t;
  }
  EXPECT_EQ(k2->name(), "PP2");
  EXPECT_EQ(k3->param_names().size(), 2u);
}

TEST(CompactKernel, BadArgumentsThrow) {
  EXPECT_THROW(make_compact_kernel(4), std::invalid_argument);
  EXPECT_THROW(make_compact_kernel(-1), std::invalid_argument);
  EXPECT_THROW(make_compact_kernel(2, 0), std::invalid_argument);
  KernelInit init;
  init.length_scale = 0;
  EXPECT_THROW(make_compact_kernel(2, 2, init), std::invalid_argument);
  const auto k = make_compact_kernel(2);
  EXPECT_THROW(k->cross(MatrixXd::Zero(2, 3), MatrixXd::Zero(2, 3)), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Exact GP with the compact kernel by CHOLMOD.

class CompactGpTest : public ::testing::TestWithParam<int> {};

TEST_P(CompactGpTest, EqualsTheDenseExactGpWithTheSameKernel) {
  KernelInit init;
  init.length_scale = 1.5;
  init.signal_std = 1.1;
  const auto k = make_compact_kernel(GetParam(), 2, init);
  const MatrixXd x = random_inputs(300, 50, 0, 10);
  const VectorXd y = targets(x, 51);
  MatrixXd xs = random_inputs(57, 52, -1, 11);
  xs.row(0) << 30, 30;  // far from every datum: prior mean and variance
  const double noise = 0.2;

  const CompactGpResult r = compact_gp_regression(*k, noise, x, y, xs);
  ASSERT_EQ(r.status, SparseSolveStatus::kOk) << r.message;
  const RegressionPosterior dense = regression_posterior(*k, noise, x, y, false);
  ASSERT_TRUE(dense.ok);
  const RegressionPrediction pd = regression_predict(*k, x, dense, xs);
  EXPECT_LE(max_abs(r.mean, pd.mean), kCholmodTolerance);
  EXPECT_LE(max_abs(r.variance, pd.variance), kCholmodTolerance);
  EXPECT_NEAR(r.log_marginal_likelihood, dense.log_marginal_likelihood, kCholmodTolerance);
  EXPECT_EQ(r.mean(0), 0.0);
  EXPECT_EQ(r.variance(0), k->signal_variance());

  // The stored lower triangle is the diagonal plus the pairs closer than the support.
  std::size_t expected = 0;
  for (Eigen::Index j = 0; j < x.rows(); ++j)
    for (Eigen::Index i = j + 1; i < x.rows(); ++i)
      if ((x.row(i) - x.row(j)).norm() < 1.5) ++expected;
  EXPECT_EQ(r.nnz_lower, expected + static_cast<std::size_t>(x.rows()));
  EXPECT_LT(r.nnz_lower, static_cast<std::size_t>(x.rows() * (x.rows() + 1) / 2) / 4);

  CompactGpOptions mean_only;
  mean_only.with_variance = false;
  const CompactGpResult m = compact_gp_regression(*k, noise, x, y, xs, mean_only);
  ASSERT_EQ(m.status, SparseSolveStatus::kOk);
  EXPECT_EQ(m.variance.size(), 0);
  EXPECT_LE(max_abs(m.mean, pd.mean), kCholmodTolerance);

  CompactGpOptions small_batches;
  small_batches.variance_batch = 5;
  const CompactGpResult b = compact_gp_regression(*k, noise, x, y, xs, small_batches);
  ASSERT_EQ(b.status, SparseSolveStatus::kOk);
  EXPECT_LE(max_abs(b.variance, pd.variance), kCholmodTolerance);
}

INSTANTIATE_TEST_SUITE_P(Smoothness, CompactGpTest, ::testing::Values(2, 3));

TEST(CompactGp, ReportsAMatrixThatIsNotPositiveDefinite) {
  // Two coincident inputs without noise and sf = 1: K = [[1, 1], [1, 1]] exactly, whose second
  // pivot is exactly 0.
  const auto k = make_compact_kernel(2);
  MatrixXd x(2, 2);
  x << 1, 1, 1, 1;
  const CompactGpResult r = compact_gp_regression(*k, 0.0, x, VectorXd::Ones(2), x);
  EXPECT_EQ(r.status, SparseSolveStatus::kNotPositiveDefinite);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.mean.size(), 0);
  EXPECT_STREQ(to_string(r.status), "not_positive_definite");
}

TEST(CompactGp, BadArgumentsThrow) {
  const auto k = make_compact_kernel(2);
  const MatrixXd x = random_inputs(10, 60, 0, 5);
  const VectorXd y = targets(x, 61);
  EXPECT_THROW(compact_gp_regression(*k, -0.1, x, y, x), std::invalid_argument);
  EXPECT_THROW(compact_gp_regression(*k, 0.1, x, VectorXd::Zero(4), x), std::invalid_argument);
  EXPECT_THROW(compact_gp_regression(*k, 0.1, MatrixXd(0, 2), VectorXd(0), x),
               std::invalid_argument);
  EXPECT_THROW(compact_gp_regression(*k, 0.1, x, y, MatrixXd::Zero(3, 1)), std::invalid_argument);
  CompactGpOptions bad;
  bad.variance_batch = 0;
  EXPECT_THROW(compact_gp_regression(*k, 0.1, x, y, x, bad), std::invalid_argument);
  const auto k4 = make_compact_kernel(2, 4);
  EXPECT_THROW(compact_gp_regression(*k4, 0.1, MatrixXd::Zero(3, 4), VectorXd::Zero(3),
                                     MatrixXd::Zero(1, 4)),
               std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::gp
