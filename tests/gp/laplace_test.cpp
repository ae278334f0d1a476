#include "tabletop/gp/laplace.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../json_util.hpp"

#include "tabletop/core/rng.hpp"
#include "tabletop/gp/classifier.hpp"

namespace tabletop::gp {
namespace {

// Both implementations iterate Newton to a change below 1e-10 in the objective; the mode then
// agrees to ~1e-8 and everything derived from it well inside the 1e-6 the issue asks for.
constexpr double kSklearnTolerance = 1e-6;
constexpr double kFdStep = 1e-5;
// Relative error of a central difference of the marginal likelihood, whose own evaluation is
// converged to 1e-10 absolute: (1e-10 / h) / |grad| and O(h^2) truncation.
constexpr double kFdTolerance = 1e-4;

using testing::matrix_of;
using testing::vector_of;

nlohmann::json load_fixture() { return testing::load_fixture("gpc_fixture.json"); }

std::unique_ptr<Kernel> fixture_kernel(const nlohmann::json& j) {
  KernelInit init;
  init.length_scale = j["kernel"]["ell"].get<double>();
  init.signal_std = std::sqrt(j["kernel"]["sf2"].get<double>());
  return make_kernel("SE", 2, init);
}

TEST(LaplaceAgainstSklearn, ModeMarginalLikelihoodAndPredictions) {
  const auto j = load_fixture();
  const Eigen::MatrixXd x = matrix_of(j["X"]), xs = matrix_of(j["Xs"]);
  const Eigen::VectorXd y = vector_of(j["y"]);
  auto k = fixture_kernel(j);
  const LaplaceFit fit = laplace_fit(*k, x, y, Likelihood::kLogistic, false);
  ASSERT_TRUE(fit.converged);
  const Eigen::VectorXd mode = vector_of(j["latent_mode"]);
  EXPECT_LE((fit.f_hat - mode).cwiseAbs().maxCoeff(), kSklearnTolerance);
  EXPECT_NEAR(fit.log_marginal_likelihood, j["log_marginal_likelihood"].get<double>(),
              kSklearnTolerance);
  const LaplacePrediction p = laplace_predict(*k, x, fit, xs, Likelihood::kLogistic);
  EXPECT_LE((p.mean - vector_of(j["latent_mean"])).cwiseAbs().maxCoeff(), kSklearnTolerance);
  EXPECT_LE((p.variance - vector_of(j["latent_var"])).cwiseAbs().maxCoeff(), kSklearnTolerance);
  EXPECT_LE((p.probability - vector_of(j["predict_proba"])).cwiseAbs().maxCoeff(),
            kSklearnTolerance);
}

TEST(LaplaceAgainstSklearn, LearnedHyperparametersReachTheSameOptimum) {
  const auto j = load_fixture();
  const Eigen::MatrixXd x = matrix_of(j["X"]);
  const Eigen::VectorXd y = vector_of(j["y"]);
  GpClassifier gpc(fixture_kernel(j), Likelihood::kLogistic);
  HyperFitOptions o;
  o.max_iterations = 200;
  o.gradient_tolerance = 1e-9;
  o.function_tolerance = 1e-12;
  const HyperFitReport r = gpc.fit(x, y, o);
  EXPECT_EQ(r.status, "CONVERGENCE");
  // Both optimisers stop where the gradient is ~1e-6: the optimum agrees to ~1e-4 relative.
  const auto& opt = j["optimized"];
  EXPECT_NEAR(r.final_lml, opt["log_marginal_likelihood"].get<double>(), 1e-6);
  EXPECT_NEAR(std::exp(gpc.kernel().params()(0)), opt["ell"].get<double>(),
              1e-3 * opt["ell"].get<double>());
  EXPECT_NEAR(std::exp(2 * gpc.kernel().params()(1)), opt["sf2"].get<double>(),
              1e-3 * opt["sf2"].get<double>());
}

Eigen::MatrixXd random_inputs(int n, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd x(n, 2);
  for (int i = 0; i < n; ++i) x.row(i) << rng.uniform(0, 20), rng.uniform(0, 20);
  return x;
}

Eigen::VectorXd blob_labels(const Eigen::MatrixXd& x, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::VectorXd y(x.rows());
  for (int i = 0; i < x.rows(); ++i) {
    const bool inside = (x.row(i) - Eigen::RowVector2d(8, 10)).norm() < 5;
    y(i) = (inside != (rng.uniform() < 0.1)) ? 1.0 : -1.0;
  }
  return y;
}

struct GradientCase {
  std::string kernel;
  Likelihood likelihood;
};

class MarginalGradientTest : public ::testing::TestWithParam<GradientCase> {};

TEST_P(MarginalGradientTest, MatchesCentralDifferences) {
  const auto& c = GetParam();
  const Eigen::MatrixXd x = random_inputs(40, 3);
  const Eigen::VectorXd y = blob_labels(x, 4);
  auto k = make_kernel(c.kernel, 2);
  Eigen::VectorXd theta = k->params();
  theta(0) += 0.2;
  k->set_params(theta);
  LaplaceOptions tight;
  tight.objective_tolerance = 1e-13;
  const LaplaceFit fit = laplace_fit(*k, x, y, c.likelihood, true, nullptr, tight);
  for (int j = 0; j < k->num_params(); ++j) {
    Eigen::VectorXd tp = theta, tm = theta;
    tp(j) += kFdStep, tm(j) -= kFdStep;
    k->set_params(tp);
    const double lp =
        laplace_fit(*k, x, y, c.likelihood, false, nullptr, tight).log_marginal_likelihood;
    k->set_params(tm);
    const double lm =
        laplace_fit(*k, x, y, c.likelihood, false, nullptr, tight).log_marginal_likelihood;
    k->set_params(theta);
    const double fd = (lp - lm) / (2 * kFdStep);
    EXPECT_NEAR(fit.lml_gradient(j), fd, kFdTolerance * std::max(1.0, std::fabs(fd)))
        << c.kernel << " " << to_string(c.likelihood) << " " << k->param_names()[j];
  }
}

std::vector<GradientCase> gradient_cases() {
  std::vector<GradientCase> cases;
  for (const auto& k : kernel_names())
    for (auto l : {Likelihood::kProbit, Likelihood::kLogistic}) cases.push_back({k, l});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllKernelsBothLikelihoods, MarginalGradientTest,
                         ::testing::ValuesIn(gradient_cases()), [](const auto& info) {
                           return info.param.kernel + "_" + to_string(info.param.likelihood);
                         });

TEST(Laplace, ProbitPredictiveIsTheGaussianAverageOfPhi) {
  // Oracle: p = Phi(mu / sqrt(1 + s^2)) equals the numerical average of Phi(f) under N(mu, s^2).
  const Eigen::MatrixXd x = random_inputs(30, 7);
  const Eigen::VectorXd y = blob_labels(x, 8);
  auto k = make_kernel("SE", 2);
  const LaplaceFit fit = laplace_fit(*k, x, y, Likelihood::kProbit, false);
  const LaplacePrediction p = laplace_predict(*k, x, fit, random_inputs(5, 9), Likelihood::kProbit);
  for (int i = 0; i < 5; ++i) {
    const double mu = p.mean(i), s = std::sqrt(p.variance(i));
    double sum = 0, wsum = 0;
    for (int t = -4000; t <= 4000; ++t) {  // trapezoid over +/- 8 std
      const double z = t / 500.0, w = std::exp(-0.5 * z * z);
      sum += w * 0.5 * std::erfc(-(mu + s * z) / M_SQRT2);
      wsum += w;
    }
    EXPECT_NEAR(p.probability(i), sum / wsum, 1e-9);
  }
}

TEST(Laplace, SeparableDataIsClassifiedCorrectly) {
  const Eigen::MatrixXd x = random_inputs(60, 10);
  Eigen::VectorXd y(x.rows());
  for (int i = 0; i < x.rows(); ++i) y(i) = x(i, 0) < 10 ? 1.0 : -1.0;
  GpClassifier gpc(make_kernel("SE", 2), Likelihood::kProbit);
  gpc.fit(x, y);
  const LaplacePrediction p = gpc.predict(x);
  for (int i = 0; i < x.rows(); ++i) EXPECT_EQ(p.probability(i) > 0.5, y(i) > 0) << i;
}

}  // namespace
}  // namespace tabletop::gp
