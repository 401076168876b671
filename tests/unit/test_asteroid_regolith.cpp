#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/constants.hpp"
#include "theory/asteroid_regolith.hpp"
#include "theory/spin_rate.hpp"

namespace regolith::theory {
namespace {

RegolithMaterial cohesionless(double density = 2000.0) {
  return {0.0, density, 0.01, degrees_to_radians(35.0)};
}

TEST(AsteroidRegolith, SlowRotatorKeepsItsWholeSurface) {
  const auto a = assess_asteroid(1000.0, 10.0 * seconds_per_hour, cohesionless());
  EXPECT_TRUE(a.failed.empty());
  EXPECT_DOUBLE_EQ(a.retained_cap_latitude, 0.0);
  EXPECT_FALSE(a.equatorial_ejecta_escape);
  EXPECT_DOUBLE_EQ(a.bond, 0.0);
}

TEST(AsteroidRegolith, CohesionlessAtUnitSpinRetainsCapsAbove55Degrees) {
  const double period = period_from_spin(1.0, 2000.0);
  const auto a = assess_asteroid(1000.0, period, cohesionless());
  EXPECT_NEAR(a.spin, 1.0, 1e-12);
  EXPECT_NEAR(radians_to_degrees(a.retained_cap_latitude), 55.0, 1e-8);
  EXPECT_FALSE(a.equatorial_ejecta_escape);  // equator failed, but x = 1 < 2: ejecta bound
}

TEST(AsteroidRegolith, FastRotatorWithWeakCohesionLosesItsEquatorToEscape) {
  // A 200 m body at 20 min: Omega ~ 7.0 at 2000 kg/m^3. Cohesion 3 mPa, 1 cm grains:
  // B = 3e-3 / (2000 * 0.01 * (4/3) pi G 2000 * 100) ~ 2.7, first failure sqrt(1 + B) ~ 1.9.
  RegolithMaterial material{3e-3, 2000.0, 0.01, degrees_to_radians(35.0)};
  const auto a = assess_asteroid(200.0, 20.0 * 60.0, material);
  EXPECT_NEAR(a.bond,
              3e-3 / (2000.0 * 0.01 * 4.0 / 3.0 * pi * gravitational_constant * 2000.0 * 100.0),
              1e-12);
  EXPECT_NEAR(a.bond, 2.68, 0.01);
  EXPECT_NEAR(a.spin, 7.0, 0.01);
  ASSERT_FALSE(a.failed.empty());
  EXPECT_GT(a.spin, std::sqrt(2.0));
  EXPECT_TRUE(a.equatorial_ejecta_escape);
  EXPECT_GT(a.retained_cap_latitude, 0.0);
  EXPECT_LT(a.retained_cap_latitude, pi / 2.0);
}

TEST(AsteroidRegolith, StrongCohesionHoldsEvenAFastRotator) {
  // Same body, 100 Pa and 1 mm grains: B ~ 9e5, so failure needs Omega ~ 950.
  RegolithMaterial material{100.0, 2000.0, 0.001, degrees_to_radians(35.0)};
  const auto a = assess_asteroid(200.0, 20.0 * 60.0, material);
  EXPECT_TRUE(a.failed.empty());
  EXPECT_GT(a.first_failure.spin, a.spin);
}

}  // namespace
}  // namespace regolith::theory
