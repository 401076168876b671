#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/random.hpp"
#include "lune/lune_config.hpp"
#include "sim/particle_state.hpp"
#include "sim/simulation.hpp"

// The pieces the calibration tests (repose_angle, tensile_strength) build their beds from: a
// rough floor of fixed grains and a loose lattice of the config's grains above it, in a box that
// starts at x = 0, y = 0 and is periodic across y.

namespace regolith::lune {

/// One layer of fixed grains of the config's sizes on a grid of one largest diameter, over
/// [0, length] x [0, width] at z = radius.
void add_rough_floor(sim::ParticleState& grains, const LuneConfig& config, double length,
                     double width, RandomStream& random, std::uint64_t& next_id);

/// Free grains on a simple cubic lattice a little looser than touching (pitch 1.05 largest
/// diameters along x; the width divided evenly across), floor(length / pitch) columns from x = 0,
/// from just above the floor up to `height`, each with a small random
/// velocity (1 % of sqrt(g d)) so the lattice collapses into a packing. Returns how many.
inline double lattice_pitch(const LuneConfig& config) { return 1.05 * config.grains.diameter_max; }

std::size_t add_loose_lattice(sim::ParticleState& grains, const LuneConfig& config, double length,
                              double width, double height, double gravity, RandomStream& random,
                              std::uint64_t& next_id);

/// A setup for `grains` (ghosts dropped) with `contact`, walls of the same material, time step
/// `dt`; the caller adds walls, fields and the box.
sim::SimulationSetup calibration_setup(const sim::ParticleState& grains,
                                       const contact::ContactParameters& contact, double dt);

/// Runs `sim` until its kinetic energy is below `threshold` [J] (after at least `min_time` s) or
/// `max_time` s have passed (then says so); `progress` (may be empty) gets a line either way.
void run_until_still(sim::Simulation& sim, double threshold, double min_time, double max_time,
                     const char* what, const std::function<void(const std::string&)>& progress);

}  // namespace regolith::lune
