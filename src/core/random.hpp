#pragma once

#include <cmath>
#include <cstdint>

#include "core/constants.hpp"
#include "core/vec3.hpp"

// A small random stream whose numbers are the same on every platform and standard library
// (std::uniform_real_distribution is not), so a seed names one run everywhere. SplitMix64
// (Steele, Lea & Flood 2014) is plenty for initial conditions; nothing here is cryptographic.

namespace regolith {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// A direction uniform on the unit sphere.
  Vec3 direction() {
    const double z = uniform(-1.0, 1.0);
    const double phi = 2.0 * pi * uniform();
    const double s = std::sqrt(1.0 - z * z);
    return {s * std::cos(phi), s * std::sin(phi), z};
  }

 private:
  std::uint64_t state_;
};

}  // namespace regolith
