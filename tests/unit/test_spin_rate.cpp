#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "theory/spin_rate.hpp"

namespace regolith::theory {
namespace {

TEST(SpinRate, UnitSpinIsTheSurfaceOrbitPeriod) {
  // theory-notes.md: Omega = 1 is a period of sqrt(3 pi / (G rho)), about 1.85 h at 3200 kg/m^3.
  const double period = period_from_spin(1.0, 3200.0);
  EXPECT_NEAR(period, std::sqrt(3.0 * pi / (gravitational_constant * 3200.0)), 1e-9);
  EXPECT_NEAR(period / seconds_per_hour, 1.845, 0.001);
}

TEST(SpinRate, PeriodAndSpinRoundTrip) {
  for (double hours : {0.01, 2.2, 7.8}) {
    const double spin = spin_from_period(hours * seconds_per_hour, 2100.0);
    EXPECT_NEAR(period_from_spin(spin, 2100.0) / seconds_per_hour, hours, 1e-12 * hours);
  }
  // Omega scales as 1 / (P sqrt(rho)).
  EXPECT_NEAR(spin_from_period(3600.0, 800.0) / spin_from_period(3600.0, 3200.0), 2.0, 1e-12);
}

TEST(SpinRate, RejectsNonPositivePeriodAndDensity) {
  EXPECT_THROW(spin_from_period(0.0, 2000.0), InputError);
  EXPECT_THROW(spin_from_period(-5.0, 2000.0), InputError);
  EXPECT_THROW(spin_from_period(3600.0, 0.0), InputError);
  EXPECT_THROW(period_from_spin(0.0, 2000.0), InputError);
}

}  // namespace
}  // namespace regolith::theory
