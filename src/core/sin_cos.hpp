#pragma once

#include <array>
#include <cmath>

// The sine and cosine of a latitude, for the lune's per-grain forces (the rotating frame, the
// curved side walls): every free grain needs both at every step, and the call into libm's
// sincos (its range reduction, its dispatch) was a tenth of a one-thread step of the paper's
// lune. A latitude lies within [-pi/2, pi/2], where the Taylor series converge fast enough to be
// used as they are: inline, no call, one branch (the range) that a lune never takes. Outside the
// range this is libm's.
//
// Accuracy (tests/unit/test_sin_cos.cpp): within 4.0e-16 (sine) and 2.3e-16 (cosine) of the
// exact values, absolute, over the range (libm: 5.6e-17); the terms left out are below 2e-17.
// A frame force is then off by at most about 1e-15 of m r omega^2. The operations are fixed
// (no contraction, CMakeLists.txt), so the result has the same bits on any thread count and
// instruction set.

namespace regolith {

struct SinCos {
  double sin, cos;
};

/// |x| up to which sin_cos sums the series [rad]: past the poles by 10 degrees.
inline constexpr double sin_cos_series_range = 1.75;

namespace detail {
// 1/n! as a double, by successive divisions (each within an ulp or two of the exact value; the
// terms they scale are small except for the first few, which come out exact or rounded once).
constexpr double inverse_factorial(int n) {
  double f = 1.0;
  for (int k = 2; k <= n; ++k) f /= k;
  return f;
}

// -1/F! + x^2/(F+2)! - x^4/(F+4)! + ... + x^18/(F+18)! by Estrin's scheme: the pairs, then their
// pairs, are independent, so the sum takes five dependent steps instead of Horner's ten.
template <int F, class T>
[[gnu::always_inline]] inline T alternating_series(T x2, T x4, T x8, T x16) {
  static constexpr std::array<double, 10> c = [] {
    std::array<double, 10> a{};
    for (int k = 0; k < 10; ++k) a[k] = inverse_factorial(F + 2 * k);
    return a;
  }();
  const auto pair = [&](int k) { return x2 * c[k + 1] - c[k]; };
  return (pair(0) + x4 * pair(2)) + x8 * (pair(4) + x4 * pair(6)) + x16 * pair(8);
}
}  // namespace detail

template <class T>
struct SinCosOf {
  T sin, cos;
};

/// The series of sin_cos alone, for |x| <= sin_cos_series_range, on a double or on a vector of
/// them (core/flat_columns.hpp's Double8): each lane sees sin_cos's operations, so its bits.
template <class T>
[[gnu::always_inline]] inline SinCosOf<T> sin_cos_series(T x) {
  const T x2 = x * x;
  const T x4 = x2 * x2;
  const T x8 = x4 * x4;
  const T x16 = x8 * x8;
  // sin x = x + x^3 s, s = -1/3! + x^2/5! - ... + x^18/21!; the next term, x^23/23!, is below
  // 1.6e-17 at |x| = 1.75.
  const T s = detail::alternating_series<3>(x2, x4, x8, x16);
  // cos x = (1 - x^2/2) - x^4 c, c = -1/4! + x^2/6! - ... + x^18/22!; the next, x^24/24!, is
  // below 1.2e-18. (x^2/2 is exact, and so is 1 - x^2/2 where it exceeds 1/2.)
  const T c = detail::alternating_series<4>(x2, x4, x8, x16);
  return {x + x * (x2 * s), (1.0 - 0.5 * x2) - x4 * c};
}

[[gnu::always_inline]] inline SinCos sin_cos(double x) {
  if (!(std::abs(x) <= sin_cos_series_range)) return {std::sin(x), std::cos(x)};
  const SinCosOf<double> series = sin_cos_series(x);
  return {series.sin, series.cos};
}

}  // namespace regolith
