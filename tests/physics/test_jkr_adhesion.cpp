#include <gtest/gtest.h>

#include <cmath>

#include "contact/hertz.hpp"
#include "contact/jkr_adhesion.hpp"
#include "core/constants.hpp"
#include "two_grains.hpp"

// JKR adhesion (contact/jkr_adhesion.hpp) against its closed forms (Johnson, Contact Mechanics,
// 1985, sec. 5.5): the contact radius of an overlap, the pull-off force 3 pi gamma R*, the
// force at touching (8/9 of it), the zero-load radius, the rupture point, the stored energy as
// the force's work; then grains held by it: at rest, just below and just above the pull-off
// force, and a collision whose rebound loses exactly the energy of forming and breaking.

namespace regolith::testing {
namespace {

constexpr double radius = 0.01;         // [m], a free grain on a fixed one of the same size
constexpr double r_eff = 0.5 * radius;  // [m]
constexpr double surface_energy = 1.0;  // [J/m^2]

double e_star() {
  const auto p = elastic_hertz();
  return p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
}
double jkr_c() { return contact::jkr_length(surface_energy, e_star()); }
double force_at(double a) {
  return contact::jkr_hertz_force(a, r_eff, e_star()) - contact::jkr_pull(a, e_star(), jkr_c());
}
double energy_at(double a) {
  return contact::jkr_hertz_energy(a, r_eff, e_star()) +
         contact::jkr_adhesion_energy(a, r_eff, e_star(), jkr_c());
}
double contact_radius(double overlap) {
  return contact::jkr_contact_radius(overlap, r_eff, jkr_c());
}

TEST(JkrAdhesion, TheContactRadiusGivesBackItsOverlap) {
  const double delta_c = contact::jkr_separation(r_eff, jkr_c());
  for (double xi : {-delta_c, -0.9 * delta_c, -0.3 * delta_c, 0.0, 1e-3 * delta_c, delta_c,
                    30.0 * delta_c, 1e3 * delta_c}) {
    const double a = contact_radius(xi);
    // A root of the quartic to rounding: its terms are a^2 / R* and 2 c sqrt(a), of size delta_c.
    EXPECT_NEAR(contact::jkr_overlap(a, r_eff, jkr_c()), xi, 1e-12 * std::max(delta_c, xi))
        << "xi = " << xi;
    // The stable branch: past the radius of the turning point, a_c. At -delta_c itself the
    // discriminant vanishes and a moves with the square root of its rounding (seen: 7e-8 of a_c
    // below), hence 1e-6.
    EXPECT_GE(a, 0.999999 * std::cbrt(std::pow(0.5 * jkr_c() * r_eff, 2.0)));
  }
  // As the surface energy vanishes JKR becomes Hertz, a^2 = R* xi: the relative correction to
  // a is about c sqrt(a) / xi, 2e-7 for 1e-12 of this surface energy at xi = 1e-4 m (and the
  // solution stays a root to rounding that far).
  const double xi = 1e-4;
  const double faint = contact::jkr_length(1e-12 * surface_energy, e_star());
  EXPECT_NEAR(contact::jkr_contact_radius(xi, r_eff, faint) / std::sqrt(r_eff * xi), 1.0, 1e-6);
}

TEST(JkrAdhesion, PullsOffAtThreePiGammaRAndBreaksAtItsTurningPoint) {
  const double f_po = contact::jkr_pull_off_force(r_eff, surface_energy);
  EXPECT_DOUBLE_EQ(f_po, 3.0 * pi * surface_energy * r_eff);
  // The strongest tension over the contact's range, found by sweeping it.
  const double delta_c = contact::jkr_separation(r_eff, jkr_c());
  double strongest = 0.0;
  for (int k = 0; k <= 40000; ++k) {
    const double xi = -delta_c + 2.0 * delta_c * k / 40000.0;
    strongest = std::min(strongest, force_at(contact_radius(xi)));
  }
  // The force is flat at its minimum: a grid of 5e-5 delta_c finds it to about 1e-9.
  EXPECT_NEAR(strongest / -f_po, 1.0, 1e-6);
  // At touching (xi = 0) the contact already pulls with 8/9 of it.
  EXPECT_NEAR(force_at(contact_radius(0.0)) / -f_po, 8.0 / 9.0, 1e-12);
  // Zero load at a0^3 = 9 pi gamma R*^2 / E*.
  const double a0 = contact::jkr_rest_contact_radius(r_eff, jkr_c());
  EXPECT_NEAR(std::pow(a0, 3.0), 9.0 * pi * surface_energy * r_eff * r_eff / e_star(),
              1e-12 * std::pow(a0, 3.0));
  EXPECT_NEAR(force_at(a0), 0.0, 1e-12 * f_po);
  // Rupture where d(xi)/da = 0: a_c^(3/2) = c R* / 2, delta_c = (3/4) (pi^2 w^2 R* / E*^2)^(1/3)
  // with w = 2 gamma.
  const double a_c = std::pow(0.5 * jkr_c() * r_eff, 2.0 / 3.0);
  EXPECT_NEAR(contact::jkr_overlap(a_c, r_eff, jkr_c()), -delta_c, 1e-12 * delta_c);
  const double w = 2.0 * surface_energy;
  EXPECT_NEAR(delta_c, 0.75 * std::cbrt(pi * pi * w * w * r_eff / (e_star() * e_star())),
              1e-12 * delta_c);
}

TEST(JkrAdhesion, TheStoredEnergyIsTheWorkOfTheForce) {
  // U(xi2) - U(xi1) = integral of f d(xi), by Simpson's rule over the contact's range.
  const double delta_c = contact::jkr_separation(r_eff, jkr_c());
  const double lo = -delta_c, hi = 5.0 * delta_c;
  const int n = 20000;
  const double h = (hi - lo) / n;
  double work = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    work += weight * force_at(contact_radius(lo + k * h));
  }
  work *= h / 3.0;
  const double stored = energy_at(contact_radius(hi)) - energy_at(contact_radius(lo));
  // The force has a square-root cusp at -delta_c (a is stationary there): Simpson converges
  // slower there, to about 1e-5 of the work at this grid.
  EXPECT_NEAR(stored / work, 1.0, 1e-4);
  // U from a = 0: Hertz's (2/5) k_n xi^(5/2) where the adhesion is negligible.
  const double kn = contact::hertz_stiffness(e_star(), r_eff);
  const double a = 1e-3;
  EXPECT_NEAR(contact::jkr_hertz_energy(a, r_eff, e_star()),
              contact::hertz_energy(a * a / r_eff, kn),
              1e-12 * contact::hertz_energy(a * a / r_eff, kn));
}

contact::ContactParameters jkr(double damping) {
  auto p = elastic_hertz();
  p.surface_energy = surface_energy;
  p.adhesion = contact::Adhesion::jkr;
  p.normal_damping = damping;
  p.no_attraction = false;
  return p;
}

// A free grain touching a fixed one, pulled away by a force raised to `pull` [N] over 0.1 s;
// about critically damped, as the paper's cohesive pair (test_cohesive_pair.cpp).
std::unique_ptr<sim::Simulation> pulled_pair(double pull, double start_overlap) {
  return pulled_apart(jkr(10.0), pull, start_overlap);
}

// The overlap where the contact holds `load` [N] of tension on its stable branch (a beyond the
// pull-off radius), by bisection on a.
double overlap_holding(double load) {
  double lo = std::pow(1.5 * jkr_c() * r_eff, 2.0 / 3.0);  // pull-off radius
  double hi = 1e-2;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (force_at(mid) + load > 0.0 ? hi : lo) = mid;
  }
  return contact::jkr_overlap(0.5 * (lo + hi), r_eff, jkr_c());
}

