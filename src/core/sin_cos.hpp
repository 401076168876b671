#pragma once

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
// A force of the frame is then off by a part in 1e15 at most. The operations are fixed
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
}  // namespace detail

[[gnu::always_inline]] inline SinCos sin_cos(double x) {
  if (!(std::abs(x) <= sin_cos_series_range)) return {std::sin(x), std::cos(x)};
  using detail::inverse_factorial;
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double x8 = x4 * x4;
  const double x16 = x8 * x8;
  // Estrin's scheme: the pairs, then their pairs, are independent, so the series take five
  // dependent steps each instead of ten (Horner's).
  // sin x = x + x^3 s with s = -1/3! + x^2/5! - ... + x^18/21!; the next term, x^23/23!, is
  // below 1.6e-17 at |x| = 1.75.
  const double s01 = x2 * inverse_factorial(5) - inverse_factorial(3);
  const double s23 = x2 * inverse_factorial(9) - inverse_factorial(7);
  const double s45 = x2 * inverse_factorial(13) - inverse_factorial(11);
  const double s67 = x2 * inverse_factorial(17) - inverse_factorial(15);
  const double s89 = x2 * inverse_factorial(21) - inverse_factorial(19);
  const double s = (s01 + x4 * s23) + x8 * (s45 + x4 * s67) + x16 * s89;
  // cos x = (1 - x^2/2) - x^4 c with c = -1/4! + x^2/6! - ... + x^18/22!; next, x^24/24!, below
  // 1.2e-18. (x^2/2 is exact, and so is 1 - x^2/2 where it exceeds 1/2.)
  const double c01 = x2 * inverse_factorial(6) - inverse_factorial(4);
  const double c23 = x2 * inverse_factorial(10) - inverse_factorial(8);
  const double c45 = x2 * inverse_factorial(14) - inverse_factorial(12);
  const double c67 = x2 * inverse_factorial(18) - inverse_factorial(16);
  const double c89 = x2 * inverse_factorial(22) - inverse_factorial(20);
  const double c = (c01 + x4 * c23) + x8 * (c45 + x4 * c67) + x16 * c89;
  return {x + x * (x2 * s), (1.0 - 0.5 * x2) - x4 * c};
}

}  // namespace regolith
