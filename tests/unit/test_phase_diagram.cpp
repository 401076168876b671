#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "theory/failure_criteria.hpp"
#include "theory/phase_diagram.hpp"

namespace regolith::theory {
namespace {

// Ratio of a grain's surface speed to the circular speed, squared, at the fission spin of its
// latitude: x = (Omega_F cos d)^2. The grain escapes where x >= 2.
double speed_ratio_squared_at_fission(double latitude, double bond) {
  const double spin = fission_spin(latitude, bond);
  return std::pow(spin * std::cos(latitude), 2);
}

TEST(PhaseDiagram, ComplexLineIsAtanOfBond) {
  EXPECT_NEAR(complex_line_latitude(1.0), pi / 4.0, 1e-15);
  EXPECT_DOUBLE_EQ(complex_line_latitude(0.0), 0.0);
}

TEST(PhaseDiagram, EscapeLineIsWhereFissionEjectaReachEscapeSpeed) {
  for (double lat_deg : {0.0, 10.0, 30.0, 50.0, 70.0}) {
    const double latitude = degrees_to_radians(lat_deg);
    const double bond = escape_line_bond(latitude);
    EXPECT_NEAR(speed_ratio_squared_at_fission(latitude, bond), 2.0, 1e-12) << lat_deg;
    EXPECT_LT(speed_ratio_squared_at_fission(latitude, bond * 0.99), 2.0);
  }
}

// theory-notes.md: the paper's text gives atan(sqrt((B - 1) / 2)); its own inequality
// B >= sqrt(1 + 4 tan^2 d) gives atan(sqrt(B^2 - 1) / 2). At B = 3: 54.7 deg, not 45 deg.
TEST(PhaseDiagram, EscapeLatitudeFollowsTheInequalityNotThePapersText) {
  const auto at_three = escape_latitude(3.0);
  ASSERT_TRUE(at_three.has_value());
  EXPECT_NEAR(radians_to_degrees(*at_three), 54.7356103, 1e-6);
  EXPECT_GT(std::abs(radians_to_degrees(*at_three) - 45.0), 9.0);
  EXPECT_NEAR(speed_ratio_squared_at_fission(*at_three, 3.0), 2.0, 1e-12);
  // The two readings agree only at B = 1 (the equator).
  EXPECT_NEAR(*escape_latitude(1.0), 0.0, 1e-15);
  for (double bond : {1.5, 2.0, 5.0, 20.0}) {
    EXPECT_NEAR(escape_line_bond(*escape_latitude(bond)), bond, 1e-12 * bond);
  }
}

TEST(PhaseDiagram, NoEscapeBelowUnitBond) {
  EXPECT_FALSE(escape_latitude(0.0).has_value());
  EXPECT_FALSE(escape_latitude(0.999).has_value());
  // Even at the equator, where ejecta are fastest, x = 1 + B < 2.
  EXPECT_LT(speed_ratio_squared_at_fission(0.0, 0.999), 2.0);
}

}  // namespace
}  // namespace regolith::theory
