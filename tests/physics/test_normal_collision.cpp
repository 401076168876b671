#include <gtest/gtest.h>

#include <cmath>

#include "contact/hertz.hpp"
#include "contact/normal_damping.hpp"
#include "core/constants.hpp"
#include "two_grains.hpp"

namespace regolith::testing {
namespace {

struct CollisionResult {
  double duration;     // [s]
  double max_overlap;  // [m]
  double restitution;
};

// Two equal grains approach head-on along x at relative speed v; the run lasts until they have
// separated. Contact duration is counted in steps with an overlap.
CollisionResult head_on(const contact::ContactParameters& p, double v, double dt_fraction,
                        double radius = 0.01) {
  const double gap = 1e-6;
  std::vector<Grain> grains{{{-radius - gap, 0, 0}, {0.5 * v, 0, 0}, {}, radius},
                            {{radius + gap, 0, 0}, {-0.5 * v, 0, 0}, {}, radius}};
  const double m = 3200.0 * 4.0 / 3.0 * pi * std::pow(radius, 3);
  const double m_eff = 0.5 * m;
  const double r_eff = 0.5 * radius;
  const double e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  const double t_hertz = 2.87 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
  const double dt = t_hertz * dt_fraction;
  auto sim = make_simulation(grains, p, dt);
  double overlap_max = 0.0;
  std::size_t contact_steps = 0;
  bool touched = false;
  for (int step = 0; step < 100000000; ++step) {
    sim->step();
    const auto& s = sim->state();
    const double xi = 2.0 * radius - norm(s.position[1] - s.position[0]);
    if (xi > 0.0) {
      touched = true;
      ++contact_steps;
      overlap_max = std::max(overlap_max, xi);
    } else if (touched) {
      break;
    }
  }
  const auto& s = sim->state();
  const double v_after = s.velocity[1].x - s.velocity[0].x;
  return {static_cast<double>(contact_steps) * dt, overlap_max, v_after / v};
}

TEST(NormalCollision, UndampedHertzMatchesContactTimeOverlapAndRestitution) {
  const auto p = elastic_hertz();
  const double radius = 0.01;
  const double v = 0.1;
  const double m = 3200.0 * 4.0 / 3.0 * pi * std::pow(radius, 3);
  const double m_eff = 0.5 * m;
  const double r_eff = 0.5 * radius;
  const double e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  const auto result = head_on(p, v, 1.0 / 4000.0, radius);
  // Hertz (Johnson 1985): t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5), xi_max from energy.
  const double t_c = 2.87 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
  const double xi_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  EXPECT_NEAR(result.duration / t_c, 1.0, 0.005);  // the 0.5 %; 2.87 is itself rounded
  EXPECT_NEAR(result.max_overlap / xi_max, 1.0, 0.005);
  EXPECT_NEAR(result.restitution, 1.0, 1e-6);
}

// Independent reference: m* xi'' = -k_n xi^(3/2) - gamma xi' (clamped at zero force, as the
// engine's default), integrated by RK4 with 2e5 steps per contact.
double reference_restitution(double kn, double gamma, double m_eff, double v) {
  const double t_scale = std::pow(m_eff * m_eff / (kn * kn * v), 0.2);
  const double dt = t_scale * 2e-5;
  auto accel = [&](double x, double u) {
    if (x <= 0.0) return 0.0;
    return -std::max(0.0, kn * x * std::sqrt(x) + gamma * u) / m_eff;
  };
  double x = 0.0;
  double u = v;
  while (true) {
    const double k1x = u, k1u = accel(x, u);
    const double k2x = u + 0.5 * dt * k1u, k2u = accel(x + 0.5 * dt * k1x, u + 0.5 * dt * k1u);
    const double k3x = u + 0.5 * dt * k2u, k3u = accel(x + 0.5 * dt * k2x, u + 0.5 * dt * k2u);
    const double k4x = u + dt * k3u, k4u = accel(x + dt * k3x, u + dt * k3u);
    x += dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    u += dt / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (x <= 0.0) return -u / v;
  }
}

TEST(NormalCollision, LinearDashpotRestitutionMatchesIndependentIntegration) {
  auto p = elastic_hertz();
  p.normal_damping = 0.5;  // [kg/s]
  const double radius = 0.01;
  const double m = 3200.0 * 4.0 / 3.0 * pi * std::pow(radius, 3);
  const double e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  const double kn = contact::hertz_stiffness(e_star, 0.5 * radius);
  for (double v : {0.01, 0.1, 1.0}) {
    const double expected = reference_restitution(kn, p.normal_damping, 0.5 * m, v);
    const auto result = head_on(p, v, 1.0 / 2000.0, radius);
    EXPECT_NEAR(result.restitution, expected, 1e-3) << "v = " << v;
    EXPECT_LT(result.restitution, 0.999);  // the dashpot did dissipate
  }
}

TEST(NormalCollision, ConstantRestitutionHoldsOverThreeDecadesOfImpactSpeed) {
  auto p = elastic_hertz();
  p.damping = contact::NormalDamping::constant_restitution;
  for (double target : {0.3, 0.5, 0.9}) {
    p.restitution = target;
    for (double v : {1e-4, 1e-3, 1e-2, 1e-1}) {
      const auto result = head_on(p, v, 1.0 / 1000.0);
      EXPECT_NEAR(result.restitution / target, 1.0, 0.01) << "e = " << target << " v = " << v;
    }
  }
}

TEST(NormalCollision, RestitutionCalibrationInvertsTheNonDimensionalContact) {
  for (double e : {0.1, 0.5, 0.95}) {
    const double alpha = contact::restitution_damping_alpha(e, true);
    EXPECT_NEAR(contact::restitution_of_alpha(alpha, true), e, 1e-6);
  }
  EXPECT_DOUBLE_EQ(contact::restitution_damping_alpha(1.0, true), 0.0);
}

}  // namespace
}  // namespace regolith::testing

namespace regolith::testing {
namespace {

// Two grains of different materials: the contact uses the mixed modulus
// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2, so the contact time follows it.
TEST(NormalCollision, MixedMaterialsCollideWithTheMixedModulus) {
  const double r = 0.01, v = 0.1;
  sim::SimulationSetup setup;
  setup.grains.add_grain(0, {-r - 1e-7, 0, 0}, {0.5 * v, 0, 0}, {}, r, 3200.0, false, 0);
  setup.grains.add_grain(1, {r + 1e-7, 0, 0}, {-0.5 * v, 0, 0}, {}, r, 3200.0, false, 1);
  setup.materials = {{1e7, 0.25}, {1e8, 0.3}};
  const double e_star = 1.0 / ((1 - 0.25 * 0.25) / 1e7 + (1 - 0.3 * 0.3) / 1e8);
  const double m_eff = 0.5 * 3200.0 * 4.0 / 3.0 * pi * r * r * r;
  const double t_c = 2.87 * std::pow(m_eff * m_eff / (0.5 * r * e_star * e_star * v), 0.2);
  setup.options.time_step = t_c / 4000.0;
  sim::Simulation sim(std::move(setup));
  std::size_t contact_steps = 0;
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    const bool now = sim.last_tally().contacts > 0;
    contact_steps += now;
    touched |= now;
    if (touched && !now) break;
  }
  EXPECT_NEAR(static_cast<double>(contact_steps) * sim.time_step() / t_c, 1.0, 0.005);
}

}  // namespace
}  // namespace regolith::testing
