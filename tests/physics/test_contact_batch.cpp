#include <gtest/gtest.h>

#include <cstring>

#include "contact/batch_gather.hpp"
#include "contact/contact_batch.hpp"
#include "core/random.hpp"

// The batched contact law (contact/contact_batch.hpp) runs several pairs per vector instruction,
// in a clone for the widest instruction set this processor has. Each pair must come out exactly
// as the scalar law computes it alone, in this file's baseline build: same forces, torques,
// histories and energy tallies, bit for bit, in sticking and sliding contacts alike.

namespace regolith::testing {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

Vec3 random_vector(RandomStream& random, double scale) {
  return {random.uniform(-scale, scale), random.uniform(-scale, scale),
          random.uniform(-scale, scale)};
}

// Pairs of 1-1.5 cm grains overlapping by up to 1 % of a radius, moving at up to 5 cm/s and
// spinning at up to 5 rad/s, with springs stretched from nothing to well past their limits,
// so that some pairs stick and some slide or roll at the limit. With `apart` > 0, a JKR batch:
// pairs up to that fraction of r_i + r_j apart (some in tension, some past rupture), two in
// three of them in contact at the last step (a contact radius in their history).
contact::ContactBatch random_batch(std::uint64_t seed, double given_stiffness, double apart = 0.0) {
  RandomStream random(seed);
  contact::ContactBatch b;
  b.given_stiffness = given_stiffness;
  b.keeps_contact_radius = apart > 0.0;
  const double e_star = given_stiffness > 0.0 ? 0.0 : 5.3e6;
  for (int c = 0; c < contact::ContactBatch::capacity - 3; ++c) {  // a partial last vector
    const double r_i = random.uniform(0.01, 0.015);
    const double r_j = random.uniform(0.01, 0.015);
    const Vec3 direction = random.direction();
    const double distance = (r_i + r_j) * (1.0 - random.uniform(-apart, 0.01));
    const Vec3 offset = distance * direction;
    contact::ContactHistory h;
    const double stretch = random.uniform() < 0.2 ? 0.0 : random.uniform(0.0, 1e-4);
    h.tangential = random_vector(random, stretch);
    h.rolling = random_vector(random, 100.0 * stretch);
    h.normal_damping_power = random.uniform(-1e-3, 1e-3);
    h.tangential_damping_power = random.uniform(0.0, 1e-3);
    const double inv_m_j = c % 7 == 0 ? 0.0 : 1.0 / random.uniform(0.01, 0.05);  // some fixed
    b.add(static_cast<std::size_t>(c), 0, 1, offset, norm2(offset), r_i, r_j,
          1.0 / random.uniform(0.01, 0.05), inv_m_j, e_star, random_vector(random, 0.05),
          random_vector(random, 5.0), random_vector(random, 5.0), random_vector(random, 0.05),
          random_vector(random, 5.0), random_vector(random, 5.0), h);
    b.contact_radius[c] = apart > 0.0 && c % 3 != 0 ? random.uniform(1e-4, 1e-3) : 0.0;
  }
  return b;
}

template <class Law, contact::CohesionKernel Cohesion = contact::CohesionKernel::pull>
void expect_batch_matches_scalar_law(const contact::ContactParameters& p, double damping,
                                     double given_stiffness, double apart = 0.0) {
  const Law law{&p, damping};
  const double dt = 5e-5;
  contact::ContactBatch batch = random_batch(17, given_stiffness, apart);
  const contact::ContactBatch before = batch;
  contact::evaluate_batch(law, batch, dt);
  int sliding = 0, rolling_slip = 0, engaged = 0, formed_or_broken = 0;
  double hysteresis = 0.0;  // summed in pair order, as the batch sums it
  for (int c = 0; c < batch.size; ++c) {
    contact::ContactHistory h = before.history(c);
    contact::ContactTally t;
    double contact_radius = before.contact_radius[c];
    const contact::PairForces f =
        law.template evaluate<Cohesion>(before.kinematics(c), h, contact_radius, dt, t);
    const contact::ContactHistory after = batch.history(c);
    EXPECT_TRUE(same_bits(batch.force(c), f.force_on_i)) << c;
    EXPECT_TRUE(same_bits(batch.torque_i(c), f.torque_on_i)) << c;
    EXPECT_TRUE(same_bits(batch.torque_j(c), f.torque_on_j)) << c;
    EXPECT_TRUE(same_bits(after.tangential, h.tangential)) << c;
    EXPECT_TRUE(same_bits(after.rolling, h.rolling)) << c;
    EXPECT_TRUE(same_bits(after.normal_damping_power, h.normal_damping_power)) << c;
    EXPECT_TRUE(same_bits(after.tangential_damping_power, h.tangential_damping_power)) << c;
    EXPECT_TRUE(same_bits(batch.hertz_energy[c], t.hertz_energy)) << c;
    EXPECT_TRUE(same_bits(batch.cohesion_energy[c], t.cohesion_energy)) << c;
    EXPECT_TRUE(same_bits(batch.tangential_energy[c], t.tangential_energy)) << c;
    EXPECT_TRUE(same_bits(batch.rolling_energy[c], t.rolling_energy)) << c;
    EXPECT_TRUE(same_bits(batch.normal_damping[c], t.normal_damping)) << c;
    EXPECT_TRUE(same_bits(batch.tangential_damping[c], t.tangential_damping)) << c;
    EXPECT_TRUE(same_bits(batch.sliding[c], t.sliding)) << c;
    EXPECT_TRUE(same_bits(batch.rolling_slip[c], t.rolling_slip)) << c;
    EXPECT_TRUE(same_bits(batch.overlap_ratio[c], t.max_overlap_ratio)) << c;
    if (Cohesion == contact::CohesionKernel::jkr) {
      EXPECT_TRUE(same_bits(batch.contact_radius[c], contact_radius)) << c;
    }
    hysteresis += t.adhesion_hysteresis;
    sliding += t.sliding != 0.0;
    rolling_slip += t.rolling_slip != 0.0;
    engaged += t.contacts != 0;
    formed_or_broken += t.adhesion_hysteresis != 0.0;
  }
  EXPECT_TRUE(same_bits(batch.adhesion_hysteresis, hysteresis));
  if constexpr (Cohesion == contact::CohesionKernel::jkr) {
    // Pairs apart, in tension, formed and broken at this step were all among them.
    EXPECT_GT(engaged, 5);
    EXPECT_LT(engaged, batch.size - 5);
    EXPECT_GT(formed_or_broken, 5);
    contact::ContactTally summed;
    contact::add_tallies(batch, summed);
    EXPECT_EQ(summed.contacts, static_cast<std::size_t>(engaged));
    return;  // (the springs of the pairs apart are not exercised: fewer slide)
  }
  // Both sides of every select were exercised.
  EXPECT_GT(sliding, 5);
  EXPECT_LT(sliding, batch.size - 5);
  EXPECT_GT(rolling_slip, 5);
  EXPECT_LT(rolling_slip, batch.size - 5);
}

contact::ContactParameters frictional(double tensile_strength) {
  contact::ContactParameters p;
  p.normal_damping = 0.5;
  p.tangential_stiffness = 5e3;
  p.tangential_damping = 0.1;
  p.friction = 0.5;
  p.rolling_stiffness = 0.5;
  p.rolling_friction = 0.1;
  p.tensile_strength = tensile_strength;
  return p;
}

using contact::ConstantRestitution;
using contact::ContactLaw;
using contact::LimitForce;
using contact::LinearDashpot;

TEST(ContactBatch, LinearDashpotTotalLimitMatchesTheScalarLawBitForBit) {
  expect_batch_matches_scalar_law<ContactLaw<LinearDashpot, LimitForce::total, true>>(
      frictional(0.0), 0.5, 0.0);
}

TEST(ContactBatch, CohesiveHertzLimitMatchesTheScalarLawBitForBit) {
  expect_batch_matches_scalar_law<ContactLaw<LinearDashpot, LimitForce::hertz, false>>(
      frictional(50.0), 0.5, 0.0);
}

TEST(ContactBatch, ConstantRestitutionWithGivenStiffnessMatchesTheScalarLawBitForBit) {
  auto p = frictional(10.0);
  p.slip_lever = contact::SlipLever::radius;
  expect_batch_matches_scalar_law<ContactLaw<ConstantRestitution, LimitForce::total, false>>(p, 1.2,
                                                                                             2e6);
}

// JKR adhesion's loop: pairs up to 0.2 % of their range apart, past the rupture distance of
// most (delta_c ~ 1.5e-5 m at gamma = 1 J/m^2, R* ~ 6 mm, against 5e-5 m).
TEST(ContactBatch, JkrAdhesionMatchesTheScalarLawBitForBit) {
  auto p = frictional(0.0);
  p.surface_energy = 1.0;
  p.adhesion = contact::Adhesion::jkr;
  expect_batch_matches_scalar_law<ContactLaw<LinearDashpot, LimitForce::total, false>,
                                  contact::CohesionKernel::jkr>(p, 0.5, 0.0, 0.002);
  p.jkr_rupture = contact::JkrRupture::pull_off;
  expect_batch_matches_scalar_law<ContactLaw<ConstantRestitution, LimitForce::hertz, true>,
                                  contact::CohesionKernel::jkr>(p, 1.2, 2e6, 0.002);
}

}  // namespace
}  // namespace regolith::testing
