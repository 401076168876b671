#pragma once

#include "lune/scenario.hpp"
#include "state/particle_state.hpp"

// The measures of a settled bed (summary.json's "settled" and "final"), read through the
// scenario's surface coordinates, so that every scenario's bed is measured the same way.

namespace regolith::lune {

struct BedMeasures {
  double thickness = 0.0;      ///< [m] median of the bed's top over 6 deg bins, |lat| < 60 deg
                               ///< (a bin's top: its highest grain top)
  double surface_range = 0.0;  ///< [m] max - min of the bed's top over 6 deg bins, |lat| < 60 deg
  double packing = 0.0;        ///< solid fraction, d_max < height < thickness - d_max, |lat| < 60
  double max_wall_overlap = 0.0;  ///< [m] deepest reach of a free grain past a wall or the core
  std::size_t outside = 0;        ///< grains whose centre is outside the bed's walls
};

/// The bed's top in 6 deg latitude bins (a bin's top: its highest grain top above the core),
/// their median and range over |lat| < 60 deg; the solid fraction between one largest diameter
/// (`diameter_max` [m]) above the core and one below the top, |lat| < 60 deg (each grain's part
/// between the two levels, taken as planes, over the scenario's band_volume); the deepest reach
/// of a free grain past a side wall or into the core; the grains whose centre is outside.
BedMeasures measure_bed(const Scenario& scenario, const state::ParticleState& grains,
                        double diameter_max);

}  // namespace regolith::lune