TEST(JkrAdhesion, RestsAtTheZeroLoadOverlapHoldsBelowThePullOffForceAndBreaksAbove) {
  const double f_po = contact::jkr_pull_off_force(r_eff, surface_energy);
  const double delta_c = contact::jkr_separation(r_eff, jkr_c());
  const double rest =
      contact::jkr_overlap(contact::jkr_rest_contact_radius(r_eff, jkr_c()), r_eff, jkr_c());
  // 0.3 s is some 110 decay times of the dashpot (2 m / eta = 2.7 ms) at rest: what is left of
  // the start's offset is far below these bounds.
  auto resting = pulled_pair(0.0, 1e-9);
  resting->run(300000);
  EXPECT_NEAR(2.0 * radius - resting->state().position[0].z, rest, 1e-4 * delta_c);
  EXPECT_LT(norm(resting->state().velocity[0]), 1e-9);
  // Held in tension, at an overlap below zero: the contact holds past touching.
  auto holding = pulled_pair(0.98 * f_po, rest);
  holding->run(300000);
  const double xi = 2.0 * radius - holding->state().position[0].z;
  EXPECT_LT(xi, 0.0);
  // Near the pull-off force the contact is soft (of order 700 N/m, from the force's curvature
  // there) and overdamped: 0.2 s after the ramp is some 13 of its time constants eta / k, which
  // leave a few 1e-6 of a lag of at most delta_c.
  EXPECT_NEAR(xi, overlap_holding(0.98 * f_po), 1e-3 * delta_c);
  EXPECT_EQ(holding->last_tally().contacts, 1u);
  auto breaking = pulled_pair(1.02 * f_po, rest);
  breaking->run(200000);
  EXPECT_GT(breaking->state().position[0].z - 2.0 * radius, 1e-4);  // gone, and accelerating
  EXPECT_EQ(breaking->last_tally().contacts, 0u);
}

