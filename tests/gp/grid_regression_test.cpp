// The Kronecker-structured FITC / SR on a lattice against the generic fitc_* and sr_* functions
// with the same inducing inputs (the grid's points) and the same SE kernel.
#include "tabletop/gp/grid_regression.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/gp/kernels.hpp"
#include "tabletop/gp/sparse_regression.hpp"

namespace tabletop::gp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Problem {
  VectorXd lx, ly, ux, uy, y;
  std::vector<std::size_t> cells;
  MatrixXd x_data, x_all, u;
};

Problem problem(bool repeat_cells) {
  Problem p;
  p.lx = VectorXd::LinSpaced(13, 0.02, 0.98);
  p.ly = VectorXd::LinSpaced(9, 0.05, 0.75);
  p.ux = inducing_axis(0.0, 1.0, 4);
  p.uy = inducing_axis(0.0, 0.8, 5);
  std::mt19937 gen(3);
  std::uniform_int_distribution<std::size_t> cell(0, 13 * 9 - 1);
  std::normal_distribution<double> noise(0.0, 0.05);
  const int n = repeat_cells ? 150 : 60;
  for (int k = 0; k < n; ++k) p.cells.push_back(cell(gen));
  p.x_data.resize(n, 2);
  p.y.resize(n);
  for (int k = 0; k < n; ++k) {
    const double x = p.lx(static_cast<Eigen::Index>(p.cells[k] % 13));
    const double y = p.ly(static_cast<Eigen::Index>(p.cells[k] / 13));
    p.x_data.row(k) << x, y;
    p.y(k) = std::sin(6 * x) * std::cos(4 * y) + noise(gen);
  }
  p.x_all.resize(13 * 9, 2);
  for (int c = 0; c < 13 * 9; ++c) p.x_all.row(c) << p.lx(c % 13), p.ly(c / 13);
  p.u.resize(20, 2);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 5; ++b) p.u.row(b + 5 * a) << p.ux(a), p.uy(b);
  return p;
}

std::unique_ptr<Kernel> seard(double lx, double ly, double sf) {
  auto k = make_kernel("SEARD", 2, KernelInit{});
  Eigen::VectorXd theta(3);
  theta << std::log(lx), std::log(ly), std::log(sf);
  k->set_params(theta);
  return k;
}

constexpr double kTol = 1e-10;

void compare(bool repeat_cells, double lx, double ly) {
  const Problem p = problem(repeat_cells);
  const GridSeParams gp{
      .length_scale_x = lx, .length_scale_y = ly, .signal_std = 0.7, .noise_std = 0.1};
  const auto kernel = seard(lx, ly, 0.7);
  // FITC.
  const GridGpResult g =
      grid_gp_regression(gp, GridApproximation::kFitc, p.lx, p.ly, p.cells, p.y, p.ux, p.uy);
  ASSERT_TRUE(g.ok) << g.message;
  const FitcPosterior post = fitc_posterior(*kernel, 0.1, p.u, p.x_data, p.y);
  ASSERT_TRUE(post.ok);
  ASSERT_EQ(post.jitter, 0.0);
  ASSERT_EQ(g.jitter_x, 0.0);
  ASSERT_EQ(g.jitter_y, 0.0);
  const RegressionPrediction ref = fitc_predict(*kernel, p.u, post, p.x_all);
  ASSERT_EQ(g.mean.size(), ref.mean.size());
  for (Eigen::Index c = 0; c < ref.mean.size(); ++c) {
    EXPECT_NEAR(g.mean(c), ref.mean(c), kTol) << c;
    EXPECT_NEAR(g.variance(c), ref.variance(c), kTol) << c;
  }
  EXPECT_NEAR(g.log_marginal_likelihood, post.log_marginal_likelihood,
              kTol * std::abs(post.log_marginal_likelihood));
  // SR.
  const GridGpResult s =
      grid_gp_regression(gp, GridApproximation::kSr, p.lx, p.ly, p.cells, p.y, p.ux, p.uy);
  ASSERT_TRUE(s.ok) << s.message;
  const SrPosterior sp = sr_posterior(*kernel, 0.1, p.u, p.x_data, p.y);
  ASSERT_TRUE(sp.ok);
  const RegressionPrediction sref = sr_predict(*kernel, p.u, sp, p.x_all);
  for (Eigen::Index c = 0; c < sref.mean.size(); ++c) {
    EXPECT_NEAR(s.mean(c), sref.mean(c), kTol) << c;
    EXPECT_NEAR(s.variance(c), sref.variance(c), kTol) << c;
  }
}

