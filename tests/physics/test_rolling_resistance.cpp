#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "two_grains.hpp"

namespace regolith::testing {
namespace {

// A 1 cm grain resting on a fixed 10 m grain (locally a flat) under gravity tilted by alpha from
// the line of centres. Static balance: friction F_t = m g sin(alpha) acts at the lever
// l = r - xi/2 and must be balanced by the rolling torque, limited to mu_r R_r m g cos(alpha):
//   the grain stays while tan(alpha) <= mu_r R_r / l, and rolls beyond.
double displacement_after(double alpha_over_critical, double* critical_deg) {
  auto p = elastic_hertz();
  p.normal_damping = 0.2;
  p.friction = 0.8;  // tan(alpha) << mu: never slides
  p.tangential_stiffness = 1e4;
  p.tangential_damping = 0.05;
  p.rolling_stiffness = 1.0;  // [N m/rad] static rotation ~1e-4 rad, period ~9 ms
  p.rolling_friction = 0.1;
  const double r = 0.01;
  const double big = 10.0;
  const double g = 9.81;
  const double m = 3200.0 * 4.0 / 3.0 * pi * r * r * r;
  const double e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  const double r_eff = r * big / (r + big);
  const double kn = 4.0 / 3.0 * e_star * std::sqrt(r_eff);
  const double xi = std::pow(m * g / kn, 2.0 / 3.0);  // rest overlap under the normal load
  const double critical = std::atan(p.rolling_friction * r_eff / (r - 0.5 * xi));
  *critical_deg = critical * 180.0 / pi;
  const double alpha = std::atan(alpha_over_critical * std::tan(critical));
  std::vector<Grain> grains{{{0, 0, big + r}, {}, {}, r}, {{0, 0, 0}, {}, {}, big, 3200.0, true}};
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields;
  // Raised from zero over 0.1 s: the rolling spring has no damping, so a sudden load would
  // overshoot to twice the static torque and slip.
  fields.push_back(
      std::make_unique<RampedGravity>(Vec3{g * std::sin(alpha), 0.0, -g * std::cos(alpha)}, 0.1));
  auto sim = make_simulation(grains, p, 2e-6, std::move(fields));
  const double start = sim->state().position[0].x;
  sim->run(300000);                                     // 0.1 s ramp, then 0.5 s at full tilt
  return std::abs(sim->state().position[0].x - start);  // along the slope
}

TEST(RollingResistance, GrainStaysBelowTheCriticalSlopeAndRollsAbove) {
  double critical_deg = 0.0;
  const double below = displacement_after(0.9, &critical_deg);
  const double above = displacement_after(1.1, &critical_deg);
  EXPECT_NEAR(critical_deg, std::atan(0.1) * 180.0 / pi, 0.05);  // ~5.7 deg
  // Below: the springs stretch (~1 um along the slope), nothing more. Above: the excess torque,
  // 10 % of the limit, rolls the grain away (~9 mm in the 0.5 s).
  EXPECT_LT(below, 2e-5);
  EXPECT_GT(above, 2e-3);
}

}  // namespace
}  // namespace regolith::testing