// A contact held in tension lives on through the neighbour list's rebuilds (every re-ordering,
// each 1000 steps, forces one) and through a snapshot: the restored run goes on as the
// uninterrupted one, to the bit, still in contact.
TEST(JkrAdhesion, AContactInTensionSurvivesRebuildsAndASnapshot) {
  const double f_po = contact::jkr_pull_off_force(r_eff, surface_energy);
  const double rest =
      contact::jkr_overlap(contact::jkr_rest_contact_radius(r_eff, jkr_c()), r_eff, jkr_c());
  auto held = pulled_pair(0.95 * f_po, rest);
  held->run(150000);
  ASSERT_LT(2.0 * radius - held->state().position[0].z, 0.0);  // in tension
  const sim::Snapshot snapshot = held->snapshot();
  auto restored = pulled_pair(0.95 * f_po, rest);
  restored->restore(snapshot);
  held->run(5000);
  restored->run(5000);
  EXPECT_EQ(restored->state().position[0], held->state().position[0]);
  EXPECT_EQ(restored->state().velocity[0], held->state().velocity[0]);
  EXPECT_EQ(restored->last_tally().contacts, 1u);
  EXPECT_EQ(restored->energy().total(), held->energy().total());
}

// Without damping the force is conservative while the contact holds, and only its forming (the
// stored energy falls from 0 to U(xi = 0) = -(6/5) E* c^2 a_s^2, a_s^(3/2) = 2 c R*) and its
// breaking (from U(-delta_c) = (4/5) E* c^2 a_c^2 to 0) lose energy: a grain that comes in with
// more than their sum W rebounds with the rest, one with less stays caught.
TEST(JkrAdhesion, ACollisionLosesTheEnergyOfFormingAndBreakingTheContact) {
  const double e = e_star(), c = jkr_c();
  const double a_s = std::pow(2.0 * c * r_eff, 2.0 / 3.0);
  const double a_c = std::pow(0.5 * c * r_eff, 2.0 / 3.0);
  const double loss = 1.2 * e * c * c * a_s * a_s + 0.8 * e * c * c * a_c * a_c;
  EXPECT_NEAR(-energy_at(contact_radius(0.0)), 1.2 * e * c * c * a_s * a_s, 1e-9 * loss);
  const double m = 3200.0 * 4.0 / 3.0 * pi * std::pow(radius, 3);
  const double capture_speed = std::sqrt(2.0 * loss / m);
  auto collide = [&](double speed) {
    std::vector<Grain> grains{{{0, 0, 2.0 * radius + 1e-6}, {0, 0, -speed}, {}, radius},
                              {{0, 0, 0}, {}, {}, radius, 3200.0, true}};
    return make_simulation(grains, jkr(0.0), 1e-7);
  };
  // Fast enough: out at the speed the loss leaves. The steps form the contact up to v dt past
  // touching and break it up to as far past rupture, each off by the force there times that:
  // a few 1e-4 of the loss at dt = 1e-7 s.
  const double speed = 1.5 * capture_speed;
  auto fast = collide(speed);
  const double e0 = fast->energy().total();
  fast->run(200000);  // the contact lasts some 10 ms
  ASSERT_EQ(fast->last_tally().contacts, 0u);
  const double v_out = fast->state().velocity[0].z;
  EXPECT_GT(v_out, 0.0);
  EXPECT_NEAR(0.5 * m * v_out * v_out, 0.5 * m * speed * speed - loss, 2e-3 * loss);
  // The ledger books both losses: its total holds, and the adhesion's entry is W.
  const sim::EnergyLedger ledger = fast->energy();
  EXPECT_NEAR(ledger.dissipated_adhesion, loss, 2e-3 * loss);
  EXPECT_NEAR(ledger.total(), e0, 2e-3 * loss);
  // Too slow: caught, and still in contact.
  auto slow = collide(0.7 * capture_speed);
  slow->run(200000);
  EXPECT_EQ(slow->last_tally().contacts, 1u);
  EXPECT_NEAR(slow->energy().dissipated_adhesion, 1.2 * e * c * c * a_s * a_s, 2e-3 * loss);
}

TEST(JkrAdhesion, RefusesASkinShorterThanItsReach) {
  std::vector<Grain> grains{{{0, 0, 2.0 * radius}, {}, {}, radius},
                            {{0, 0, 0}, {}, {}, radius, 3200.0, true}};
  auto setup = make_setup(grains, jkr(0.0), 1e-7);
  setup.options.skin = 1e-6;  // the rupture distance is 1.4e-5 m
  try {
    sim::Simulation sim(std::move(setup));
    FAIL() << "a skin below the JKR reach was taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("run.skin"), std::string::npos) << error.what();
  }
}

TEST(JkrAdhesion, ParametersThatMakeNoModelAreRefused) {
  auto p = jkr(0.0);
  p.surface_energy = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = jkr(0.0);
  p.tensile_strength = 10.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_NO_THROW(jkr(0.0).validate());
}

}  // namespace
}  // namespace regolith::testing
