#include <gtest/gtest.h>

#include <cmath>

#include "contact/cohesion.hpp"
#include "core/constants.hpp"
#include "dynamics/wall.hpp"
#include "scenario/dem_bond_number.hpp"
#include "scenario/lune_geometry.hpp"
#include "scenario/rotating_frame.hpp"
#include "scenario/shell_gravity.hpp"
#include "two_grains.hpp"

namespace regolith::scenario {
namespace {

// The paper's test body: R2 = 1.7 m, a ~12 cm shell, rho1 = 3200 kg/m^3, phi = 0.55.
const ShellBody body{1.58, 1.70, 3200.0, 0.55};

TEST(ShellGravity, FollowsThePapersEquation) {
  const double rho2 = 0.55 * 3200.0;
  for (double r : {1.58, 1.62, 1.70}) {
    const double expected = 4.0 / 3.0 * pi * gravitational_constant *
                            (std::pow(1.58, 3) * (3200.0 - rho2) / (r * r) + r * rho2);
    EXPECT_NEAR(shell_gravity(body, r), expected, 1e-18);
  }
  EXPECT_NEAR(shell_gravity(body, 1.70), 1.3e-6, 0.2e-6);  // "surface gravity ~1e-6 m/s^2"
  // A full-density shell is a uniform sphere: g = (4/3) pi G rho r.
  const ShellBody uniform{1.58, 1.70, 3200.0, 1.0};
  EXPECT_NEAR(shell_gravity(uniform, 1.65), 4.0 / 3.0 * pi * gravitational_constant * 3200.0 * 1.65,
              1e-18);
}

TEST(ShellGravity, PotentialIsTheIntegralOfGravity) {
  for (double r : {1.59, 1.64, 1.69}) {
    const double h = 1e-4;
    const double derivative =
        (shell_potential(body, r + h) - shell_potential(body, r - h)) / (2 * h);
    EXPECT_NEAR(derivative / shell_gravity(body, r), 1.0, 1e-7);  // central difference, O(h^2)
  }
  EXPECT_DOUBLE_EQ(shell_potential(body, body.core_radius), 0.0);
}

TEST(RotatingFrame, ForcesOnOneGrainMatchTheirClosedForms) {
  const double m = 0.02, omega = 1e-3, omega_rate = 2e-6, radius = 1.58;
  const double latitude = pi / 6.0;  // 30 deg north
  const Vec3 x{latitude * radius, 0.0, 0.05};
  const double r = radius + 0.05;
  const double c = std::cos(latitude), s = std::sin(latitude);
  const Vec3 north{1e-3, 0.0, 0.0};
  const auto f = frame_forces(m, x, north, omega, omega_rate, radius);
  // The paper: radial m r w^2 cos^2, tangential -m r w^2 cos sin (toward the equator).
  EXPECT_NEAR(f.centrifugal.z, m * r * omega * omega * c * c, 1e-20);
  EXPECT_NEAR(f.centrifugal.x, -m * r * omega * omega * c * s, 1e-20);
  EXPECT_DOUBLE_EQ(f.centrifugal.y, 0.0);
  // Moving north in the northern hemisphere, Coriolis pushes east (-y), by 2 m w v sin(delta).
  EXPECT_NEAR(f.coriolis.y, -2.0 * m * omega * 1e-3 * s, 1e-22);
  EXPECT_NEAR(f.coriolis.z, 0.0, 1e-22);
  // Moving east (-y) it pushes up and toward the equator: -2 m Omega x v.
  const auto g = frame_forces(m, x, {0.0, -1e-3, 0.0}, omega, 0.0, radius);
  EXPECT_NEAR(g.coriolis.z, 2.0 * m * omega * 1e-3 * c, 1e-22);
  EXPECT_NEAR(g.coriolis.x, -2.0 * m * omega * 1e-3 * s, 1e-22);
  // Spinning up, the grain lags westward (+y): m r dw/dt cos(delta).
  EXPECT_NEAR(f.euler.y, m * r * omega_rate * c, 1e-20);
}

std::unique_ptr<sim::Simulation> grain_at_30_degrees(RotatingFrameOptions options, double omega,
                                                     Vec3 velocity, bool with_floor) {
  const double radius = body.core_radius;
  const double grain = 0.0125;
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields;
  if (with_floor) fields.push_back(std::make_unique<ShellGravityField>(body));
  fields.push_back(std::make_unique<RotatingFrameField>(options, SpinSchedule::constant(omega)));
  std::vector<std::unique_ptr<dynamics::Wall>> walls;
  if (with_floor)
    walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  return testing::make_simulation({{{pi / 6.0 * radius, 0.0, grain}, velocity, {}, grain}},
                                  testing::elastic_hertz(), 1e-3, std::move(fields),
                                  std::move(walls));
}

TEST(RotatingFrame, FreeGrainOnTheFrictionlessFloorAcceleratesTowardTheEquator) {
  const double omega = 0.5 * std::sqrt(shell_gravity(body, 1.6) / 1.6);  // half the orbit rate
  RotatingFrameOptions options{body.core_radius, true, false, false};
  auto sim = grain_at_30_degrees(options, omega, {}, true);
  sim->run(2000);  // 2 s: the grain slides ~0.2 um
  const double r = body.core_radius + 0.0125;
  const double expected =
      -r * omega * omega * std::cos(pi / 6.0) * std::sin(pi / 6.0) * sim->time();
  EXPECT_NEAR(sim->state().velocity[0].x / expected, 1.0, 0.01);
  EXPECT_GT(sim->last_tally().wall_contacts, 0u);  // it stayed on the floor
}

TEST(RotatingFrame, CoriolisDeflectsAMovingGrainAsTheRotatingVelocityPredicts) {
  // Coriolis alone (no gravity, no floor): the velocity turns about the local spin axis
  // a = (cos, 0, sin) at rate -2 omega; integrate that rotation analytically.
  const double omega = 0.05, v0 = 1e-3, t = 10.0;
  RotatingFrameOptions options{body.core_radius, false, true, false};
  auto sim = grain_at_30_degrees(options, omega, {v0, 0.0, 0.0}, false);
  const Vec3 start = sim->state().position[0];
  sim->run(10000);
  const Vec3 a{std::cos(pi / 6.0), 0.0, std::sin(pi / 6.0)};
  const Vec3 v{v0, 0.0, 0.0};
  const Vec3 parallel = dot(v, a) * a;
  const Vec3 perpendicular = v - parallel;
  const double w = -2.0 * omega;
  const Vec3 expected = start + parallel * t + perpendicular * (std::sin(w * t) / w) +
                        cross(a, perpendicular) * ((1.0 - std::cos(w * t)) / w);
  const Vec3 moved = sim->state().position[0] - start;
  const Vec3 predicted = expected - start;
  // The latitude changes by v t / R ~ 0.6 % along the way, which the constant-axis solution
  // ignores: 2 % of the displacement.
  EXPECT_LT(norm(moved - predicted), 0.02 * norm(predicted));
  EXPECT_LT(moved.y, -0.2 * norm(moved));  // deflected east, clearly
}

TEST(LuneGeometry, WallsAreRCosLatitudeDLambdaApartAndMeetAtThePoles) {
  const LuneGeometry lune{body.core_radius, 0.1};
  const auto plus = lune_side_wall(lune, +1);
  const auto minus = lune_side_wall(lune, -1);
  for (double lat_deg : {-80.0, -30.0, 0.0, 45.0, 85.0}) {
    for (double z : {0.0, 0.06, 0.12}) {
      const double x = lat_deg * pi / 180.0 * lune.radius;
      const double w = lune.width(x, z);
      EXPECT_NEAR(w, (lune.radius + z) * std::cos(lat_deg * pi / 180.0) * 0.1, 1e-15);
      Vec3 n;
      // On each wall the distance vanishes; just inside it is positive, outside negative.
      EXPECT_NEAR(plus->signed_distance({x, 0.5 * w, z}, n), 0.0, 1e-15);
      EXPECT_NEAR(minus->signed_distance({x, -0.5 * w, z}, n), 0.0, 1e-15);
      EXPECT_GT(plus->signed_distance({x, 0.5 * w - 1e-4, z}, n), 0.0);
      EXPECT_LT(n.y, 0.0);  // the + wall pushes toward -y
      EXPECT_LT(minus->signed_distance({x, -0.5 * w - 1e-4, z}, n), 0.0);
      EXPECT_GT(n.y, 0.0);
    }
  }
  EXPECT_NEAR(lune.width(0.5 * lune.pole_to_pole_length(), 0.05), 0.0, 1e-15);
  EXPECT_NEAR(lune.pole_to_pole_length(), pi * 1.58, 1e-15);
}

TEST(DemBondNumber, IsTheMeanGrainsCohesivePullOverItsWeight) {
  const double r = 0.0125, rho = 3200.0, g = 1.2e-6, sigma = 2.0;
  const double f_c = contact::cohesive_force(r, r, sigma);
  const double weight = rho * 4.0 / 3.0 * pi * r * r * r * g;
  EXPECT_NEAR(dem_bond_number(sigma, r, rho, g), f_c / weight, 1e-9 * f_c / weight);
  EXPECT_NEAR(tensile_strength_for_bond(dem_bond_number(sigma, r, rho, g), r, rho, g), sigma,
              1e-12);
}

}  // namespace
}  // namespace regolith::scenario
