#include <gtest/gtest.h>

#include <cmath>

#include "box_scene.hpp"

namespace regolith::testing {
namespace {

constexpr double box = 0.2;  // [m] periodic length

std::unique_ptr<sim::Simulation> periodic(const std::vector<Grain>& grains,
                                          const contact::ContactParameters& p, double dt,
                                          std::array<bool, 3> axes,
                                          std::vector<std::unique_ptr<dynamics::Wall>> walls = {}) {
  sim::SimulationSetup setup = make_setup(grains, p, dt);
  setup.walls = std::move(walls);
  setup.options.periodic = axes;
  setup.options.box_lo = {0.0, 0.0, 0.0};
  setup.options.box_hi = {box, box, box};
  return std::make_unique<sim::Simulation>(std::move(setup));
}

contact::ContactParameters frictional() {
  auto p = elastic_hertz();
  p.normal_damping = 0.3;
  p.friction = 0.5;
  p.tangential_stiffness = 2e4;
  p.rolling_stiffness = 1e-3;
  p.rolling_friction = 0.1;
  return p;
}

// An oblique, spinning, frictional collision through the x face gives what the same collision
// gives in the middle of the box: forces and torques on ghosts reach their owners.
TEST(Periodic, CollisionThroughAFaceMatchesTheSameCollisionInside) {
  const double r = 0.01;
  const double dy = 0.006;  // [m] offset: an oblique impact
  const double dx = std::sqrt(std::pow(2 * r + 1e-5, 2) - dy * dy);  // 10 um apart at the start
  const std::vector<Grain> across{
      {{box - 0.5 * dx, 0.1, 0.1}, {0.05, 0.0, 0.0}, {0.0, 10.0, 3.0}, r},
      {{0.5 * dx, 0.1 + dy, 0.1}, {-0.05, 0.0, 0.0}, {}, r}};
  std::vector<Grain> inside = across;
  inside[0].position.x -= 0.5 * box;
  inside[1].position.x += 0.5 * box;
  auto a = periodic(across, frictional(), 2e-6, {true, false, false});
  auto b = make_simulation(inside, frictional(), 2e-6);
  int contact_steps_a = 0, contact_steps_b = 0;
  for (int k = 0; k < 5000; ++k) {
    a->step();
    b->step();
    contact_steps_a += a->last_tally().contacts > 0;
    contact_steps_b += b->last_tally().contacts > 0;
  }
  ASSERT_GT(contact_steps_a, 100);
  EXPECT_EQ(contact_steps_a, contact_steps_b);
  for (int g = 0; g < 2; ++g) {
    const auto& va = a->state().velocity[g];
    const auto& vb = b->state().velocity[g];
    EXPECT_LT(norm(va - vb), 1e-9 * 0.05) << "grain " << g;
    EXPECT_LT(norm(a->state().angular_velocity[g] - b->state().angular_velocity[g]), 1e-7)
        << "grain " << g;
  }
  EXPECT_NEAR(a->energy().total(), b->energy().total(), 1e-9 * b->energy().total());
}

TEST(Periodic, AGrainLeavingThroughAFaceComesBackThroughTheOther) {
  auto sim = periodic({{{box - 0.011, 0.1, 0.1}, {0.5, -0.3, 0.0}, {}, 0.01}}, elastic_hertz(),
                      1e-4, {true, true, false});
  sim->run(1000);  // 0.1 s: 5 cm in x, -3 cm in y
  const Vec3 x = sim->state().position[0];
  EXPECT_NEAR(x.x, box - 0.011 + 0.05 - box, 1e-12);
  EXPECT_NEAR(x.y, 0.1 - 0.03, 1e-12);
  EXPECT_EQ(sim->state().velocity[0], (Vec3{0.5, -0.3, 0.0}));
}

// Elastic grains in a box periodic in x and y, walled in z, without gravity: no external force
// acts along x or y, so that momentum is kept to round-off, and the energy to the integrator's
// accuracy; some contacts happen through the faces.
TEST(Periodic, PeriodicGasKeepsMomentumAndEnergy) {
  auto grains = lattice_grains(6, 6, 3, box / 6.0, 0.01, 0.0125, 0.5, 11);
  std::vector<std::unique_ptr<dynamics::Wall>> walls;
  walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0.12}, Vec3{0, 0, -1}));
  auto sim = periodic(grains, elastic_hertz(), 2e-5, {true, true, false}, std::move(walls));
  auto momentum = [&] {
    Vec3 p;
    for (std::size_t i = 0; i < sim->state().owned; ++i)
      p += sim->state().mass[i] * sim->state().velocity[i];
    return p;
  };
  const Vec3 p0 = momentum();
  const double e0 = sim->energy().total();
  double scale = 0.0;
  for (std::size_t i = 0; i < sim->state().owned; ++i) scale += sim->state().mass[i] * 0.5;
  std::size_t ghosts_seen = 0;
  for (int k = 0; k < 200; ++k) {
    sim->run(100);
    ghosts_seen = std::max(ghosts_seen, sim->state().size() - sim->state().owned);
    for (std::size_t i = 0; i < sim->state().owned; ++i) {
      ASSERT_GE(sim->state().position[i].x, 0.0);
      ASSERT_LT(sim->state().position[i].x, box);
    }
  }
  EXPECT_GT(ghosts_seen, 10u);
  const Vec3 p = momentum();
  EXPECT_LT(std::abs(p.x - p0.x), 1e-12 * scale);
  EXPECT_LT(std::abs(p.y - p0.y), 1e-12 * scale);
  EXPECT_LT(std::abs(sim->energy().total() - e0), 1e-4 * e0);
}

}  // namespace
}  // namespace regolith::testing

namespace regolith::testing {
namespace {

// Resuming a periodic run rebuilds the ghosts at a different moment than the original run did;
// wrapping at the crossing (not at list builds) keeps the trajectory the same bits anyway.
TEST(Periodic, ResumedRunContinuesBitForBit) {
  auto make = [] {
    auto grains = lattice_grains(6, 6, 3, box / 6.0, 0.01, 0.0125, 0.5, 5);
    std::vector<std::unique_ptr<dynamics::Wall>> walls;
    walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
    walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0.12}, Vec3{0, 0, -1}));
    auto p = frictional_rolling(1e7);
    p.normal_damping = 0.2;
    return periodic(grains, p, 2e-5, {true, true, false}, std::move(walls));
  };
  auto original = make();
  original->run(3000);
  const auto snapshot = original->snapshot();
  original->run(3000);
  auto resumed = make();
  resumed->restore(snapshot);
  resumed->run(3000);
  for (std::size_t i = 0; i < original->state().owned; ++i) {
    ASSERT_EQ(resumed->state().position[i], original->state().position[i]) << "grain " << i;
    ASSERT_EQ(resumed->state().velocity[i], original->state().velocity[i]) << "grain " << i;
  }
}

}  // namespace
}  // namespace regolith::testing
