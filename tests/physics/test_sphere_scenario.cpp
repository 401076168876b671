#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/constants.hpp"
#include "scenario/rotating_frame.hpp"
#include "scenario/shell_gravity.hpp"
#include "sphere/body_spin.hpp"
#include "sphere/radial_shell_gravity.hpp"
#include "sphere/sphere_wall.hpp"
#include "state/particle_state.hpp"
#include "two_grains.hpp"

namespace regolith::testing {
namespace {

// The full sphere's fields in Cartesian coordinates, against the thin-layer theory's
// accelerations and against the lune's mapped-frame fields where those are exact (on the core's
// surface), and the ledger with them.

const scenario::ShellBody body{0.15, 0.19, 3200.0, 0.55};

// A free grain on the surface r at latitude delta, spin omega about z: the theory's effective
// acceleration is radial -g(r) + omega^2 r cos^2(delta) (outward) and tangential
// omega^2 r cos(delta) sin(delta) toward the equator (the paper's landslide driver).
TEST(SphereScenario, AFreeGrainFeelsTheTheorysAccelerationAtEveryLatitude) {
  const sphere::RadialShellGravity gravity(body, {});
  const double g = scenario::shell_gravity(body, body.core_radius);
  const double omega = 1.3 * std::sqrt(g / body.core_radius);
  const sphere::BodySpinField spin({}, scenario::SpinSchedule::constant(omega), false);
  for (const double r : {body.core_radius, body.core_radius + 0.02}) {
    for (const double degrees : {-80.0, -45.0, -27.5, 0.0, 10.0, 30.0, 60.0, 89.0}) {
      const double d = degrees * pi / 180.0;
      const Vec3 up{std::cos(d), 0.0, std::sin(d)};
      const Vec3 north{-std::sin(d), 0.0, std::cos(d)};
      for (const double longitude : {0.0, 2.0}) {  // about the axis: the same, turned
        const auto turn = [&](const Vec3& v) {
          return Vec3{v.x * std::cos(longitude) - v.y * std::sin(longitude),
                      v.x * std::sin(longitude) + v.y * std::cos(longitude), v.z};
        };
        const Vec3 x = r * turn(up);
        const Vec3 a = gravity.acceleration(x) + spin.forces(1.0, x, {}, 0.0).centrifugal;
        const double scale = scenario::shell_gravity(body, r);
        // Rounding of a few operations on numbers of order g: 1e-14 of g.
        EXPECT_NEAR(dot(a, turn(up)), -scale + omega * omega * r * std::cos(d) * std::cos(d),
                    1e-14 * scale)
            << degrees << " deg, r " << r;
        EXPECT_NEAR(dot(a, turn(north)), -omega * omega * r * std::cos(d) * std::sin(d),
                    1e-14 * scale)
            << degrees << " deg, r " << r;
        EXPECT_NEAR(dot(a, turn(Vec3{0.0, 1.0, 0.0})), 0.0, 1e-14 * scale);
      }
    }
  }
}

// On the core's surface the lune's mapped frame is exact: its fields give the same force on a
// grain at x = R delta, z = 0 as the sphere's at the same latitude, in the local (north, across,
// up) axes. Above it the lune keeps the tangential term of r = R (its documented remainder), and
// the sphere's is the exact (R + h) one.
TEST(SphereScenario, OnTheCoreSurfaceTheLunesMappedFieldsAgree) {
  const double R = body.core_radius;
  const double omega = 2e-3;
  const sphere::RadialShellGravity gravity(body, {});
  const sphere::BodySpinField spin({}, scenario::SpinSchedule::constant(omega), false);
  const scenario::ShellGravityField lune_gravity(body);
  scenario::RotatingFrameOptions o;
  o.reference_radius = R;
  o.coriolis = false;
  o.euler = false;
  const scenario::RotatingFrameField lune_spin(o, scenario::SpinSchedule::constant(omega));
  for (const double degrees : {-60.0, -20.0, 0.0, 35.0, 70.0}) {
    const double d = degrees * pi / 180.0;
    state::ParticleState s;
    s.add_grain(0, {R * d, 0.0, 0.0}, {}, {}, 0.01, 3200.0, false);
    std::vector<Vec3> f(1);
    lune_gravity.add_forces(s, 0.0, {0, 1}, f);
    lune_spin.add_forces(s, 0.0, {0, 1}, f);
    const Vec3 x = R * Vec3{std::cos(d), 0.0, std::sin(d)};
    const Vec3 a = gravity.acceleration(x) + spin.forces(1.0, x, {}, 0.0).centrifugal;
    const Vec3 local{dot(a, {-std::sin(d), 0.0, std::cos(d)}), 0.0,
                     dot(a, {std::cos(d), 0.0, std::sin(d)})};
    const double scale = scenario::shell_gravity(body, R);
    EXPECT_NEAR(f[0].x / s.mass[0], local.x, 1e-13 * scale) << degrees;
    EXPECT_NEAR(f[0].z / s.mass[0], local.z, 1e-13 * scale) << degrees;
  }
}

// Coriolis and Euler are the exact vector products: -2 m Omega x v and -m dOmega/dt x d.
TEST(SphereScenario, CoriolisAndEulerAreTheVectorProductsAboutAnyAxis) {
  sphere::BodySpinOptions o;
  o.axis = {1.0, 2.0, 2.0};  // normalised to (1, 2, 2) / 3
  o.centre = {0.5, -0.2, 0.1};
  const sphere::BodySpinField spin(o, sphere::spin_ramp(1e-3, 2e-6, 5e-3), true);
  const Vec3 a{1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0};
  const Vec3 x{0.7, 0.1, -0.3}, v{1e-4, -2e-4, 3e-4};
  const double t = 100.0, m = 0.02;
  const double omega = 1e-3 + 2e-6 * t;
  const auto f = spin.forces(m, x, v, t);
  const Vec3 coriolis = -2.0 * m * omega * cross(a, v);
  const Vec3 euler = -m * 2e-6 * cross(a, x - o.centre);
  EXPECT_LT(norm(f.coriolis - coriolis), 1e-15 * norm(coriolis));
  EXPECT_LT(norm(f.euler - euler), 1e-15 * norm(euler));
  // The ramp holds at spin_max: no Euler force there.
  EXPECT_DOUBLE_EQ(spin.spin(1e4), 5e-3);
  EXPECT_EQ(norm(spin.forces(m, x, v, 1e4).euler), 0.0);
}

TEST(SphereScenario, TheSphereWallMeasuresFromItsSurfaceOnEitherSide) {
  const sphere::SphereWall core({1.0, 0.0, 0.0}, 0.5, sphere::SphereSide::outside);
  const sphere::SphereWall cup({1.0, 0.0, 0.0}, 0.5, sphere::SphereSide::inside);
  Vec3 n;
  EXPECT_DOUBLE_EQ(core.signed_distance({1.0, 0.0, 0.7}, n), 0.2);
  EXPECT_EQ(n, (Vec3{0.0, 0.0, 1.0}));
  EXPECT_DOUBLE_EQ(cup.signed_distance({1.0, 0.0, 0.7}, n), -0.2);
  EXPECT_EQ(n, (Vec3{0.0, 0.0, -1.0}));
  EXPECT_DOUBLE_EQ(cup.signed_distance({1.3, 0.0, 0.0}, n), 0.2);
  EXPECT_EQ(n, (Vec3{-1.0, 0.0, 0.0}));
}

// A frictionless grain on the spinning core slides and bounces about under gravity, the
// centrifugal and Coriolis forces: with the spin constant the Jacobi energy (kinetic + gravity +
// centrifugal potential) is conserved, and the ledger's total with it. Spun up, the frame's work
// is booked as supplied and the total stays conserved too, to the integrator's second-order
// error.
std::unique_ptr<sim::Simulation> grain_on_the_core(scenario::SpinSchedule spin, bool changes,
                                                   double dt) {
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields;
  fields.push_back(std::make_unique<sphere::RadialShellGravity>(body, Vec3{}));
  fields.push_back(
      std::make_unique<sphere::BodySpinField>(sphere::BodySpinOptions{}, std::move(spin), changes));
  std::vector<std::unique_ptr<dynamics::Wall>> walls;
  walls.push_back(
      std::make_unique<sphere::SphereWall>(Vec3{}, body.core_radius, sphere::SphereSide::outside));
  const double d = 40.0 * pi / 180.0, r = body.core_radius + 0.0101;
  contact::WallParameters wall;
  wall.youngs_modulus = 1e4;
  return make_simulation({{r * Vec3{std::cos(d), 0.0, std::sin(d)}, {}, {}, 0.01}}, elastic_hertz(),
                         dt, std::move(fields), std::move(walls), wall);
}

struct Drift {
  double worst;     ///< largest |total - total at the start| [J]
  double supplied;  ///< |supplied| at the end [J]
  double scale;     ///< |field potential| at the start [J]
};

Drift drift_over(const std::unique_ptr<sim::Simulation>& sim, double duration) {
  const double e0 = sim->energy().total();
  Drift d{0.0, 0.0, std::abs(sim->energy().field_potential)};
  const auto every = static_cast<std::size_t>(std::llround(5.0 / sim->time_step()));
  while (sim->time() < duration) {
    sim->run(every);
    d.worst = std::max(d.worst, std::abs(sim->energy().total() - e0));
  }
  d.supplied = std::abs(sim->energy().supplied);
  return d;
}

TEST(SphereScenario, AGrainOnTheSpinningCoreKeepsItsJacobiEnergy) {
  const double g = scenario::shell_gravity(body, body.core_radius);
  const double omega = 0.9 * std::sqrt(g / body.core_radius);
  auto sim = grain_on_the_core(scenario::SpinSchedule::constant(omega), false, 0.05);
  const Vec3 x0 = sim->state().position[0];
  const Drift d = drift_over(sim, 2000.0);
  EXPECT_GT(norm(sim->state().position[0] - x0), 0.02);  // it slid toward the equator
  EXPECT_LT(std::abs(sim->state().position[0].z), std::abs(x0.z));
  // Measured 3.8e-5 of the scale at this step (the grain's wall contact resolved by some 40
  // steps per period): the bound leaves a factor 2.6 for other compilers' rounding.
  EXPECT_LT(d.worst, 1e-4 * d.scale);
  EXPECT_EQ(d.supplied, 0.0);
}

// Spun from 0.2 to 1 sqrt(g/R) over 800 s, then held: the grain slides, then lifts off the
// equator. Unbooked, the frame's work would be the whole supply (twice the starting scale); the
// booked total drifts by its second-order remainder only, a quarter as much at half the step.
TEST(SphereScenario, ASpinUpIsBookedAsSuppliedAndTheTotalStaysConserved) {
  const double unit = std::sqrt(scenario::shell_gravity(body, body.core_radius) / body.core_radius);
  const auto ramp = [&] { return sphere::spin_ramp(0.2 * unit, 0.8 * unit / 800.0, unit); };
  const Drift coarse = drift_over(grain_on_the_core(ramp(), true, 0.05), 2000.0);
  const Drift fine = drift_over(grain_on_the_core(ramp(), true, 0.025), 2000.0);
  EXPECT_GT(coarse.supplied, coarse.scale);
  EXPECT_NEAR(fine.supplied / coarse.supplied, 1.0, 1e-3);
  EXPECT_LT(coarse.worst, 1e-3 * coarse.supplied);  // measured 3.0e-4, and 7.1e-5 at dt / 2
  EXPECT_NEAR(std::log2(coarse.worst / fine.worst), 2.0, 0.3);
}

}  // namespace
}  // namespace regolith::testing
