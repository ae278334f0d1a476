// The planner's variance field after k measurements equals the predictive variance of a GP
// fitted from scratch on the data plus those measurements (with their own noise).
#include "tabletop/explore/variance_field.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "tabletop/core/rng.hpp"

namespace tabletop::explore {
namespace {

// The latent predictive variance at `xq` of a GP on `x` with per-point noise variances `r`,
// computed directly: k(q, q) - k(q, X) (K + diag(r))^-1 k(X, q).
Eigen::VectorXd direct_variance(const gp::Kernel& k, const Eigen::MatrixXd& x,
                                const Eigen::VectorXd& r, const Eigen::MatrixXd& xq) {
  Eigen::MatrixXd a = k.matrix(x);
  a.diagonal() += r;
  const Eigen::LLT<Eigen::MatrixXd> llt(a);
  const Eigen::MatrixXd ks = k.cross(x, xq);
  return k.diag(xq) - (ks.array() * llt.solve(ks).array()).colwise().sum().transpose().matrix();
}

struct Data {
  std::unique_ptr<gp::Kernel> kernel;
  Eigen::MatrixXd x, xq;
  Eigen::VectorXd y;
  double noise = 0.05;
  gp::RegressionPosterior post;
};

Data make_data() {
  Data s;
  gp::KernelInit init;
  init.length_scale = 1.5;
  init.signal_std = 0.8;
  s.kernel = gp::make_kernel("SE", 2, init);
  Rng rng(5);
  s.x.resize(40, 2);
  s.y.resize(40);
  for (int i = 0; i < 40; ++i)
    s.x(i, 0) = rng.uniform(0, 4), s.x(i, 1) = rng.uniform(0, 10), s.y(i) = rng.normal();
  s.xq.resize(100, 2);  // a 10 x 10 grid, half of it (x > 4) far from the data
  for (int i = 0; i < 100; ++i) s.xq(i, 0) = i % 10, s.xq(i, 1) = i / 10;
  s.post = gp::regression_posterior(*s.kernel, s.noise, s.x, s.y, false);
  return s;
}

TEST(VarianceField, BaseVarianceIsTheRegressorsPrediction) {
  const Data s = make_data();
  const VarianceField f(*s.kernel, s.x, s.post, s.xq);
  const Eigen::VectorXd expected = gp::regression_predict(*s.kernel, s.x, s.post, s.xq).variance;
  EXPECT_LT((f.variance() - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(VarianceField, AfterKMeasurementsEqualsTheGpOnAllThePoints) {
  const Data s = make_data();
  VarianceField f(*s.kernel, s.x, s.post, s.xq);
  Eigen::MatrixXd x_all = s.x;
  Eigen::VectorXd r_all = Eigen::VectorXd::Constant(s.x.rows(), s.noise * s.noise);
  // Seven measurements with their own noise, one of them twice (a cell measured again).
  const std::vector<std::pair<int, double>> measured{{55, 1e-4}, {77, 1e-4}, {99, 4e-4}, {55, 1e-4},
                                                     {8, 1e-2},  {60, 1e-6}, {61, 1e-6}};
  for (const auto& [q, r] : measured) {
    f.add(q, r);
    x_all.conservativeResize(x_all.rows() + 1, 2);
    x_all.row(x_all.rows() - 1) = s.xq.row(q);
    r_all.conservativeResize(r_all.size() + 1);
    r_all(r_all.size() - 1) = r;
    // Rank-one downdates accumulate round-off in variances of order sf^2 = 0.64.
    EXPECT_LT((f.variance() - direct_variance(*s.kernel, x_all, r_all, s.xq)).cwiseAbs().maxCoeff(),
              1e-9)
        << "after " << f.added() << " measurements";
  }
  // A measured cell's variance is at most its measurement noise.
  EXPECT_LE(f.variance()(77), 1e-4);
  EXPECT_EQ(f.added(), measured.size());
}

TEST(VarianceField, RefusesBadInput) {
  const Data s = make_data();
  VarianceField f(*s.kernel, s.x, s.post, s.xq);
  EXPECT_THROW(f.add(100, 1e-4), std::out_of_range);
  EXPECT_THROW(f.add(3, 0.0), std::invalid_argument);
  EXPECT_THROW(VarianceField(*s.kernel, s.x, s.post, s.xq, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::explore
