#include "vector_exp.hpp"

#include <stdexcept>

namespace tabletop::gp::detail {

#if defined(TABLETOP_AVX2_EXP)
bool exp_uses_avx2() {
  static const bool yes = [] {
    __builtin_cpu_init();  // also when first asked during static initialisation
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return yes;
}
#else
bool exp_uses_avx2() { return false; }
void exp_of_scaled_avx2(const double*, Eigen::Index, double, double*) {
  throw std::logic_error(
      "exp_of_scaled_avx2: this build has no AVX2 path (exp_uses_avx2 is false)");
}
#endif

namespace {

template <typename Dense>
Eigen::ArrayXXd exp_of(const Dense& x, double a) {
  if (!exp_uses_avx2()) return (a * x.array()).exp();
  Eigen::ArrayXXd out(x.rows(), x.cols());
  exp_of_scaled_avx2(x.data(), x.size(), a, out.data());
  return out;
}

}  // namespace

Eigen::ArrayXXd exp_of_scaled(const Eigen::ArrayXXd& x, double a) { return exp_of(x, a); }
Eigen::ArrayXXd exp_of_scaled(const Eigen::MatrixXd& x, double a) { return exp_of(x, a); }

}  // namespace tabletop::gp::detail
