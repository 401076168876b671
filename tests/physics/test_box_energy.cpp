#include <gtest/gtest.h>

#include <cmath>

#include "box_scene.hpp"
#include "dynamics/external_field.hpp"

namespace regolith::testing {
namespace {

// 200 grains bouncing in a closed box under gravity, elastic everything: the ledger's total
// (kinetic + Hertz + wall + gravity) must stay constant. Velocity Verlet is symplectic, so the
// error oscillates instead of drifting; 1e-4 of the total over 1e5 steps is the bar.
TEST(BoxEnergy, UndampedFrictionlessGrainsConserveEnergy) {
  const double spacing = 0.03;
  auto grains = lattice_grains(5, 5, 8, spacing, 0.01, 0.0125, 0.3, 42);
  auto p = elastic_hertz();
  contact::WallParameters wall;
  wall.youngs_modulus = 1e7;
  auto fields = earth_gravity();
  const double dt = auto_time_step(grains, p, wall, 1.0);
  auto sim = make_simulation(grains, p, dt, std::move(fields),
                             box_walls(5 * spacing, 5 * spacing, 8 * spacing + 0.1), wall);
  const double e0 = sim->energy().total();
  double worst = 0.0;
  for (int block = 0; block < 100; ++block) {
    sim->run(1000);
    worst = std::max(worst, std::abs(sim->energy().total() - e0));
  }
  EXPECT_EQ(sim->steps_taken(), 100000u);
  EXPECT_GT(sim->neighbors().builds(), 10u);  // the grains did move around
  EXPECT_LT(worst / e0, 1e-4) << "time step " << dt << " s";
  EXPECT_DOUBLE_EQ(sim->energy().dissipated(), 0.0);
}

}  // namespace
}  // namespace regolith::testing
