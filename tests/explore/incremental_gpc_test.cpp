// The incremental GP map equals a fit from scratch on the same data and hyperparameters, and
// the warm start saves Newton iterations.
#include "tabletop/explore/incremental_gpc.hpp"

#include <gtest/gtest.h>

#include "tabletop/core/rng.hpp"

namespace tabletop::explore {
namespace {

// Newton stops when the objective changes by less than 1e-5 (sqrt of its 1e-10 tolerance):
// near the mode that leaves f within about sqrt(2e-5 / min curvature); 1e-4 in f, mean,
// variance and probability is well above that and far below anything a map would show.
constexpr double kModeTolerance = 1e-4;

TEST(IncrementalGpc, AfterKAddedBatchesEqualsAFitFromScratch) {
  Rng rng(11);
  auto label = [](double x, double y) {
    return (x - 5) * (x - 5) + (y - 5) * (y - 5) < 9 ? 1.0 : -1.0;
  };
  auto batch = [&](int m, Eigen::MatrixXd& x, Eigen::VectorXd& y) {
    x.resize(m, 2);
    y.resize(m);
    for (int k = 0; k < m; ++k) {
      x(k, 0) = rng.uniform(0, 10), x(k, 1) = rng.uniform(0, 10);
      y(k) = label(x(k, 0), x(k, 1));
    }
  };
  gp::KernelInit init;
  init.length_scale = 2.0;
  IncrementalGpc inc(gp::make_kernel("SE", 2, init), gp::Likelihood::kProbit);
  Eigen::MatrixXd all_x(0, 2), x;
  Eigen::VectorXd all_y(0), y;
  int warm_iterations = 0;
  for (int step = 0; step < 6; ++step) {
    batch(step == 0 ? 80 : 5, x, y);
    const GpUpdate u = inc.add(x, y);
    EXPECT_TRUE(u.converged);
    EXPECT_TRUE(u.positive_definite);
    if (step > 0) warm_iterations += u.newton_iterations;
    Eigen::MatrixXd nx(all_x.rows() + x.rows(), 2);
    nx << all_x, x;
    Eigen::VectorXd ny(all_y.size() + y.size());
    ny << all_y, y;
    all_x = nx, all_y = ny;
  }
  IncrementalGpc scratch(gp::make_kernel("SE", 2, init), gp::Likelihood::kProbit);
  const GpUpdate full = scratch.add(all_x, all_y, /*warm=*/false);
  ASSERT_EQ(inc.size(), scratch.size());
  EXPECT_LT((inc.fit().f_hat - scratch.fit().f_hat).cwiseAbs().maxCoeff(), kModeTolerance);
  Eigen::MatrixXd q(50, 2);
  for (int k = 0; k < 50; ++k) q(k, 0) = rng.uniform(0, 10), q(k, 1) = rng.uniform(0, 10);
  const auto a = inc.predict(q), b = scratch.predict(q);
  EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), kModeTolerance);
  EXPECT_LT((a.variance - b.variance).cwiseAbs().maxCoeff(), kModeTolerance);
  EXPECT_LT((a.probability - b.probability).cwiseAbs().maxCoeff(), kModeTolerance);
  // Each warm update needs fewer Newton iterations than the fit from f = 0.
  EXPECT_LT(static_cast<double>(warm_iterations) / 5, full.newton_iterations);
}

}  // namespace
}  // namespace tabletop::explore
