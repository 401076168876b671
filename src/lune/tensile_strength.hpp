#pragma once

#include <functional>
#include <string>
#include <vector>

#include "contact/contact_parameters.hpp"
#include "lune/lune_config.hpp"

// The bulk tensile strength of a cohesive aggregate of the configured grains, measured by a
// direct tension test: the grains are packed under gravity in a box periodic in x and y on a floor
// of fixed grains; the grains of the top layer are then fixed to form a plate, gravity is switched
// off, the contacts turn cohesive, and the plate is pulled up slowly. The largest pull on the plate
// over its area is the aggregate's tensile strength sigma_t; with the measured friction angle the
// Mohr-Coulomb cohesion is c = sigma_t tan(theta), the chain the theory takes from the contact
// strength (docs/theory-notes.md: sigma_yy -> sigma_yy^a -> sigma_c), here measured instead of
// assumed.
//
// The test sets sigma_yy so that the grains' weight at the test's gravity has the run's Bond
// number: the bed is prepared (packed, unloaded) as the run's would be, and the grains stay rigid
// (cohesive overlaps ~0.2 % of a diameter at B = 1). sigma_t / sigma_yy is then the run's, and
// sigma_t is reported for the run's sigma_yy. The ratio depends on B (0.21 at B = 1, 0.24 at
// B = 2 for the default grains): a stronger cohesion keeps more contacts through the unloading.

namespace regolith::lune {

struct TensileSettings {
  double gravity = 9.81;    ///< [m/s^2] packing the bed (the pull itself has none)
  double box_width = 0.2;   ///< [m] along x and y (periodic); rounded to whole lattice pitches
  double bed_height = 0.3;  ///< [m] the loose lattice's top
  std::size_t seeds = 3;
  /// Plate speed as a fraction of the contact's cohesive overlap per step: slow enough that the
  /// bed follows quasi-statically (halving it changes the peak by a few per cent; the test shows
  /// it).
  double pull_per_step = 0.002;
  double max_time = 10.0;  ///< [s] cap on packing
};

struct TensileResult {
  double strength = 0.0;          ///< [Pa] sigma_t for the run's sigma_yy, mean over seeds
  double uncertainty = 0.0;       ///< [Pa] standard error over seeds (0 with one seed)
  std::vector<double> strengths;  ///< [Pa] per seed
  double ratio = 0.0;             ///< sigma_t / sigma_yy, mean over seeds
  double packing = 0.0;       ///< solid fraction of the bed between the floor and the plate, mean
  double coordination = 0.0;  ///< contacts per free grain at the start of the pull, mean
  double contact_strength = 0.0;  ///< [Pa] the run's sigma_yy
  /// sigma_yy phi cos(45 deg) / sqrt(3) with the measured phi: the theory's aggregate strength.
  double theory_strength = 0.0;
  /// Rumpf (1958): phi k F_c / (pi d^2) with the measured phi and coordination k, F_c the
  /// cohesive pull of two mean grains.
  double rumpf_strength = 0.0;
};

/// Runs the test for each seed with the run contact law `contact` (which must be cohesive) and
/// the grains of `config`. `progress` (may be empty) gets a line per stage. Throws InputError when
/// the contact law has no cohesion.
TensileResult measure_tensile_strength(const LuneConfig& config,
                                       const contact::ContactParameters& contact,
                                       const TensileSettings& settings,
                                       const std::function<void(const std::string&)>& progress);

}  // namespace regolith::lune
