#pragma once
// exp(a x) of every entry of an array, with the values Eigen's own `(a * x).exp()` gives in this
// build (baseline x86-64: SSE2 packets of two, each pair through Eigen's polynomial pexp, an odd
// last entry through std::exp), at twice the packet width where the CPU has AVX2: the same
// polynomial in the same operations, without fused multiply-adds, is bit for bit the same
// (test VectorExp.*). The exponentials were most of the kernels' time (the SE kernel's
// cross-covariances: 15% of a 500 x 500 height-map trial's CPU before this path, about 6% with it).
#include <Eigen/Core>

namespace tabletop::gp::detail {

/// exp(a * x), entry by entry, equal bit for bit to Eigen's `(a * x).exp()` of this build.
Eigen::ArrayXXd exp_of_scaled(const Eigen::ArrayXXd& x, double a);
Eigen::ArrayXXd exp_of_scaled(const Eigen::MatrixXd& x, double a);

/// Whether exp_of_scaled takes the AVX2 path on this CPU (else Eigen's expression itself).
bool exp_uses_avx2();

/// The AVX2 path on its own: out[i] = exp(a * x[i]) for i < n, pairs from index 0 as Eigen's SSE2
/// loop takes them, an odd last entry by std::exp. Only on a CPU with AVX2 (exp_uses_avx2()).
void exp_of_scaled_avx2(const double* x, Eigen::Index n, double a, double* out);

}  // namespace tabletop::gp::detail
