#include <gtest/gtest.h>

#include <cmath>

#include "brute_force_failure.hpp"
#include "core/angles.hpp"
#include "theory/failed_region.hpp"
#include "theory/first_failure.hpp"

namespace regolith::theory {
namespace {

const LatitudeInterval* interval_containing(const std::vector<LatitudeInterval>& region,
                                            double latitude) {
  for (const auto& interval : region) {
    if (latitude >= interval.lo && latitude <= interval.hi) return &interval;
  }
  return nullptr;
}

TEST(FailedRegion, MatchesBruteForceMembershipAndModeOnALatitudeGrid) {
  const double theta = degrees_to_radians(35.0);
  // Grid points this close to an edge are skipped: the edges are found to 1e-13 rad and the
  // brute force to 1e-14 in spin, so membership there is decided by rounding.
  const double edge_margin = 1e-7;
  int checked = 0;
  for (double bond : {0.0, 0.1, 0.4, 0.8, 1.0, 1.5, 4.0}) {
    const double first = first_failure(bond, theta).spin;
    for (double factor : {0.99, 1.0001, 1.05, 1.2, 1.6, 3.0}) {
      const double spin = first * factor;
      const auto region = failed_region(spin, bond, theta);
      for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 0.5) {
        const double latitude = degrees_to_radians(lat_deg);
        bool near_edge = false;
        for (const auto& i : region) {
          near_edge |=
              std::abs(latitude - i.lo) < edge_margin || std::abs(latitude - i.hi) < edge_margin;
        }
        if (near_edge) continue;
        const bool expected = testing::brute_force_failure_spin(latitude, bond, theta) <= spin;
        const auto* found = interval_containing(region, latitude);
        ASSERT_EQ(found != nullptr, expected)
            << "B=" << bond << " spin=" << spin << " lat=" << lat_deg;
        if (found && std::abs(std::tan(std::abs(latitude)) - bond) > 1e-9) {
          const bool landslide = testing::fails_by_landslide(latitude, bond, theta);
          EXPECT_EQ(found->mode, landslide ? FailureMode::landslide : FailureMode::fission)
              << "B=" << bond << " spin=" << spin << " lat=" << lat_deg;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(FailedRegion, CohesionlessAtUnitSpinReachesTheEquatorAndNinetyMinusTheta) {
  // The paper: at Omega = 1 the failure zone reaches the equator and latitude pi/2 - theta.
  const double theta = degrees_to_radians(35.0);
  const auto region = failed_region(1.0, 0.0, theta);
  ASSERT_EQ(region.size(), 1u);
  EXPECT_EQ(region[0].mode, FailureMode::landslide);
  EXPECT_NEAR(radians_to_degrees(region[0].hi), 55.0, 1e-9);
  EXPECT_NEAR(radians_to_degrees(region[0].lo), -55.0, 1e-9);
  EXPECT_NEAR(retained_cap_latitude(1.0, 0.0, theta), degrees_to_radians(55.0), 1e-11);
}

TEST(FailedRegion, EmptyBelowFirstFailureAndGrowsWithSpin) {
  const double theta = degrees_to_radians(35.0);
  const double bond = 0.2;
  const double first = first_failure(bond, theta).spin;
  EXPECT_TRUE(failed_region(first * 0.999, bond, theta).empty());
  EXPECT_DOUBLE_EQ(retained_cap_latitude(first * 0.999, bond, theta), 0.0);
  double previous_hi = 0.0;
  for (double factor = 1.001; factor < 3.0; factor += 0.1) {
    const auto region = failed_region(first * factor, bond, theta);
    ASSERT_FALSE(region.empty());
    EXPECT_GE(region.back().hi, previous_hi);
    EXPECT_LT(region.back().hi, pi / 2.0);  // the pole is never reached at a finite spin
    previous_hi = region.back().hi;
  }
}

TEST(FailedRegion, SmallBondMigratesFromMidLatitudesIntoFissionAtTheEquator) {
  // 0 < B < tan(d*): landslide bands first; at sqrt(1 + B^2) fission starts at atan(B); past
  // sqrt(1 + B) the equator has failed too, in one fission band across it.
  const double theta = degrees_to_radians(35.0);
  const double bond = 0.2;
  const auto early = failed_region(first_failure(bond, theta).spin * 1.01, bond, theta);
  ASSERT_EQ(early.size(), 2u);
  EXPECT_EQ(early[0].mode, FailureMode::landslide);
  EXPECT_EQ(early[1].mode, FailureMode::landslide);
  EXPECT_GT(early[1].lo, std::atan(bond));

  const auto late = failed_region(std::sqrt(1.0 + bond) * 1.001, bond, theta);
  ASSERT_EQ(late.size(), 3u);
  EXPECT_EQ(late[0].mode, FailureMode::landslide);
  EXPECT_EQ(late[1].mode, FailureMode::fission);
  EXPECT_EQ(late[2].mode, FailureMode::landslide);
  EXPECT_DOUBLE_EQ(late[1].lo, -late[1].hi);
  EXPECT_NEAR(late[1].hi, std::atan(bond), 1e-15);
}

TEST(FailedRegion, RejectsNegativeSpin) {
  EXPECT_THROW(failed_region(-1.0, 0.0, 0.6), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::theory