TEST(GridGpTest, FitcAndSrEqualTheGenericEquationsOnTheGrid) { compare(false, 0.2, 0.2); }
TEST(GridGpTest, RepeatedCellsAndAnisotropicLengthScales) { compare(true, 0.3, 0.15); }

TEST(GridGpTest, FarFromDataTheFitcVarianceReturnsToThePrior) {
  // Data in the columns x <= 0.9 only. Far from them Sigma -> K_uu^-1, so FITC's variance
  // K** - Q** + K*u Sigma Ku* returns to the prior sf^2, while SR's, K*u Sigma Ku* -> Q**, keeps
  // only the part of the prior the inducing inputs span (less than sf^2 between them).
  const VectorXd lx = VectorXd::LinSpaced(40, 0.0, 3.9), ly = VectorXd::LinSpaced(5, 0.0, 0.4);
  std::vector<std::size_t> cells;
  VectorXd y(50);
  for (int k = 0; k < 50; ++k) {
    cells.push_back(static_cast<std::size_t>((k % 5) * 40 + k / 5));  // columns 0 .. 9
    y(k) = 0.1 * k;
  }
  const GridSeParams gp{
      .length_scale_x = 0.1, .length_scale_y = 0.1, .signal_std = 0.5, .noise_std = 0.05};
  const VectorXd ux = inducing_axis(0.0, 4.0, 20), uy = inducing_axis(0.0, 0.4, 2);
  const GridGpResult f = grid_gp_regression(gp, GridApproximation::kFitc, lx, ly, cells, y, ux, uy);
  const GridGpResult s = grid_gp_regression(gp, GridApproximation::kSr, lx, ly, cells, y, ux, uy);
  ASSERT_TRUE(f.ok && s.ok);
  EXPECT_NEAR(f.variance(39), 0.25, 1e-12);
  EXPECT_NEAR(f.mean(39), 0.0, 1e-12);
  EXPECT_LT(s.variance(39), 0.25 - 0.01);
  EXPECT_GT(s.variance(39), 0.0);
}

TEST(GridGpTest, BadArgumentsThrow) {
  const Problem p = problem(false);
  const GridSeParams ok;
  const auto run = [&](const GridSeParams& gp, const std::vector<std::size_t>& cells,
                       const VectorXd& y, const VectorXd& ux) {
    return grid_gp_regression(gp, GridApproximation::kFitc, p.lx, p.ly, cells, y, ux, p.uy);
  };
  EXPECT_THROW(run({.length_scale_x = 0.0}, p.cells, p.y, p.ux), std::invalid_argument);
  EXPECT_THROW(run({.noise_std = -1.0}, p.cells, p.y, p.ux), std::invalid_argument);
  EXPECT_THROW(run(ok, p.cells, p.y.head(3), p.ux), std::invalid_argument);
  std::vector<std::size_t> outside = p.cells;
  outside[0] = 13 * 9;
  EXPECT_THROW(run(ok, outside, p.y, p.ux), std::invalid_argument);
  VectorXd bad_y = p.y;
  bad_y(2) = std::nan("");
  EXPECT_THROW(run(ok, p.cells, bad_y, p.ux), std::invalid_argument);
  EXPECT_THROW(run(ok, p.cells, p.y, VectorXd()), std::invalid_argument);
  EXPECT_THROW(inducing_axis(0.0, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(inducing_axis(1.0, 0.0, 3), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::gp
