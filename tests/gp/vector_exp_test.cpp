// The kernels' exponentials (src/gp/vector_exp.hpp): the AVX2 path gives Eigen's own
// `(a * x).exp()` of this build bit for bit, for every length (pairs, an odd last entry) and
// over the whole range of arguments, and the kernels built on it give the same values as the
// expressions they replaced.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "../../src/gp/vector_exp.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/gp/kernels.hpp"

namespace tabletop::gp {
namespace {

using Eigen::ArrayXXd;
using Eigen::Index;
using Eigen::MatrixXd;

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The first entry whose bits differ, or -1.
Index first_difference(const ArrayXXd& a, const ArrayXXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return 0;
  for (Index i = 0; i < a.size(); ++i)
    if (bits(a(i)) != bits(b(i))) return i;
  return -1;
}

// Arguments over the whole range: the kernels' (scaled squared distances up to a few hundred),
// near zero, past underflow (exp < 1e-308, subnormal and 0) and up to overflow.
ArrayXXd arguments(Index rows, Index cols, std::uint64_t seed) {
  Rng rng(seed);
  ArrayXXd x(rows, cols);
  for (Index i = 0; i < x.size(); ++i) {
    const double u = rng.uniform();
    switch (i % 5) {
      case 0:
        x(i) = 60.0 * u;
        break;
      case 1:
        x(i) = 1e-4 * u;
        break;
      case 2:
        x(i) = 1400.0 + 200.0 * u;
        break;
      case 3:
        x(i) = -1400.0 * u;
        break;
      default:
        x(i) = 1500.0 * u;
        break;
    }
  }
  return x;
}

TEST(VectorExp, EqualsEigensExpressionBitForBitAtEveryLength) {
  for (Index n = 0; n <= 37; ++n) {
    const ArrayXXd x = arguments(n, 1, 7 + static_cast<std::uint64_t>(n));
    for (double a : {-0.5, -1.0}) {
      const ArrayXXd want = (a * x).exp();
      EXPECT_EQ(first_difference(detail::exp_of_scaled(x, a), want), -1) << "n " << n << " a " << a;
      if (detail::exp_uses_avx2()) {
        ArrayXXd got(n, 1);
        detail::exp_of_scaled_avx2(x.data(), n, a, got.data());
        EXPECT_EQ(first_difference(got, want), -1) << "avx2, n " << n << " a " << a;
      }
    }
  }
}

TEST(VectorExp, TakesTheOddLastEntryAsEigenDoes) {
  // An argument where Eigen's packet exp and std::exp differ in the last bit, so that the rule
  // for an odd last entry (Eigen's scalar std::exp) is what decides the test.
  const Eigen::ArrayXd probe = Eigen::ArrayXd::LinSpaced(100000, -60.0, 0.0);
  const Eigen::ArrayXd packet = probe.exp();  // even length: every entry in a packet
  double arg = 0;
  bool found = false;
  for (Index i = 0; i < probe.size() && !found; ++i)
    if (bits(packet(i)) != bits(std::exp(probe(i)))) arg = probe(i), found = true;
  ASSERT_TRUE(found) << "Eigen's packet exp equals std::exp on every probe";
  for (Index n = 1; n <= 9; ++n) {
    const ArrayXXd x = ArrayXXd::Constant(n, 1, -2.0 * arg);
    const ArrayXXd want = (-0.5 * x).exp();
    EXPECT_EQ(first_difference(detail::exp_of_scaled(x, -0.5), want), -1) << "n " << n;
  }
}

TEST(VectorExp, EqualsEigensExpressionBitForBitOnLargeArrays) {
  if (!detail::exp_uses_avx2())
    GTEST_SKIP() << "this CPU has no AVX2: exp_of_scaled is Eigen's expression itself";
  // 2 million arguments in an odd-sized array (an odd last entry), and the special values.
  ArrayXXd x = arguments(1001, 1999, 11);
  const double special[] = {
      0.0,    -0.0,   1e-300, 1418.3,  1419.6,
      1490.0, 1491.0, 2e3,    -1419.6, std::numeric_limits<double>::denorm_min()};
  for (std::size_t k = 0; k < std::size(special); ++k) x(static_cast<Index>(k)) = special[k];
  for (double a : {-0.5, -1.0}) {
    const ArrayXXd want = (a * x).exp();
    const ArrayXXd got = detail::exp_of_scaled(x, a);
    const Index at = first_difference(got, want);
    EXPECT_EQ(at, -1) << "a " << a << ": exp(" << a * x(std::max<Index>(at, 0))
                      << ") = " << got(std::max<Index>(at, 0)) << ", Eigen "
                      << want(std::max<Index>(at, 0));
  }
}

TEST(VectorExp, CloseToTheLibraryExp) {
  // Not a reference of the bits (Eigen's polynomial is not glibc's), but of the accuracy.
  const ArrayXXd x = 60.0 * Eigen::ArrayXd::LinSpaced(100001, 0.0, 1.0);
  const ArrayXXd got = detail::exp_of_scaled(x, -0.5);
  for (Index i = 0; i < x.size(); ++i)
    ASSERT_NEAR(got(i), std::exp(-0.5 * x(i)), 4e-16 * std::exp(-0.5 * x(i))) << x(i);
}

TEST(VectorExp, KernelsGiveTheValuesOfTheExpressionsTheyReplaced) {
  Rng rng(3);
  MatrixXd a(37, 2), b(29, 2);
  for (Index i = 0; i < a.size(); ++i) a(i) = 3.0 * rng.uniform();
  for (Index i = 0; i < b.size(); ++i) b(i) = 3.0 * rng.uniform();
  KernelInit init;
  init.length_scale = 0.7;
  init.signal_std = 1.3;
  // The distances as the kernels compute them: ((a_k - b_k) * inv_ell)^2 summed over k, with
  // inv_ell as each kernel computes it (SE: std::exp; SEARD: Eigen's exp of its vector).
  const auto distances = [&](double s) {
    ArrayXXd d = ArrayXXd::Zero(a.rows(), b.rows());
    for (Index k = 0; k < 2; ++k)
      for (Index j = 0; j < b.rows(); ++j)
        for (Index i = 0; i < a.rows(); ++i) {
          const double t = (a(i, k) - b(j, k)) * s;
          d(i, j) += t * t;
        }
    return d;
  };
  const ArrayXXd d = distances(std::exp(-std::log(0.7)));
  const ArrayXXd d_ard =
      distances((-Eigen::VectorXd::Constant(3, std::log(0.7)).head(2).array()).exp()(0));
  const double sf2 = std::exp(2.0 * std::log(1.3));
  const MatrixXd se = make_kernel("SE", 2, init)->cross(a, b);
  EXPECT_EQ(first_difference(se.array(), sf2 * (-0.5 * d).exp()), -1);
  const MatrixXd ard = make_kernel("SEARD", 2, init)->cross(a, b);
  EXPECT_EQ(first_difference(ard.array(), sf2 * (-0.5 * d_ard).exp()), -1);
  const ArrayXXd t = std::sqrt(3.0) * d.sqrt();
  const MatrixXd m3 = make_kernel("Mat3", 2, init)->cross(a, b);
  EXPECT_EQ(first_difference(m3.array(), sf2 * ((1.0 + t) * (-t).exp())), -1);
}

}  // namespace
}  // namespace tabletop::gp
