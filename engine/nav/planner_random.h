#pragma once
// The random numbers of the randomised planners: std::mt19937_64 (whose
// sequence the C++ standard fixes) turned into integers, reals and normals
// here rather than by the std:: distributions, whose output differs between
// standard libraries. A planner seeded the same plans the same everywhere.

#include <cmath>
#include <cstdint>
#include <random>

namespace classmate::nav {

class PlannerRandom {
 public:
  explicit PlannerRandom(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, n) for n >= 1 (multiply-shift on the high 32 bits).
  int Index(int n) { return static_cast<int>(((engine_() >> 32) * static_cast<std::uint64_t>(n)) >> 32); }
  /// Uniform in [0, 1).
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  bool Chance(double p) { return Uniform() < p; }
  /// Standard normal (Box-Muller).
  double Normal() {
    const double u = 1.0 - Uniform();  // (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * Uniform());
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace classmate::nav
