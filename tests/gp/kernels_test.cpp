#include "tabletop/gp/kernels.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "tabletop/core/rng.hpp"

namespace tabletop::gp {
namespace {

// Central differences with step h have truncation error O(h^2 k''') ~ 1e-10 for these smooth
// kernels at h = 1e-5, and round-off ~ eps / h ~ 1e-11: 1e-6 relative leaves margin for both.
constexpr double kFdStep = 1e-5;
constexpr double kFdTolerance = 1e-6;
// Smallest eigenvalue of a PSD Gram matrix computed in double: -n * eps * max|K| at worst.
constexpr double kPsdTolerance = 1e-9;

Eigen::MatrixXd random_inputs(int n, int d, std::uint64_t seed, double scale = 10.0) {
  Rng rng(seed);
  Eigen::MatrixXd x(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) x(i, j) = rng.uniform(0.0, scale);
  return x;
}

// Non-default hyperparameters, so that no gradient term vanishes by symmetry.
Eigen::VectorXd perturbed(const Kernel& k, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::VectorXd t = k.params();
  for (int i = 0; i < t.size(); ++i) t(i) += rng.uniform(-0.4, 0.4);
  return t;
}

class KernelTest : public ::testing::TestWithParam<std::string> {};

TEST_P(KernelTest, IsSymmetricAndMatchesCrossAndDiag) {
  auto k = make_kernel(GetParam(), 2);
  k->set_params(perturbed(*k, 3));
  const Eigen::MatrixXd x = random_inputs(30, 2, 11);
  const Eigen::MatrixXd km = k->matrix(x);
  EXPECT_LE((km - km.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((km.diagonal() - k->diag(x)).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::MatrixXd y = random_inputs(7, 2, 12);
  const Eigen::MatrixXd kxy = k->cross(x, y), kyx = k->cross(y, x);
  EXPECT_LE((kxy - kyx.transpose()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST_P(KernelTest, IsPositiveSemiDefiniteOnRandomInputs) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    auto k = make_kernel(GetParam(), 2);
    k->set_params(perturbed(*k, seed));
    const Eigen::MatrixXd km = k->matrix(random_inputs(60, 2, 100 + seed));
    const double min_eig =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(km).eigenvalues().minCoeff();
    EXPECT_GE(min_eig, -kPsdTolerance * km.cwiseAbs().maxCoeff()) << "seed " << seed;
  }
}

TEST_P(KernelTest, GradientsMatchCentralDifferences) {
  auto k = make_kernel(GetParam(), 2);
  const Eigen::VectorXd theta = perturbed(*k, 5);
  k->set_params(theta);
  const Eigen::MatrixXd x = random_inputs(15, 2, 21);
  const std::vector<Eigen::MatrixXd> g = k->gradients(x);
  ASSERT_EQ(static_cast<int>(g.size()), k->num_params());
  for (int j = 0; j < k->num_params(); ++j) {
    Eigen::VectorXd tp = theta, tm = theta;
    tp(j) += kFdStep, tm(j) -= kFdStep;
    k->set_params(tp);
    const Eigen::MatrixXd kp = k->matrix(x);
    k->set_params(tm);
    const Eigen::MatrixXd kmm = k->matrix(x);
    k->set_params(theta);
    const Eigen::MatrixXd fd = (kp - kmm) / (2 * kFdStep);
    const double scale = std::max(1.0, fd.cwiseAbs().maxCoeff());
    EXPECT_LE((g[j] - fd).cwiseAbs().maxCoeff(), kFdTolerance * scale)
        << GetParam() << " parameter " << k->param_names()[j];
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest, ::testing::ValuesIn(kernel_names()));

TEST(Kernels, SquaredExponentialAnalyticValue) {
  KernelInit init;
  init.length_scale = 2.0;
  init.signal_std = 1.5;
  auto k = make_kernel("SE", 2, init);
  Eigen::MatrixXd a(1, 2), b(1, 2);
  a << 0, 0;
  b << 3, 4;  // r = 5
  EXPECT_NEAR(k->cross(a, b)(0, 0), 2.25 * std::exp(-25.0 / 8.0), 1e-15);
}

TEST(Kernels, MaternHalfIsExponential) {
  auto k = make_kernel("Mat1", 1, KernelInit{});
  Eigen::MatrixXd a(1, 1), b(1, 1);
  a << 1.0;
  b << 4.0;
  EXPECT_NEAR(k->cross(a, b)(0, 0), std::exp(-1.0), 1e-15);  // r / ell = 3 / 3
}

TEST(Kernels, RationalQuadraticTendsToSquaredExponential) {
  KernelInit init;
  init.rq_alpha = 1e7;
  auto rq = make_kernel("RQ", 2, init);
  auto se = make_kernel("SE", 2, init);
  const Eigen::MatrixXd x = random_inputs(10, 2, 9);
  EXPECT_LE((rq->matrix(x) - se->matrix(x)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Kernels, UnknownNameIsRejected) {
  EXPECT_THROW(make_kernel("SEard", 2), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::gp
