#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "brute_force_failure.hpp"
#include "core/angles.hpp"
#include "theory/first_failure.hpp"

namespace regolith::theory {
namespace {

struct BruteMinimum {
  double latitude;
  double spin;
};

// Minimum of the brute-force failure spin over a latitude grid, refined by golden-section search
// on the bracket around the best grid point.
BruteMinimum brute_force_first_failure(double bond, double theta) {
  auto spin_at = [&](double lat) { return testing::brute_force_failure_spin(lat, bond, theta); };
  const double step = degrees_to_radians(0.25);
  double best_lat = 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (double lat = 0.0; lat < pi / 2.0; lat += step) {
    const double s = spin_at(lat);
    if (s < best) {
      best = s;
      best_lat = lat;
    }
  }
  double a = std::max(0.0, best_lat - step);
  double b = best_lat + step;
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  while (b - a > 1e-9) {
    const double c = b - r * (b - a);
    const double d = a + r * (b - a);
    if (spin_at(c) < spin_at(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  const double lat = 0.5 * (a + b);
  return {lat, spin_at(lat)};
}

TEST(FirstFailure, MatchesBruteForceMinimumOverLatitude) {
  for (double theta_deg : {15.0, 35.0, 50.0, 75.0}) {
    for (double bond : {0.0, 1e-4, 1e-3, 0.05, 0.2, 0.4, 0.6, 0.8, 0.95, 1.2, 2.0, 10.0}) {
      const double theta = degrees_to_radians(theta_deg);
      const auto expected = brute_force_first_failure(bond, theta);
      const auto actual = first_failure(bond, theta);
      // The minimum is flat (quadratic), so the spin is far sharper than the latitude; the
      // golden-section bracket is 1e-9 rad, the spin error it implies is ~1e-12.
      EXPECT_NEAR(actual.spin, expected.spin, 1e-9) << "B=" << bond << " theta=" << theta_deg;
      EXPECT_NEAR(actual.latitude_lo, expected.latitude, 2e-4)
          << "B=" << bond << " theta=" << theta_deg;
    }
  }
}

TEST(FirstFailure, CohesionlessPaperValues) {
  const double theta = degrees_to_radians(35.0);
  const auto first = first_failure(0.0, theta);
  EXPECT_NEAR(radians_to_degrees(first.latitude_lo), 27.5, 1e-12);
  EXPECT_NEAR(first.spin, std::sqrt(2.0 * std::sin(theta) / (1.0 + std::sin(theta))), 1e-14);
  EXPECT_NEAR(first.spin, 0.8538, 1e-4);
  EXPECT_EQ(first.mode, FailureMode::landslide);
}

TEST(FirstFailure, UnitBondFailsTheWholeBandUpTo45DegreesAtRootTwo) {
  const double theta = degrees_to_radians(35.0);
  const auto first = first_failure(1.0, theta);
  EXPECT_DOUBLE_EQ(first.latitude_lo, 0.0);
  EXPECT_NEAR(radians_to_degrees(first.latitude_hi), 45.0, 1e-12);
  EXPECT_NEAR(first.spin, std::sqrt(2.0), 1e-15);
  EXPECT_EQ(first.mode, FailureMode::fission);
  // The band is real: the brute force finds sqrt(2) across it and more beyond it.
  for (double lat_deg = 0.0; lat_deg <= 45.0; lat_deg += 5.0) {
    EXPECT_NEAR(testing::brute_force_failure_spin(degrees_to_radians(lat_deg), 1.0, theta),
                std::sqrt(2.0), 1e-12);
  }
  EXPECT_GT(testing::brute_force_failure_spin(degrees_to_radians(46.0), 1.0, theta),
            std::sqrt(2.0) + 1e-3);
}

TEST(FirstFailure, AboveUnitBondFailsAtTheEquatorAtRootOnePlusB) {
  for (double bond : {1.01, 2.0, 50.0}) {
    const auto first = first_failure(bond, degrees_to_radians(35.0));
    EXPECT_DOUBLE_EQ(first.latitude_lo, 0.0);
    EXPECT_NEAR(first.spin, std::sqrt(1.0 + bond), 1e-14);
    EXPECT_EQ(first.mode, FailureMode::fission);
  }
}

TEST(FirstFailure, IntermediateBondFailsOnTheComplexLine) {
  const auto first = first_failure(0.8, degrees_to_radians(35.0));
  EXPECT_NEAR(first.latitude_lo, std::atan(0.8), 1e-15);
  EXPECT_NEAR(first.spin, std::sqrt(1.64), 1e-14);
  EXPECT_EQ(first.mode, FailureMode::complex);
}

// theory-notes.md: the paper says the landslide first-failure spin stays below 1 for all
// B < tan(d*); it does so only for B < (1 - sin th) / (2 cos th), ~0.26 at 35 deg, and reaches
// ~1.127 at B = tan(d*).
TEST(FirstFailure, PaperClaimOfSubUnitLandslideSpinHoldsOnlyBelowQuarterBond) {
  const double theta = degrees_to_radians(35.0);
  const double unit_spin_bond = (1.0 - std::sin(theta)) / (2.0 * std::cos(theta));
  EXPECT_NEAR(unit_spin_bond, 0.26, 0.005);
  EXPECT_NEAR(first_failure(unit_spin_bond, theta).spin, 1.0, 1e-14);
  const double edge = std::tan(landslide_minimum_latitude(theta));
  const auto at_edge = first_failure(edge, theta);
  EXPECT_NEAR(at_edge.spin, 1.127, 5e-4);
  EXPECT_GT(at_edge.spin, 1.0);
  EXPECT_EQ(at_edge.mode, FailureMode::complex);
}

TEST(FirstFailure, LandslideLatitudeIsIndependentOfBond) {
  const double theta = degrees_to_radians(35.0);
  EXPECT_DOUBLE_EQ(first_failure(0.0, theta).latitude_lo, first_failure(0.3, theta).latitude_lo);
}

}  // namespace
}  // namespace regolith::theory
