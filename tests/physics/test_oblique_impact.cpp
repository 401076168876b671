#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "two_grains.hpp"

namespace regolith::testing {
namespace {

// A 1 cm grain hits a fixed 10 m grain (nearly a flat: the contact normal turns by ~5e-5 rad
// during the impact) with a tangential speed large enough that it slides throughout. Rigid-body
// impulse theory with Coulomb friction then gives, for restitution e and friction mu:
//   dv_t = -mu (1 + e) v_n,   dw = (5 / (2 r)) mu (1 + e) v_n,
// the spin about n x t (here +y: sliding friction makes the grain roll forward).
TEST(ObliqueImpact, GrossSlidingMatchesCoulombImpulse) {
  auto p = elastic_hertz();
  p.friction = 0.3;
  p.tangential_stiffness = 2e4;  // [N/m] stiff: the initial stick phase is short
  const double r = 0.01;
  const double big = 10.0;
  const double v_n = 0.01;
  const double v_t = 0.08;  // > 3.5 mu (1 + e) v_n = 0.021: slides to the end
  std::vector<Grain> grains{
      {{0, 0, big + r + 1e-7}, {v_t, 0, -v_n}, {}, r},
      {{0, 0, 0}, {}, {}, big, 3200.0, true},
  };
  const double m = 3200.0 * 4.0 / 3.0 * pi * r * r * r;
  const double e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  const double r_eff = r * big / (r + big);
  const double t_c = 2.87 * std::pow(m * m / (r_eff * e_star * e_star * v_n), 0.2);
  auto sim = make_simulation(grains, p, t_c / 3000.0);
  bool touched = false;
  for (int step = 0; step < 1000000; ++step) {
    sim->step();
    const bool in_contact = sim->last_tally().contacts > 0;
    touched |= in_contact;
    if (touched && !in_contact) break;
  }
  ASSERT_TRUE(touched);
  const auto& s = sim->state();
  const double e = s.velocity[0].z / v_n;  // undamped: e = 1 up to the step's error
  EXPECT_NEAR(e, 1.0, 1e-3);
  const double impulse = p.friction * (1.0 + e) * v_n;
  EXPECT_NEAR((s.velocity[0].x - v_t) / -impulse, 1.0, 0.02);
  EXPECT_NEAR(s.angular_velocity[0].y / (2.5 * impulse / r), 1.0, 0.02);
  EXPECT_NEAR(s.angular_velocity[0].x, 0.0, 1e-9);
}

// Newton's third law and the balance of moments: for any pair the forces are opposite and the
// torques plus the moments of the forces about the origin cancel, to round-off.
TEST(ObliqueImpact, PairForcesAndTorquesBalance) {
  auto p = elastic_hertz();
  p.friction = 0.5;
  p.tangential_stiffness = 1e4;
  p.tangential_damping = 0.01;
  p.rolling_stiffness = 1e-3;
  p.rolling_friction = 0.1;
  p.normal_damping = 0.2;
  p.tensile_strength = 50.0;
  std::vector<Grain> grains{
      {{0.001, 0.002, 0.0}, {0.03, -0.01, 0.02}, {3.0, -1.0, 2.0}, 0.011},
      {{0.015, 0.012, 0.009}, {-0.02, 0.01, 0.0}, {-1.0, 4.0, 0.5}, 0.009, 2500.0},
  };
  auto sim = make_simulation(grains, p, 1e-6);
  for (int k = 0; k < 500; ++k) {
    sim->step();
    const auto& s = sim->state();
    ASSERT_GT(sim->last_tally().contacts, 0u) << "the grains must stay in contact for this test";
    const Vec3 f = s.force[0] + s.force[1];
    const Vec3 moment = s.torque[0] + s.torque[1] + cross(s.position[0], s.force[0]) +
                        cross(s.position[1], s.force[1]);
    const double scale = norm(s.force[0]);
    EXPECT_LT(norm(f), 1e-14 * scale);
    EXPECT_LT(norm(moment), 1e-12 * scale * 0.02);
  }
}

// A grain bouncing on a fixed one, elastically, with a tangential speed: its contact starts and
// ends again and again within one build of the neighbour list. Each time it ends, the pair's
// history must be cleared (what its springs held booked as lost), whatever happened to the
// list entry before (the force loop skips a pair apart by a flag it keeps per entry, and must
// keep it through a second contact).
TEST(ObliqueImpact, EveryEndedContactClearsItsHistory) {
  auto p = elastic_hertz();
  p.friction = 0.5;
  p.tangential_stiffness = 2e4;
  p.rolling_stiffness = 1e-3;
  p.rolling_friction = 0.1;
  const double r = 0.01;
  const double big = 10.0;
  std::vector<Grain> grains{
      {{0, 0, big + r + 1e-6}, {0.02, 0.01, -0.05}, {0, 0, 3.0}, r},
      {{0, 0, 0}, {}, {}, big, 3200.0, true},
  };
  auto sim = make_simulation(grains, p, 2e-6, earth_gravity());
  sim->step();
  const std::size_t builds = sim->neighbors().builds();
  ASSERT_EQ(sim->neighbors().entries(), 1u);
  int separations = 0;
  bool in_contact = false;
  bool history_grew = false;
  for (int step = 0; step < 200000 && separations < 5; ++step) {
    sim->step();
    const bool touching = sim->last_tally().contacts > 0;
    const contact::ContactHistory& h = sim->neighbors().history(0);
    if (touching) history_grew |= norm2(h.tangential) > 0.0 && norm2(h.rolling) > 0.0;
    if (in_contact && !touching) {
      ++separations;
      EXPECT_EQ(h, contact::ContactHistory{}) << "after separation " << separations;
    }
    in_contact = touching;
  }
  EXPECT_EQ(separations, 5);
  EXPECT_TRUE(history_grew) << "the springs must have held something for the check to mean much";
  EXPECT_EQ(sim->neighbors().builds(), builds) << "the contacts must all fall within one build";
}

}  // namespace
}  // namespace regolith::testing
