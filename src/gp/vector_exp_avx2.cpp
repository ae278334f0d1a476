// Compiled with -mavx2 -mno-fma (CMakeLists.txt) and called only where the CPU has AVX2
// (exp_uses_avx2). Only Eigen's Packet4d functions are used here: no other TU of this build
// instantiates them, so no inline function compiled for AVX2 can stand in for a baseline one.
#include <Eigen/Core>
#include <cmath>

#include "vector_exp.hpp"

#if !defined(__AVX2__) || defined(__FMA__)
#error "vector_exp_avx2.cpp needs -mavx2 and no FMA (bit-equality with the SSE2 polynomial)"
#endif

namespace tabletop::gp::detail {

void exp_of_scaled_avx2(const double* x, Eigen::Index n, double a, double* out) {
  using Eigen::internal::Packet4d;
  namespace ei = Eigen::internal;
  const Packet4d scale = ei::pset1<Packet4d>(a);
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4)
    ei::pstoreu(out + i, ei::pexp(ei::pmul(scale, ei::ploadu<Packet4d>(x + i))));
  if (i + 2 <= n) {  // one more pair, in a packet padded with zeros
    alignas(32) double in[4] = {x[i], x[i + 1], 0.0, 0.0}, res[4];
    ei::pstore(res, ei::pexp(ei::pmul(scale, ei::pload<Packet4d>(in))));
    out[i] = res[0], out[i + 1] = res[1];
    i += 2;
  }
  if (i < n) out[i] = std::exp(a * x[i]);  // Eigen's scalar tail
}

}  // namespace tabletop::gp::detail
