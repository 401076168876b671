// The lune's inline sine and cosine against exact values over the range of latitudes, and
// libm's past it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/sin_cos.hpp"

namespace regolith {
namespace {

TEST(SinCos, WithinTwoUlpsOfOneOfTheExactValuesOverTheLatitudes) {
  // 1e6 angles across [-1.75, 1.75] rad and the poles, against long double's sine and cosine
  // (64-bit mantissas: exact to this test's scale).
  double worst_sin = 0.0, worst_cos = 0.0;
  auto check = [&](double x) {
    const SinCos sc = sin_cos(x);
    const long double wide = x;
    worst_sin = std::max(worst_sin, static_cast<double>(std::fabs(sc.sin - std::sin(wide))));
    worst_cos = std::max(worst_cos, static_cast<double>(std::fabs(sc.cos - std::cos(wide))));
  };
  const int n = 1000000;
  for (int k = 0; k <= n; ++k) check(sin_cos_series_range * (2.0 * k / n - 1.0));
  for (const double x : {0.0, -0.0, 0.5 * pi, -0.5 * pi, 1e-300, 1e-8}) check(x);
  // The series' roundings (the largest terms near 1: x^3 and its product with the sum near
  // |x| = 1.75) come to about two ulps of 1 (4.4e-16); the terms left out are below 2e-17.
  // Measured: 4.0e-16 and 2.3e-16 (libm's own: 5.6e-17 for both).
  EXPECT_LE(worst_sin, 5e-16);
  EXPECT_LE(worst_cos, 5e-16);
  RecordProperty("worst_sin", std::to_string(worst_sin));
  RecordProperty("worst_cos", std::to_string(worst_cos));
}

TEST(SinCos, SmallAnglesKeepTheirRelativeAccuracy) {
  // Near zero the sine is x itself to within its own ulp, not to within an ulp of one; the
  // cosine, near 1, within an ulp of 1.
  for (const double x : {1e-300, -1e-12, 3e-5, -0.01}) {
    EXPECT_NEAR(sin_cos(x).sin, std::sin(x), 1.2e-16 * std::abs(x)) << x;
    EXPECT_NEAR(sin_cos(x).cos, std::cos(x), 1.2e-16) << x;
  }
}

TEST(SinCos, OutsideTheSeriesRangeIsLibms) {
  for (const double x : {1.7500001, -2.0, 10.0, -1e6, 3.0 * pi}) {
    EXPECT_EQ(sin_cos(x).sin, std::sin(x)) << x;
    EXPECT_EQ(sin_cos(x).cos, std::cos(x)) << x;
  }
  EXPECT_TRUE(std::isnan(sin_cos(std::nan("")).sin));
}

}  // namespace
}  // namespace regolith
