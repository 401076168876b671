#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "brute_force_failure.hpp"
#include "core/angles.hpp"
#include "core/input_error.hpp"
#include "theory/failure_criteria.hpp"

namespace regolith::theory {
namespace {

const std::vector<double> bonds = {0.0, 1e-4, 1e-3, 0.01, 0.1, 0.26, 0.5, 0.9, 1.0, 1.5, 3.0, 10.0};
const std::vector<double> friction_angles_deg = {5.0, 20.0, 35.0, 45.0, 60.0, 85.0};

// The brute force bisects to 1e-14 relative; 1e-10 leaves room for the rounding of the closed
// forms' trigonometry while still catching any wrong term (those move results by >1e-3).
constexpr double spin_tolerance = 1e-10;

TEST(FailureSpin, ClosedFormsMatchBruteForceOfTheInequalities) {
  int checked = 0;
  for (double bond : bonds) {
    for (double theta_deg : friction_angles_deg) {
      for (double lat_deg = -89.0; lat_deg <= 89.0; lat_deg += 2.5) {
        const double theta = degrees_to_radians(theta_deg);
        const double latitude = degrees_to_radians(lat_deg);
        const double expected = testing::brute_force_failure_spin(latitude, bond, theta);
        const auto actual = failure_spin(latitude, bond, theta);
        ASSERT_NEAR(actual.spin, expected, spin_tolerance * expected)
            << "B=" << bond << " theta=" << theta_deg << " lat=" << lat_deg;
        if (actual.mode != FailureMode::complex) {
          const bool landslide = testing::fails_by_landslide(latitude, bond, theta);
          EXPECT_EQ(actual.mode, landslide ? FailureMode::landslide : FailureMode::fission)
              << "B=" << bond << " theta=" << theta_deg << " lat=" << lat_deg;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(FailureSpin, ResultIsIndependentOfTheBodysDimensionalScale) {
  const testing::BruteForceBody tiny{1.7, 2e-9, 1e-6};
  const double theta = degrees_to_radians(35.0);
  for (double lat_deg : {5.0, 27.5, 60.0}) {
    const double latitude = degrees_to_radians(lat_deg);
    EXPECT_NEAR(testing::brute_force_failure_spin(latitude, 0.3, theta, tiny),
                failure_spin(latitude, 0.3, theta).spin, 1e-10);
  }
}

TEST(FailureSpin, LibraryCriteriaAgreeWithDimensionalInequalities) {
  const double theta = degrees_to_radians(35.0);
  for (double bond : bonds) {
    for (double lat_deg = 0.0; lat_deg < 90.0; lat_deg += 7.0) {
      for (double spin = 0.05; spin < 4.0; spin += 0.0731) {
        const double latitude = degrees_to_radians(lat_deg);
        const testing::BruteForceBody body;
        const double omega = spin * std::sqrt(body.mu / std::pow(body.radius, 3));
        EXPECT_EQ(surface_fails(spin, latitude, bond, theta),
                  testing::fails_dimensional(omega, latitude, bond, theta))
            << "B=" << bond << " lat=" << lat_deg << " spin=" << spin;
      }
    }
  }
}

TEST(FailureSpin, BranchesMeetAtTheTransitionSpinOnTheComplexLine) {
  const double theta = degrees_to_radians(35.0);
  for (double lat_deg : {10.0, 27.5, 40.0, 60.0, 80.0}) {
    const double latitude = degrees_to_radians(lat_deg);
    const double bond = std::tan(latitude);
    EXPECT_NEAR(landslide_spin(latitude, bond, theta), transition_spin(latitude), 1e-12);
    EXPECT_NEAR(fission_spin(latitude, bond), transition_spin(latitude), 1e-12);
    EXPECT_EQ(failure_spin(latitude, bond, theta).mode, FailureMode::complex);
  }
}

TEST(FailureSpin, PaperValues) {
  const double theta = degrees_to_radians(35.0);
  // B > 1 at the equator: Omega = sqrt(1 + B).
  EXPECT_NEAR(failure_spin(0.0, 2.0, theta).spin, std::sqrt(3.0), 1e-14);
  EXPECT_EQ(failure_spin(0.0, 2.0, theta).mode, FailureMode::fission);
  // B = 1: sqrt(2) at every latitude up to 45 deg.
  for (double lat_deg = 0.0; lat_deg <= 45.0; lat_deg += 5.0) {
    EXPECT_NEAR(failure_spin(degrees_to_radians(lat_deg), 1.0, theta).spin, std::sqrt(2.0), 1e-14);
  }
  // B = 0 at the equator: effective weight and friction vanish together at Omega = 1.
  EXPECT_NEAR(failure_spin(0.0, 0.0, theta).spin, 1.0, 1e-14);
}

TEST(FailureSpin, PolesNeverFailAndHemispheresAreMirrors) {
  const double theta = degrees_to_radians(35.0);
  const auto pole = failure_spin(pi / 2.0, 5.0, theta);
  EXPECT_TRUE(std::isinf(pole.spin));
  EXPECT_EQ(pole.mode, FailureMode::none);
  for (double lat_deg : {3.0, 30.0, 70.0}) {
    const double north = failure_spin(degrees_to_radians(lat_deg), 0.4, theta).spin;
    const double south = failure_spin(degrees_to_radians(-lat_deg), 0.4, theta).spin;
    EXPECT_DOUBLE_EQ(north, south);
  }
}

TEST(FailureSpin, RejectsInputsOutsideTheirRange) {
  EXPECT_THROW(failure_spin(0.1, -0.5, 0.6), InputError);
  EXPECT_THROW(failure_spin(0.1, 0.5, 0.0), InputError);
  EXPECT_THROW(failure_spin(0.1, 0.5, pi / 2.0), InputError);
  EXPECT_THROW(failure_spin(2.0, 0.5, 0.6), InputError);
  try {
    failure_spin(0.1, 0.5, 2.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("friction_angle = 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace regolith::theory
