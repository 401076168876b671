#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "theory/bond_number.hpp"

namespace regolith::theory {
namespace {

TEST(BondNumber, PaperScalingElevenHundredOverDR) {
  // sigma_c = 3 Pa, rho = 3200 kg/m^3, g ~ 4 G rho R: B ~ 1100 / (d R). The paper quotes two
  // significant figures, so anything in [1050, 1150] is its number.
  const double b_d_r = bond_number(3.0, 3200.0, 1.0, 1.0, GravityModel::paper_approximation);
  EXPECT_NEAR(b_d_r, 1100.0, 50.0);
  EXPECT_NEAR(b_d_r, 3.0 / (4.0 * gravitational_constant * 3200.0 * 3200.0), 1e-9);
  // B scales as 1 / (d R).
  EXPECT_NEAR(bond_number(3.0, 3200.0, 1e-3, 500.0, GravityModel::paper_approximation),
              b_d_r / (1e-3 * 500.0), 1e-9 * b_d_r);
  // The paper's boulder size at unit Bond number, d = 1100 / R.
  EXPECT_NEAR(grain_size_at_unit_bond(3.0, 3200.0, 1e4, GravityModel::paper_approximation),
              b_d_r / 1e4, 1e-12);
}

TEST(BondNumber, ExactGravityDiffersFromThePapersRoundingByThreeOverPi) {
  const double exact = bond_number(3.0, 3200.0, 0.01, 1700.0);
  const double rounded = bond_number(3.0, 3200.0, 0.01, 1700.0, GravityModel::paper_approximation);
  EXPECT_NEAR(exact / rounded, 3.0 / pi, 1e-14);
  EXPECT_NEAR(surface_gravity(3200.0, 1.7), 4.0 / 3.0 * pi * gravitational_constant * 3200.0 * 1.7,
              1e-20);
}

TEST(BondNumber, AggregateTensileStrengthUsesSquareRootOfThree) {
  // The paper's footnote: sqrt(3), not the cube root its source printed.
  const double aggregate = aggregate_tensile_strength(100.0, 0.55);
  EXPECT_NEAR(aggregate, 100.0 * 0.55 * std::cos(pi / 4.0) / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(aggregate, 22.4537, 1e-4);
  EXPECT_GT(std::abs(aggregate - 100.0 * 0.55 * std::cos(pi / 4.0) / std::cbrt(3.0)), 4.0);
}

TEST(BondNumber, ChainFromContactStrengthUsesCohesionNotAggregateStrength) {
  // theory-notes.md: B = sigma_c dA / (m g) with sigma_c = sigma_yy^a tan(theta); the paper's
  // eq. (bond) writes sigma_yy^a and would be off by tan(theta) (0.70 at 35 deg).
  const double theta = degrees_to_radians(35.0);
  const double aggregate = aggregate_tensile_strength(50.0, 0.55);
  const double cohesion = cohesion_from_tensile_strength(aggregate, theta);
  EXPECT_NEAR(cohesion, aggregate * std::tan(theta), 1e-12);
  const double bond = bond_number(cohesion, 3200.0, 0.025, 1.7);
  const double g = surface_gravity(3200.0, 1.7);
  EXPECT_NEAR(bond, aggregate * std::tan(theta) * 0.025 * 0.025 / (3200.0 * std::pow(0.025, 3) * g),
              1e-9 * bond);
  EXPECT_NEAR(bond / bond_number(aggregate, 3200.0, 0.025, 1.7), std::tan(theta), 1e-12);
}

TEST(BondNumber, UnitBondGrainSizeGivesUnitBond) {
  const double d = grain_size_at_unit_bond(25.0, 2000.0, 300.0);
  EXPECT_NEAR(bond_number(25.0, 2000.0, d, 300.0), 1.0, 1e-12);
}

TEST(BondNumber, RejectsImpossibleMaterial) {
  EXPECT_THROW(bond_number(-1.0, 3200.0, 0.01, 100.0), InputError);
  EXPECT_THROW(bond_number(1.0, 0.0, 0.01, 100.0), InputError);
  EXPECT_THROW(bond_number(1.0, 3200.0, -0.01, 100.0), InputError);
  EXPECT_THROW(bond_number(1.0, 3200.0, 0.01, 0.0), InputError);
  EXPECT_THROW(aggregate_tensile_strength(1.0, 1.2), InputError);
  EXPECT_THROW(grain_size_at_unit_bond(0.0, 3200.0, 100.0), InputError);
}

}  // namespace
}  // namespace regolith::theory
