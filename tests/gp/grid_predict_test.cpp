// The grid way of alg. 3.2's mean and variance (src/gp/grid_predict.cpp) against the direct
// formulas, computed here with Eigen's own triangular solve: the same numbers to rounding, for
// every separable kernel, both likelihoods, whole and partial grids, shuffled test points and
// training points on and off the grid; and the direct way where the grid way does not apply.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <vector>

#include "tabletop/core/rng.hpp"
#include "tabletop/gp/kernels.hpp"
#include "tabletop/gp/laplace.hpp"
#include "tabletop/gp/profile.hpp"

namespace tabletop::gp {
namespace {

struct Direct {
  Eigen::VectorXd mean, variance;
};

// mean = K*^T dlogp, variance = k** - |L^-1 W^1/2 K*|^2 (R&W alg. 3.2, lines 4-6).
Direct direct(const Kernel& k, const Eigen::MatrixXd& x, const LaplaceFit& fit,
              const Eigen::MatrixXd& xs) {
  const Eigen::MatrixXd ks = k.cross(x, xs);
  const Eigen::MatrixXd v =
      fit.chol_b.triangularView<Eigen::Lower>().solve(fit.sqrt_w.asDiagonal() * ks);
  return {ks.transpose() * fit.dlogp,
          (k.diag(xs) - v.colwise().squaredNorm().transpose()).cwiseMax(0.0)};
}

// Cells (i, j) of a w x h grid, spacing 1, in a shuffled order.
Eigen::MatrixXd grid_cells(int w, int h, Rng& rng, double keep = 1.0) {
  std::vector<Eigen::RowVector2d> cells;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (rng.uniform() < keep) cells.emplace_back(i, j);
  for (std::size_t i = cells.size(); i > 1; --i)
    std::swap(cells[i - 1], cells[static_cast<std::size_t>(rng.uniform_index(i))]);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(cells.size()), 2);
  for (std::size_t i = 0; i < cells.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = cells[i];
  return x;
}

Eigen::VectorXd labels_of(const Eigen::MatrixXd& x, Rng& rng) {
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const bool inside = (x.row(i) - Eigen::RowVector2d(24, 18)).norm() < 12;
    y(i) = (inside != (rng.uniform() < 0.1)) ? 1.0 : -1.0;
  }
  return y;
}

struct Case {
  const char* kernel;
  Likelihood likelihood;
  bool training_on_grid;  // else on a few off-grid columns (distinct x values, any y)
  double test_fraction;   // of the 60 x 50 grid's cells
};

class GridPrediction : public ::testing::TestWithParam<Case> {};

TEST_P(GridPrediction, EqualsTheDirectSolveToRounding) {
  const Case c = GetParam();
  Rng rng(41);
  Eigen::MatrixXd x;
  if (c.training_on_grid) {
    x = grid_cells(60, 50, rng, 0.1);
  } else {
    x.resize(300, 2);
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      x.row(i) << 0.37 + 1.5 * static_cast<double>(rng.uniform_index(40)), rng.uniform(0, 50);
  }
  const Eigen::VectorXd y = labels_of(x, rng);
  KernelInit init;
  init.length_scale = 2.5;
  init.signal_std = 3.0;
  auto k = make_kernel(c.kernel, 2, init);
  if (k->num_params() == 3) k->set_params(Eigen::Vector3d(std::log(1.7), std::log(3.4), 1.0));
  const LaplaceFit fit = laplace_fit(*k, x, y, c.likelihood, false);
  ASSERT_TRUE(fit.converged);
  const Eigen::MatrixXd xs = grid_cells(60, 50, rng, c.test_fraction);
  LaplaceProfile prof;
  set_laplace_profile(&prof);
  const LaplacePrediction p = laplace_predict(*k, x, fit, xs, c.likelihood);
  set_laplace_profile(nullptr);
  const double n = static_cast<double>(x.rows()), solve_flops = n * n * double(xs.rows());
  EXPECT_LT(prof.predict_flops, solve_flops) << "the grid way was not taken";
  const Direct d = direct(*k, x, fit, xs);
  const double sf2 = k->diag(xs.topRows(1))(0);
  for (Eigen::Index i = 0; i < xs.rows(); ++i) {
    EXPECT_NEAR(p.mean(i), d.mean(i), 1e-12 * (1 + std::abs(d.mean(i)))) << i;
    EXPECT_NEAR(p.variance(i), d.variance(i), 1e-11 * sf2) << i;
  }
  const LaplacePrediction pd = laplace_predict(*k, x, fit, xs.topRows(3), c.likelihood);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(p.probability(i), pd.probability(i), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Kernels, GridPrediction,
                         ::testing::Values(Case{"SE", Likelihood::kLogistic, true, 1.0},
                                           Case{"SE", Likelihood::kProbit, true, 0.6},
                                           Case{"SEARD", Likelihood::kLogistic, true, 0.8},
                                           Case{"SEARD", Likelihood::kProbit, false, 1.0},
                                           Case{"SE", Likelihood::kLogistic, false, 0.7}));

TEST(GridPrediction, FewOrScatteredTestPointsAndOtherKernelsTakeTheDirectSolve) {
  Rng rng(5);
  const Eigen::MatrixXd x = grid_cells(20, 20, rng, 0.5);
  const Eigen::VectorXd y = labels_of(x, rng);
  Eigen::MatrixXd scattered(300, 2);
  for (Eigen::Index i = 0; i < scattered.rows(); ++i)
    scattered.row(i) << rng.uniform(0, 20), rng.uniform(0, 20);
  for (const char* name : {"SE", "Mat3", "RQ", "NN"}) {
    auto k = make_kernel(name, 2);
    const LaplaceFit fit = laplace_fit(*k, x, y, Likelihood::kLogistic, false);
    for (const Eigen::MatrixXd& xs :
         {Eigen::MatrixXd(x.topRows(4)), scattered, grid_cells(20, 20, rng)}) {
      if (k->separable() && xs.rows() == 400) continue;  // a whole grid: the grid way
      LaplaceProfile prof;
      set_laplace_profile(&prof);
      const LaplacePrediction p = laplace_predict(*k, x, fit, xs, Likelihood::kLogistic);
      set_laplace_profile(nullptr);
      const double n = static_cast<double>(x.rows());
      EXPECT_DOUBLE_EQ(prof.predict_flops, n * n * double(xs.rows())) << name;
      const Direct d = direct(*k, x, fit, xs);
      EXPECT_LE((p.mean - d.mean).cwiseAbs().maxCoeff(), 1e-12) << name;
      EXPECT_LE((p.variance - d.variance).cwiseAbs().maxCoeff(), 1e-12) << name;
    }
  }
}

TEST(GridPrediction, OneTrainingPointAndRepeatedTestPointsMatchTheDirectSolve) {
  Rng rng(13);
  for (const Eigen::Index n : {Eigen::Index{1}, Eigen::Index{2}}) {
    Eigen::MatrixXd x(n, 2);
    x.row(0) << 3, 4;
    if (n == 2) x.row(1) << 3, 4;  // the same cell twice
    Eigen::VectorXd y = Eigen::VectorXd::Ones(n);
    auto k = make_kernel("SE", 2);
    const LaplaceFit fit = laplace_fit(*k, x, y, Likelihood::kProbit, false);
    Eigen::MatrixXd xs = grid_cells(12, 9, rng);
    xs.conservativeResize(xs.rows() + 5, 2);
    xs.bottomRows(5) = xs.topRows(5);  // five cells asked twice
    LaplaceProfile prof;
    set_laplace_profile(&prof);
    const LaplacePrediction p = laplace_predict(*k, x, fit, xs, Likelihood::kProbit);
    set_laplace_profile(nullptr);
    // (at one or two points the grid way's count, L's inverse and the products, exceeds the
    // solve's n^2 per point, but it spares the kernel entries; the direct way counts exactly
    // n^2 m)
    EXPECT_NE(prof.predict_flops, double(n * n) * double(xs.rows()))
        << "the grid way was not taken";
    const Direct d = direct(*k, x, fit, xs);
    EXPECT_LE((p.mean - d.mean).cwiseAbs().maxCoeff(), 1e-12) << n;
    EXPECT_LE((p.variance - d.variance).cwiseAbs().maxCoeff(), 1e-12) << n;
    for (Eigen::Index i = 0; i < 5; ++i)
      EXPECT_EQ(p.probability(i), p.probability(xs.rows() - 5 + i)) << i;
  }
}

TEST(KernelAxes, TheFactorsMultiplyToTheKernelAndOnlySeparableKernelsHaveThem) {
  Rng rng(9);
  Eigen::MatrixXd a(7, 2), b(5, 2);
  for (Eigen::Index i = 0; i < a.rows(); ++i) a.row(i) << rng.uniform(0, 9), rng.uniform(0, 9);
  for (Eigen::Index i = 0; i < b.rows(); ++i) b.row(i) << rng.uniform(0, 9), rng.uniform(0, 9);
  for (const char* name : {"SE", "SEARD"}) {
    KernelInit init;
    init.signal_std = 2.0;
    auto k = make_kernel(name, 2, init);
    if (k->num_params() == 3) k->set_params(Eigen::Vector3d(0.3, 1.1, std::log(2.0)));
    ASSERT_TRUE(k->separable()) << name;
    const Eigen::MatrixXd prod = (k->axis_cross(a.col(0), b.col(0), 0).array() *
                                  k->axis_cross(a.col(1), b.col(1), 1).array())
                                     .matrix();
    EXPECT_LE((prod - k->cross(a, b)).cwiseAbs().maxCoeff(), 1e-14 * 4.0) << name;
    EXPECT_THROW(k->axis_cross(a.col(0), b.col(0), 2), std::invalid_argument) << name;
  }
  for (const char* name : {"Mat1", "Mat3", "Mat5", "RQ", "NN"}) {
    auto k = make_kernel(name, 2);
    EXPECT_FALSE(k->separable()) << name;
    EXPECT_THROW(k->axis_cross(a.col(0), b.col(0), 0), std::logic_error) << name;
  }
}

}  // namespace
}  // namespace tabletop::gp
