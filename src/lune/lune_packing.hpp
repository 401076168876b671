#pragma once

#include "lune/bed_measures.hpp"
#include "lune/lune_config.hpp"
#include "lune/scenario.hpp"
#include "state/particle_state.hpp"

// Building the regolith bed of a lune and measuring it: the paper's initial lattice, the fixed
// floor layer, the uppermost layer, and the settled layer's thickness, packing and flatness.

namespace regolith::lune {

struct Lattice {
  state::ParticleState grains;
  double top = 0.0;               ///< [m] highest grain top
  double start_half_width = 0.0;  ///< [m] where the side walls start, outside every grain
};

/// The paper's start: grains of random diameter (uniform in [d_min, d_max]) on a hexagonal
/// close-packed lattice spaced lattice_spacing * d_max, layer by layer from the floor up (the last
/// layer from the equator out), at rest (velocities come with the first stage). Unlike the paper,
/// whose lattice fills the whole box, a site is kept with probability w_lune(x) / w_box, so the
/// closing walls do not pile the grains up toward the poles. Ids 0..count-1; sizes and the
/// thinning from the seed.
Lattice initial_lattice(const LuneConfig& config);

/// Fixes the grains whose bottom is within `tolerance` [m] of the floor z = 0 (the rough core)
/// and tags them floor_layer; returns how many.
std::size_t fix_floor_grains(state::ParticleState& grains, double tolerance);

/// Tags uppermost_layer the free grains that no other free grain covers: none with a higher
/// centre whose horizontal distance is below the sum of the radii. Returns how many.
std::size_t tag_uppermost_layer(state::ParticleState& grains);

/// The lune's bed measures (bed_measures.hpp, through LuneScenario).
BedMeasures measure_bed(const state::ParticleState& grains, const LuneConfig& config);

}  // namespace regolith::lune
