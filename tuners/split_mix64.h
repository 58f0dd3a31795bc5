// splitmix64: a tiny, portable, seeded random generator for the tuner (Latin-hypercube
// starts, covariance samples). The standard distributions are not portable across library
// versions, so the same seed would not give the same gains everywhere; this one does.
#pragma once

#include <cmath>
#include <cstdint>

namespace ninatune::tuners {

struct SplitMix64 {
  std::uint64_t state;

  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in (0, 1).
  double Uniform() { return (static_cast<double>(Next() >> 11) + 0.5) * 0x1.0p-53; }
  // Uniform integer in [0, n).
  std::uint64_t Below(std::uint64_t n) { return Next() % n; }
  // Standard normal by Box-Muller, one value per call.
  double Normal() {
    const double u1 = Uniform();
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
  }
};

}  // namespace ninatune::tuners
