#pragma once
// Seeded random numbers. Every trial owns an Rng derived from (master seed, study, trial index);
// there is no global generator. The generator (xoshiro256**) and the distributions are written
// here rather than taken from <random> so that streams are identical on every standard library.
#include <cstdint>
#include <string_view>

namespace tabletop {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  /// Generator for one unit of work: mixes the master seed, a stream name and indices.
  static Rng derive(std::uint64_t master_seed, std::string_view stream, std::uint64_t index_a,
                    std::uint64_t index_b = 0);

  std::uint64_t next_u64();
  /// Uniform on [0, 1) with 53 random bits.
  double uniform();
  /// Uniform on [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n); n must be > 0.
  std::uint64_t uniform_index(std::uint64_t n);
  /// Standard normal (Marsaglia polar method).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::uint64_t s_[4];
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

/// SplitMix64 finaliser: a bijective 64-bit mix, used to derive seeds.
std::uint64_t mix64(std::uint64_t x);

}  // namespace tabletop
