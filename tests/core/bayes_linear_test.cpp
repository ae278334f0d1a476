// The Bayesian linear fit against scikit-learn's BayesianRidge (1.2.1, default settings) on a
// fixed fixture, and its limits.
#include "tabletop/core/bayes_linear.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tabletop {
namespace {

TEST(BayesLinearFit, MatchesScikitLearnBayesianRidge) {
  // Reference: m = BayesianRidge().fit(x[:, None], y); m.coef_, m.intercept_, m.alpha_, m.lambda_,
  // m.n_iter_, sqrt(m.sigma_), m.predict([[0.5], [0.9]]).
  const std::vector<double> x{0.62, 0.71, 0.80, 0.55, 0.90, 0.67,
                              0.75, 0.83, 0.59, 0.95, 0.70, 0.78};
  const std::vector<double> y{0.031, 0.022, 0.015, 0.040, 0.012, 0.020,
                              0.019, 0.013, 0.035, 0.008, 0.027, 0.016};
  const BayesLinearFit f = bayes_linear_fit(x, y);
  EXPECT_NEAR(f.slope, -0.07611208379726729, 1e-12);
  EXPECT_NEAR(f.intercept, 0.07763266180048463, 1e-12);
  EXPECT_NEAR(f.alpha / 102867.46679832184, 1.0, 1e-10);
  EXPECT_NEAR(f.lambda / 170.80952335368883, 1.0, 1e-10);
  EXPECT_EQ(f.iterations, 2);
  EXPECT_NEAR(f.slope_std, 0.0076737303995856624, 1e-12);
  EXPECT_NEAR(f.mean(0.5), 0.03957661990185098, 1e-12);
  EXPECT_NEAR(f.mean(0.9), 0.009131786382944068, 1e-12);
  // sqrt((x - mean(x))^2 sigma_ + 1 / alpha_) from BayesianRidge's sigma_ and alpha_ (its own
  // predict uses x^2 instead of the centred (x - mean(x))^2, i.e. the variance of a line through
  // the origin; ours is the centred model it fits).
  EXPECT_NEAR(f.std(0.5), 0.003611480682501394, 1e-12);
  EXPECT_NEAR(f.std(0.9), 0.0033580066367884065, 1e-12);
}

TEST(BayesLinearFit, ExactLineIsRecovered) {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) x.push_back(0.02 * i), y.push_back(3.0 - 2.0 * x.back());
  const BayesLinearFit f = bayes_linear_fit(x, y);
  EXPECT_NEAR(f.slope, -2.0, 1e-6);
  EXPECT_NEAR(f.intercept, 3.0, 1e-6);
}

TEST(BayesLinearFit, RejectsDegenerateData) {
  EXPECT_THROW(bayes_linear_fit({1.0}, {2.0}), std::invalid_argument);
  EXPECT_THROW(bayes_linear_fit({1.0, 1.0}, {2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(bayes_linear_fit({1.0, 2.0}, {2.0}), std::invalid_argument);
  EXPECT_THROW(bayes_linear_fit({1.0, 2.0}, {2.0, NAN}), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop
