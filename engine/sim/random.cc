#include "engine/sim/random.h"

#include <algorithm>
#include <array>

namespace classmate::sim {
namespace {

std::uint64_t SplitMix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Inverse normal CDF (Acklam's rational approximation, relative error < 1.2e-9).
double InverseNormalCdf(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                             -2.759285104469687e+02, 1.383577518672690e+02,
                             -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                             -1.556989798598866e+02, 6.680131188771972e+01,
                             -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                             -2.400758277161838e+00, -2.549732539343734e+00,
                             4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                             2.445134137142996e+00, 3.754408661907416e+00};
  const double lo = 0.02425;
  if (p < lo) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - lo) return -InverseNormalCdf(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

// 4096 quantiles (16 KB, stays in L1) with linear interpolation between them.
constexpr int kTableBits = 12;
constexpr int kTableSize = 1 << kTableBits;

struct QuantileTable {
  std::array<float, kTableSize + 1> v;
  QuantileTable() {
    for (int i = 0; i <= kTableSize; ++i) {
      const double p = std::clamp(static_cast<double>(i) / kTableSize, 0.25 / kTableSize, 1.0 - 0.25 / kTableSize);
      v[static_cast<std::size_t>(i)] = static_cast<float>(InverseNormalCdf(p));
    }
  }
};

const QuantileTable& Table() {
  static const QuantileTable table;
  return table;
}

}  // namespace

void Random::Seed(std::uint64_t seed) {
  std::uint64_t st = seed;
  for (auto& s : s_) s = SplitMix64(&st);
}

Random Random::Fork(std::uint64_t stream) const {
  std::uint64_t st = s_[0] ^ (stream * 0xD1B54A32D192ED03ull);
  Random r;
  for (auto& s : r.s_) s = SplitMix64(&st);
  return r;
}

double Random::Gaussian() {
  double u1 = Uniform();
  while (u1 <= 1e-300) u1 = Uniform();
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

float Random::FastGaussian() {
  const std::uint64_t r = Next();
  const auto i = static_cast<std::size_t>(r >> (64 - kTableBits));
  const float frac = static_cast<float>((r >> (64 - kTableBits - 20)) & 0xFFFFFu) * (1.0f / 1048576.0f);
  const auto& v = Table().v;
  return v[i] + frac * (v[i + 1] - v[i]);
}

}  // namespace classmate::sim
