#include "tabletop/gp/regression.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../json_util.hpp"

#include "tabletop/core/rng.hpp"

namespace tabletop::gp {
namespace {

// Exact GP regression is a Cholesky and two triangular solves of a matrix with condition
// ~1e4 (noise 0.01 against sf2 1.7): both implementations agree to ~1e-12; 1e-8 is the
// agreement the issue asks for.
constexpr double kSklearnTolerance = 1e-8;
constexpr double kFdStep = 1e-5;
// Central differences of a smooth closed-form function: O(h^2) ~ 1e-10 plus rounding.
constexpr double kFdTolerance = 1e-6;

using testing::matrix_of;
using testing::vector_of;

nlohmann::json fixture() { return testing::load_fixture("gpr_fixture.json"); }

TEST(RegressionAgainstSklearn, MarginalLikelihoodGradientAndPrediction) {
  const auto j = fixture();
  KernelInit init;
  init.length_scale = j["kernel"]["ell"].get<double>();
  init.signal_std = std::sqrt(j["kernel"]["sf2"].get<double>());
  auto k = make_kernel("SE", 2, init);
  const Eigen::MatrixXd x = matrix_of(j["X"]), xs = matrix_of(j["Xs"]);
  const Eigen::VectorXd y = vector_of(j["y"]);
  const double noise = j["noise_std"].get<double>();
  const RegressionPosterior post = regression_posterior(*k, noise, x, y, true);
  ASSERT_TRUE(post.ok);
  EXPECT_NEAR(post.log_marginal_likelihood, j["log_marginal_likelihood"].get<double>(),
              kSklearnTolerance);
  // sklearn's theta = [log sf2, log ell]; ours = [log ell, log sf, log sigma_n].
  const auto g = j["lml_gradient_log_sf2_log_ell"];
  EXPECT_NEAR(post.lml_gradient(0), g[1].get<double>(), kSklearnTolerance);
  EXPECT_NEAR(post.lml_gradient(1), 2.0 * g[0].get<double>(), kSklearnTolerance);
  const RegressionPrediction p = regression_predict(*k, x, post, xs);
  EXPECT_LE((p.mean - vector_of(j["mean"])).cwiseAbs().maxCoeff(), kSklearnTolerance);
  EXPECT_LE((p.variance.cwiseSqrt() - vector_of(j["std"])).cwiseAbs().maxCoeff(),
            kSklearnTolerance);
}

Eigen::MatrixXd random_inputs(int n, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd x(n, 2);
  for (int i = 0; i < n; ++i) x.row(i) << rng.uniform(0, 10), rng.uniform(0, 10);
  return x;
}

class RegressionGradientTest : public ::testing::TestWithParam<std::string> {};

TEST_P(RegressionGradientTest, MatchesCentralDifferencesIncludingNoise) {
  const Eigen::MatrixXd x = random_inputs(30, 5);
  Eigen::VectorXd y(x.rows());
  for (int i = 0; i < x.rows(); ++i) y(i) = std::sin(0.5 * x(i, 0)) + 0.1 * x(i, 1);
  auto k = make_kernel(GetParam(), 2);
  const double noise = 0.3;
  const RegressionPosterior post = regression_posterior(*k, noise, x, y, true);
  ASSERT_TRUE(post.ok);
  const Eigen::VectorXd theta = k->params();
  for (int j = 0; j <= k->num_params(); ++j) {
    auto lml_at = [&](double delta) {
      Eigen::VectorXd t = theta;
      double s = noise;
      if (j < k->num_params())
        t(j) += delta;
      else
        s = noise * std::exp(delta);
      k->set_params(t);
      const double v = regression_posterior(*k, s, x, y, false).log_marginal_likelihood;
      k->set_params(theta);
      return v;
    };
    const double fd = (lml_at(kFdStep) - lml_at(-kFdStep)) / (2 * kFdStep);
    EXPECT_NEAR(post.lml_gradient(j), fd, kFdTolerance * std::max(1.0, std::fabs(fd)))
        << GetParam() << " parameter " << j;
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, RegressionGradientTest, ::testing::ValuesIn(kernel_names()));

TEST(Regression, OracleInterpolatesNoiseFreeDrawsFromTheKernel) {
  // A function drawn from the SE prior, observed without noise (tiny jitter): the posterior
  // mean reproduces the training values and the variance there vanishes.
  auto k = make_kernel("SE", 2);
  const Eigen::MatrixXd x = random_inputs(40, 9);
  Eigen::MatrixXd kk = k->matrix(x);
  kk.diagonal().array() += 1e-10;
  const Eigen::MatrixXd l = Eigen::LLT<Eigen::MatrixXd>(kk).matrixL();
  Rng rng(10);
  Eigen::VectorXd z(x.rows());
  for (int i = 0; i < z.size(); ++i) z(i) = rng.normal();
  const Eigen::VectorXd f = l * z;
  const double jitter = 1e-5;
  const RegressionPosterior post = regression_posterior(*k, jitter, x, f, false);
  const RegressionPrediction p = regression_predict(*k, x, post, x);
  // With noise std 1e-5, the fit departs from the data by ~noise (times the leverage).
  EXPECT_LE((p.mean - f).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LE(p.variance.maxCoeff(), 1e-8);
}

// The prediction runs over blocks of test points (1024 at a time): across block edges and in a
// short last block it equals the whole-matrix formulas (alg. 2.1 lines 4-6) written out here.
TEST(Regression, BlockedPredictionEqualsTheWholeMatrixFormulas) {
  Rng rng(21);  // deliberate-seed: a fixed sample
  const int n = 40, m = 2 * 1024 + 77;
  Eigen::MatrixXd x(n, 2), xs(m, 2);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    x.row(i) << rng.uniform(0, 1), rng.uniform(0, 1);
    y(i) = std::sin(5 * x(i, 0)) + rng.normal(0, 0.05);
  }
  for (int i = 0; i < m; ++i) xs.row(i) << rng.uniform(-0.2, 1.2), rng.uniform(-0.2, 1.2);
  KernelInit init;
  init.length_scale = 0.3;
  const auto k = make_kernel("SE", 2, init);
  const RegressionPosterior post = regression_posterior(*k, 0.05, x, y, false);
  ASSERT_TRUE(post.ok);
  const RegressionPrediction p = regression_predict(*k, x, post, xs);
  const Eigen::MatrixXd ks = k->cross(x, xs);
  const Eigen::VectorXd mean = ks.transpose() * post.alpha;
  const Eigen::MatrixXd v = post.chol.triangularView<Eigen::Lower>().solve(ks);
  const Eigen::VectorXd var = k->diag(xs) - v.colwise().squaredNorm().transpose();
  ASSERT_EQ(p.mean.size(), m);
  ASSERT_EQ(p.variance.size(), m);
  for (int i = 0; i < m; ++i) {
    EXPECT_NEAR(p.mean(i), mean(i), 1e-12) << i;
    EXPECT_NEAR(p.variance(i), std::max(var(i), 0.0), 1e-12) << i;
  }
}

TEST(Regression, LearnsTheNoiseLevelOfSyntheticData) {
  Rng rng(12);
  const Eigen::MatrixXd x = random_inputs(200, 13);
  Eigen::VectorXd y(x.rows());
  const double true_noise = 0.2;
  for (int i = 0; i < x.rows(); ++i) y(i) = std::sin(x(i, 0)) + true_noise * rng.normal();
  GpRegressor gpr(make_kernel("SE", 2), 1.0);
  const HyperFitReport r = gpr.fit(x, y);
  EXPECT_EQ(r.status, "CONVERGENCE");
  EXPECT_GT(r.final_lml, r.initial_lml);
  // The ML noise estimate from 200 points has a relative standard error ~ 1/sqrt(2 * 200) = 5%;
  // 25% is five of them.
  EXPECT_NEAR(gpr.noise_std(), true_noise, 0.25 * true_noise);
}

}  // namespace
}  // namespace tabletop::gp
