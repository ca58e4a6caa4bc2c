#pragma once
// A small deterministic random source. The simulator must give the same
// session byte for byte for a given seed on every machine, so it does not use
// std::*_distribution (their algorithms are implementation-defined).

#include <cmath>
#include <cstdint>

namespace classmate::sim {

/// xoshiro256** seeded through splitmix64.
class Random {
 public:
  explicit Random(std::uint64_t seed = 1) { Seed(seed); }

  void Seed(std::uint64_t seed);
  /// A generator for a sub-stream (e.g. one per sensor), independent of how
  /// many numbers other streams draw.
  Random Fork(std::uint64_t stream) const;

  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// True with probability p.
  bool Bernoulli(double p) { return p > 0.0 && Uniform() < p; }
  /// Exponential with rate lambda (mean 1/lambda).
  double Exponential(double lambda) { return -std::log1p(-Uniform()) / lambda; }
  /// Standard normal (Box-Muller, one value per call so streams stay simple).
  double Gaussian();
  /// Standard normal from an interpolated quantile table: a few nanoseconds,
  /// tails cut at about 3.9 sigma (variance 0.999). Used per depth pixel.
  float FastGaussian();

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4] = {};
};

}  // namespace classmate::sim
