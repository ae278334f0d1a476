// The Laplace profile's timers: each part counts its own thread CPU time, nested parts apart, and
// nothing is recorded without a sink.
#include "tabletop/gp/profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <ctime>

#include "tabletop/gp/kernels.hpp"
#include "tabletop/gp/laplace.hpp"

namespace tabletop::gp {
namespace {

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Burns about `seconds` of this thread's CPU time.
double spin(double seconds) {
  const double until = cpu_now() + seconds;
  double x = 0;
  while (cpu_now() < until) x += std::sin(x + 1.0);
  return x;
}

TEST(LaplaceProfile, NestedTimersCountTheirTimeOnceEach) {
  LaplaceProfile p;
  set_laplace_profile(&p);
  const double t0 = cpu_now();
  {
    const ProfileTimer outer(&LaplaceProfile::kernel_s);
    spin(0.02);
    {
      const ProfileTimer inner(&LaplaceProfile::factor_s);
      spin(0.03);
    }
    spin(0.02);
  }
  const double total = cpu_now() - t0;
  set_laplace_profile(nullptr);
  EXPECT_NEAR(p.factor_s, 0.03, 0.01);
  EXPECT_NEAR(p.kernel_s, 0.04, 0.01);                 // the outer part without the inner one
  EXPECT_NEAR(p.kernel_s + p.factor_s, total, 0.002);  // together: the time, once
}

TEST(LaplaceProfile, AFitsPartsAddUpToItsTimeAndNothingIsRecordedWithoutASink) {
  const int n = 300;
  Eigen::MatrixXd x(n, 2);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    x.row(i) << i % 20, i / 20;
    y(i) = (i % 20) < 10 ? 1.0 : -1.0;
  }
  const auto kernel = make_kernel("SE", 2);
  LaplaceProfile p;
  set_laplace_profile(&p);
  const double t0 = cpu_now();
  const LaplaceFit fit = laplace_fit(*kernel, x, y, Likelihood::kProbit, true);
  laplace_predict(*kernel, x, fit, x, Likelihood::kProbit);
  const double total = cpu_now() - t0;
  set_laplace_profile(nullptr);
  const double parts = p.kernel_s + p.factor_s + p.mode_other_s + p.gradient_s +
                       p.predict_kernel_s + p.predict_solve_s + p.predict_other_s;
  EXPECT_GT(p.factorizations, 1);
  EXPECT_EQ(p.inverses, 1);
  EXPECT_GT(p.predict_flops, 0.0);
  EXPECT_GT(p.factor_s, 0.0);
  EXPECT_GE(p.mode_other_s, 0.0);
  EXPECT_GE(p.predict_other_s, 0.0);
  EXPECT_LE(parts, total + 1e-6);
  EXPECT_GT(parts, 0.9 * total);  // the parts cover the fit and the prediction

  const LaplaceProfile before = p;
  laplace_fit(*kernel, x, y, Likelihood::kProbit, true);
  EXPECT_EQ(p.factorizations, before.factorizations);
  EXPECT_EQ(p.factor_s, before.factor_s);
}

}  // namespace
}  // namespace tabletop::gp
