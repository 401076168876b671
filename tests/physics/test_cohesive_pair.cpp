#include <gtest/gtest.h>

#include <cmath>

#include "contact/cohesion.hpp"
#include "contact/hertz.hpp"
#include "core/constants.hpp"
#include "two_grains.hpp"

namespace regolith::testing {
namespace {

constexpr double radius = 0.01;
constexpr double tensile_strength = 1000.0;  // [Pa]

contact::ContactParameters cohesive() {
  auto p = elastic_hertz();
  p.tensile_strength = tensile_strength;
  // About critical damping of the cohesive rest contact (2 sqrt(k m) ~ 18.5 kg/s, with the
  // tangent stiffness (3/2) k_n sqrt(xi0) ~ 6.4e3 N/m): the pull is taken up without overshoot.
  p.normal_damping = 18.0;
  return p;
}

double pair_stiffness() {
  const auto p = cohesive();
  const double e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  return contact::hertz_stiffness(e_star, 0.5 * radius);
}

// A free grain touching a fixed one, pulled away by a force raised to `pull` [N] over 0.1 s
// (eleven periods of the contact): the dashpot cannot pull (no attraction), so only a slow load
// is held without overshoot.
std::unique_ptr<sim::Simulation> pulled_pair(double pull, double start_overlap) {
  return pulled_apart(cohesive(), pull, start_overlap);
}

TEST(CohesivePair, SettlesAtTheRestOverlap) {
  const double f_c = contact::cohesive_force(radius, radius, tensile_strength);
  EXPECT_NEAR(f_c, pi * radius * radius * tensile_strength, 1e-15);
  const double rest = std::pow(f_c / pair_stiffness(), 2.0 / 3.0);
  auto sim = pulled_pair(0.0, 1e-9);
  sim->run(300000);
  const double xi = 2.0 * radius - sim->state().position[0].z;
  EXPECT_NEAR(xi / rest, 1.0, 1e-4);
  EXPECT_LT(norm(sim->state().velocity[0]), 1e-9);
}

TEST(CohesivePair, HoldsJustBelowTheCohesiveForceAndSeparatesJustAbove) {
  const double f_c = contact::cohesive_force(radius, radius, tensile_strength);
  const double rest = std::pow(f_c / pair_stiffness(), 2.0 / 3.0);
  auto holding = pulled_pair(0.98 * f_c, rest);
  holding->run(300000);
  const double xi = 2.0 * radius - holding->state().position[0].z;
  // Equilibrium under the pull: k_n xi^(3/2) = f_c - pull.
  EXPECT_NEAR(xi / std::pow(0.02 * f_c / pair_stiffness(), 2.0 / 3.0), 1.0, 1e-3);
  auto breaking = pulled_pair(1.02 * f_c, rest);
  breaking->run(200000);
  EXPECT_GT(breaking->state().position[0].z - 2.0 * radius, 1e-4);  // gone, and accelerating
  EXPECT_EQ(breaking->last_tally().contacts, 0u);
}

// DMT adhesion (cohesion.hpp): a pull of 4 pi gamma R* while the grains overlap, the
// Derjaguin-Muller-Toporov pull-off force. Unequal radii, so that it differs from the paper's
// pi r^2 sigma law: a 1 cm grain on a fixed 5 mm one, R* = 3.33 mm.
constexpr double small_radius = 0.005;
constexpr double surface_energy = 7.5;  // [J/m^2]: f_c = 0.314 N, as the pair above

contact::ContactParameters adhesive() {
  auto p = cohesive();
  p.tensile_strength = 0.0;
  p.surface_energy = surface_energy;
  return p;
}

std::unique_ptr<sim::Simulation> pulled_dmt_pair(double pull, double start_overlap) {
  return pulled_apart(adhesive(), pull, start_overlap, radius, small_radius);
}

TEST(CohesivePair, DmtHoldsJustBelowItsPullOffForceAndSeparatesJustAbove) {
  const double r_eff = radius * small_radius / (radius + small_radius);
  const double f_po = contact::dmt_force(r_eff, surface_energy);
  EXPECT_NEAR(f_po, 4.0 * pi * surface_energy * r_eff, 1e-15);
  const auto p = adhesive();
  const double k = contact::hertz_stiffness(
      p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio)), r_eff);
  const double rest = std::pow(f_po / k, 2.0 / 3.0);
  // At rest, unloaded: k xi^(3/2) = f_po. The bounds are those of the paper's pair above (the
  // same damping, about critical, and run length): 0.3 s is some 30 contact periods, after which
  // the residual oscillation is far below them.
  auto resting = pulled_dmt_pair(0.0, 1e-9);
  const double e0 = resting->energy().total();
  resting->run(300000);
  EXPECT_NEAR((radius + small_radius - resting->state().position[0].z) / rest, 1.0, 1e-4);
  auto holding = pulled_dmt_pair(0.98 * f_po, rest);
  holding->run(300000);
  const double xi = radius + small_radius - holding->state().position[0].z;
  EXPECT_NEAR(xi / std::pow(0.02 * f_po / k, 2.0 / 3.0), 1.0, 1e-3);
  auto breaking = pulled_dmt_pair(1.02 * f_po, rest);
  breaking->run(200000);
  EXPECT_GT(breaking->state().position[0].z - radius - small_radius, 1e-4);
  EXPECT_EQ(breaking->last_tally().contacts, 0u);
  // The ledger books the pull's potential -f_c xi: the resting pair's total is its start's, to
  // the integrator's error, against the energy the pull released, f_po times the rest overlap.
  EXPECT_LT(std::abs(resting->energy().total() - e0), 1e-3 * f_po * rest);
}

// Both cohesions at once pull with their sum; either one at zero adds exactly nothing, so the
// paper's law keeps its bits (the regression tier holds it to them).
TEST(CohesivePair, ThePullIsTheSumOfBothCohesionsAndAZeroOneAddsNothing) {
  const double r_eff = radius * small_radius / (radius + small_radius);
  const double paper = contact::cohesive_force(radius, small_radius, tensile_strength);
  EXPECT_EQ(contact::cohesive_pull(radius, small_radius, r_eff, tensile_strength, 0.0), paper);
  EXPECT_EQ(contact::cohesive_pull(radius, small_radius, r_eff, 0.0, surface_energy),
            contact::dmt_force(r_eff, surface_energy));
  EXPECT_DOUBLE_EQ(
      contact::cohesive_pull(radius, small_radius, r_eff, tensile_strength, surface_energy),
      paper + contact::dmt_force(r_eff, surface_energy));
}

}  // namespace
}  // namespace regolith::testing
