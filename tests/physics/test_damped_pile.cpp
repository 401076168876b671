#include <gtest/gtest.h>

#include <cmath>

#include "box_scene.hpp"
#include "dynamics/external_field.hpp"

namespace regolith::testing {
namespace {

// 200 grains released in a box with the full dissipative model settle into a pile: kinetic
// energy falls by orders of magnitude, every grain stays inside, overlaps stay below 1 % of a
// radius, and the ledger accounts for the energy that was lost. E = 1e9 Pa keeps the impacts of
// a 10 cm fall below 1 % overlap (xi_max / r ~ 0.6 % at 1.4 m/s). The floor is a layer of fixed
// grains, as in the lune (the analytic walls are frictionless, and grains would slide on them
// for a long time).
TEST(DampedPile, SettlesInsideTheBoxWithSmallOverlaps) {
  const double spacing = 0.026;
  const double lx = 10 * spacing, ly = 5 * spacing, lz = 5 * spacing + 0.02;
  auto grains = lattice_grains(10, 5, 4, spacing, 0.01, 0.0125, 0.1, 7);
  for (auto& g : grains) g.position.z += spacing;
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 10; ++i) {
      grains.push_back(
          {{(i + 0.5) * spacing, (j + 0.5) * spacing, 0.011}, {}, {}, 0.011, 3200.0, true});
    }
  }
  auto p = frictional_rolling(1e9);
  p.damping = contact::NormalDamping::constant_restitution;
  p.restitution = 0.3;
  contact::WallParameters wall;
  wall.youngs_modulus = 1e9;
  wall.normal_damping = 2.0;
  auto fields = earth_gravity();
  auto sim = make_simulation(grains, p, auto_time_step(grains, p, wall, 2.0), std::move(fields),
                             box_walls(lx, ly, lz), wall);
  const double e0 = sim->energy().total();
  double peak_kinetic = 0.0;
  while (sim->time() < 1.5) {
    sim->run(500);
    peak_kinetic = std::max(peak_kinetic, sim->energy().kinetic());
  }
  const auto ledger = sim->energy();
  EXPECT_LT(ledger.kinetic() / peak_kinetic, 1e-5) << "peak " << peak_kinetic;  // five orders
  for (const auto& x : sim->state().position) {
    EXPECT_GT(x.x, 0.0);
    EXPECT_LT(x.x, lx);
    EXPECT_GT(x.y, 0.0);
    EXPECT_LT(x.y, ly);
    EXPECT_GT(x.z, 0.0);
    EXPECT_LT(x.z, lz);
  }
  EXPECT_LT(sim->max_overlap_ratio(), 0.01);
  EXPECT_TRUE(sim->warnings().empty());
  // Every mechanism took its share, and the books balance to the integrator's accuracy.
  EXPECT_GT(ledger.dissipated_normal_damping, 0.0);
  EXPECT_GT(ledger.dissipated_sliding, 0.0);
  EXPECT_NEAR(ledger.total() / e0, 1.0, 0.02);
}

}  // namespace
}  // namespace regolith::testing
