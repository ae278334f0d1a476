// The Kronecker-structured FITC / SR on a lattice against the generic fitc_* and sr_* functions
// with the same inducing inputs (the grid's points) and the same SE kernel.
#include "tabletop/gp/grid_regression.hpp"

#include <Eigen/Cholesky>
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

// log N(y | 0, C) by a Cholesky of the n x n covariance C.
double gaussian_log_density(const MatrixXd& c, const VectorXd& y) {
  const MatrixXd l = Eigen::LLT<MatrixXd>(c).matrixL();
  return -0.5 * l.triangularView<Eigen::Lower>().solve(y).squaredNorm() -
         l.diagonal().array().log().sum() -
         0.5 * static_cast<double>(y.size()) * std::log(2 * M_PI);
}

// log N(y | 0, Q + Lambda) written out densely, independently of the Woodbury algebra of both
// implementations: Q = K_fu K_uu^-1 K_uf with K_uu = (Kx + jx I) (x) (Ky + jy I) (inducing index
// b + gy a), Lambda = diag(max(K_ff - Q, 0)) + sigma^2.
double dense_fitc_lml(const VectorXd& xs, const VectorXd& ys, const VectorXd& y, const VectorXd& ux,
                      const VectorXd& uy, const GridSeParams& gp, double jx, double jy) {
  const Eigen::Index n = y.size(), gx = ux.size(), gy = uy.size(), m = gx * gy;
  const double sf2 = gp.signal_std * gp.signal_std;
  auto se = [](double a, double b, double l) {
    return std::exp(-0.5 * (a - b) * (a - b) / (l * l));
  };
  MatrixXd kuu(m, m), kuf(m, n);
  for (Eigen::Index a = 0; a < gx; ++a)
    for (Eigen::Index b = 0; b < gy; ++b) {
      for (Eigen::Index a2 = 0; a2 < gx; ++a2)
        for (Eigen::Index b2 = 0; b2 < gy; ++b2)
          kuu(b + gy * a, b2 + gy * a2) =
              (sf2 * se(ux(a), ux(a2), gp.length_scale_x) + (a == a2 ? jx : 0.0)) *
              (se(uy(b), uy(b2), gp.length_scale_y) + (b == b2 ? jy : 0.0));
      for (Eigen::Index k = 0; k < n; ++k)
        kuf(b + gy * a, k) =
            sf2 * se(ux(a), xs(k), gp.length_scale_x) * se(uy(b), ys(k), gp.length_scale_y);
    }
  const MatrixXd q = kuf.transpose() * kuu.ldlt().solve(kuf);
  MatrixXd c = q;
  for (Eigen::Index k = 0; k < n; ++k)
    c(k, k) += std::max(sf2 - q(k, k), 0.0) + gp.noise_std * gp.noise_std;
  return gaussian_log_density(c, y);
}

TEST(GridGpTest, FitcLogMarginalLikelihoodEqualsTheDenseFormula) {
  for (const bool repeat : {false, true}) {
    const Problem p = problem(repeat);
    const GridSeParams gp{
        .length_scale_x = 0.25, .length_scale_y = 0.2, .signal_std = 0.7, .noise_std = 0.1};
    const GridGpResult g =
        grid_gp_regression(gp, GridApproximation::kFitc, p.lx, p.ly, p.cells, p.y, p.ux, p.uy);
    ASSERT_TRUE(g.ok) << g.message;
    const double d = dense_fitc_lml(p.x_data.col(0), p.x_data.col(1), p.y, p.ux, p.uy, gp,
                                    g.jitter_x, g.jitter_y);
    EXPECT_NEAR(g.log_marginal_likelihood, d, 1e-10 * std::abs(d)) << repeat;
  }
}

// The case of the height maps (issue 17: +212,482 with 34 x 34 inducing inputs, -299,567 with
// 50 x 50 on the same cells): many cells, a small noise, steps in the data (object edges) and
// hyperparameters fixed elsewhere. Each inducing grid is another model Q + Lambda, and FITC's
// Lambda_ii = K_ii - Q_ii + sigma^2 is noise the model may use: with inducing inputs further
// apart than a length scale it is large and the steps cost little; with more, Q -> K,
// Lambda -> sigma^2 and the steps are misfit at the small noise. So the evidence falls by many
// nats per cell as the grid gets denser, and every value is right: each equals the dense
// formula, and the densest grid reaches the exact GP's evidence (FITC's limit).
TEST(GridGpTest, FitcEvidenceOfStepDataFallsToTheExactGpsAsInducingInputsAreAdded) {
  const int nx = 40, ny = 6;
  const double ell = 0.03;
  const VectorXd lx = VectorXd::LinSpaced(nx, 0.0, 0.39), ly = VectorXd::LinSpaced(ny, 0.0, 0.05);
  std::vector<std::size_t> cells;
  VectorXd xs(nx * ny), ys(nx * ny), y(nx * ny);
  std::mt19937 gen(5);  // deliberate-seed: a fixed sample
  std::normal_distribution<double> noise(0.0, 0.002);
  for (int v = 0; v < ny; ++v)
    for (int w = 0; w < nx; ++w) {
      const auto k = static_cast<Eigen::Index>(cells.size());
      cells.push_back(static_cast<std::size_t>(v * nx + w));
      xs(k) = lx(w), ys(k) = ly(v);
      y(k) = ((w / 10) % 2 ? 0.1 : 0.0) + noise(gen);  // boxes 10 cells wide, 10 cm high
    }
  const GridSeParams gp{
      .length_scale_x = ell, .length_scale_y = ell, .signal_std = 0.05, .noise_std = 0.002};
  const VectorXd uy = inducing_axis(0.0, 0.06, 6);
  std::vector<double> lml;
  for (const int count : {4, 13, 40}) {  // inducing spacing 3.3, 1 and 0.33 length scales
    const VectorXd ux = inducing_axis(0.0, 0.4, count);
    const GridGpResult g =
        grid_gp_regression(gp, GridApproximation::kFitc, lx, ly, cells, y, ux, uy);
    ASSERT_TRUE(g.ok) << g.message;
    const double d = dense_fitc_lml(xs, ys, y, ux, uy, gp, g.jitter_x, g.jitter_y);
    // The densest grid's K_uu is ill-conditioned: the two routes agree to about 1e-8.
    EXPECT_NEAR(g.log_marginal_likelihood, d, 1e-7 * std::abs(d)) << count;
    lml.push_back(g.log_marginal_likelihood);
  }
  // The exact GP's evidence, log N(y | 0, K + sigma^2 I).
  const Eigen::Index n = y.size();
  MatrixXd c(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double r2 = (xs(i) - xs(j)) * (xs(i) - xs(j)) + (ys(i) - ys(j)) * (ys(i) - ys(j));
      c(i, j) = gp.signal_std * gp.signal_std * std::exp(-0.5 * r2 / (ell * ell)) +
                (i == j ? gp.noise_std * gp.noise_std : 0.0);
    }
  const double exact = gaussian_log_density(c, y);
  EXPECT_GT(lml[0], lml[1]);
  EXPECT_GT(lml[1], lml[2]);
  EXPECT_GT(lml[0] - lml[2], 5.0 * static_cast<double>(n));  // over 5 nats per cell
  EXPECT_LT(std::abs(lml[2] - exact), 0.01 * std::abs(lml[0] - exact));
}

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
