#pragma once

#include <algorithm>
#include <memory>
#include <random>

#include "box_scene.hpp"

namespace regolith::testing {

inline constexpr double shaken_bed_length = 0.4;  // [m] periodic in x and y, floor at z = 0

/// 1350 grains on a close lattice with random velocities, falling onto a floor in a box periodic
/// in x and y: several 256-row blocks, contacts made and broken across blocks and through the
/// periodic faces. `scramble` shuffles the grains' order (as a pour or a file might give it).
inline std::unique_ptr<sim::Simulation> shaken_periodic_bed(int threads,
                                                            std::size_t reorder_interval = 0,
                                                            bool scramble = false) {
  auto grains = lattice_grains(15, 15, 6, 0.0255, 0.0115, 0.0125, 0.5, 7);
  if (scramble) std::shuffle(grains.begin(), grains.end(), std::mt19937_64(3));
  auto p = frictional_rolling(1e7);
  p.normal_damping = 0.5;
  sim::SimulationSetup setup = make_setup(grains, p, 5e-5);
  setup.wall.normal_damping = 0.5;
  setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  setup.fields = earth_gravity();
  setup.options.periodic = {true, true, false};
  setup.options.box_lo = {0.0, 0.0, 0.0};
  setup.options.box_hi = {shaken_bed_length, shaken_bed_length, 0.0};
  setup.options.threads = threads;
  setup.options.reorder_interval = reorder_interval;
  return std::make_unique<sim::Simulation>(std::move(setup));
}

}  // namespace regolith::testing
