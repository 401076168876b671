#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>

#include "core/random.hpp"
#include "dynamics/external_field.hpp"
#include "lune/lune_config.hpp"
#include "sim/simulation.hpp"
#include "state/particle_state.hpp"

// The pieces the calibration tests (repose_angle, tensile_strength) build their beds from: a
// rough floor of fixed grains and a loose lattice of the config's grains above it, in a box that
// starts at x = 0, y = 0 and is periodic across y.

namespace regolith::lune {

/// One layer of fixed grains of the config's sizes on a grid of one largest diameter, over
/// [0, length] x [0, width] at z = radius.
void add_rough_floor(state::ParticleState& grains, const LuneConfig& config, double length,
                     double width, RandomStream& random, std::uint64_t& next_id);

/// Free grains on a simple cubic lattice a little looser than touching (pitch 1.05 largest
/// diameters along x; the width divided evenly across), floor(length / pitch) columns from x = 0,
/// from just above the floor up to `height`, each with a small random
/// velocity (1 % of sqrt(g d)) so the lattice collapses into a packing. Returns how many.
inline double lattice_pitch(const LuneConfig& config) { return 1.05 * config.grains.diameter_max; }

std::size_t add_loose_lattice(state::ParticleState& grains, const LuneConfig& config, double length,
                              double width, double height, double gravity, RandomStream& random,
                              std::uint64_t& next_id);

/// A setup for `grains` (ghosts dropped) with `contact`, walls of the same material, time step
/// `dt`; the caller adds walls, fields and the box.
sim::SimulationSetup calibration_setup(const state::ParticleState& grains,
                                       const contact::ContactParameters& contact, double dt);

// Gravity fading linearly to zero over `ramp` seconds from `start`: the cohesive bed unloads
// slowly instead of springing back and throwing its top grains off (nothing would bring them
// back without gravity).
class FadingGravity final : public dynamics::ExternalField {
 public:
  FadingGravity(double g, double start, double ramp) : g_(g), start_(start), ramp_(ramp) {}
  double scale(double time) const { return std::clamp(1.0 - (time - start_) / ramp_, 0.0, 1.0); }
  void add_forces(const state::ParticleState& s, double time, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override {
    const double g = g_ * scale(time);
    for (std::size_t i = grains.begin; i < grains.end; ++i) {
      if (!s.fixed[i]) force[i].z -= s.mass[i] * g;
    }
  }
  // The ledger is not used here; a time-dependent field has no conserved potential anyway.
  double potential_energy(const state::ParticleState&, double) const override { return 0.0; }
  std::string describe() const override { return "gravity fading to zero"; }

 private:
  double g_, start_, ramp_;
};

/// Runs `sim` until its kinetic energy is below `threshold` [J] (after at least `min_time` s) or
/// `max_time` s have passed (then says so); `progress` (may be empty) gets a line either way.
void run_until_still(sim::Simulation& sim, double threshold, double min_time, double max_time,
                     const char* what, const std::function<void(const std::string&)>& progress);

}  // namespace regolith::lune
