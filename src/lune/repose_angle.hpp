#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "contact/contact_parameters.hpp"
#include "lune/lune_config.hpp"

// The bulk angle of friction of a set of grains and contact parameters, measured by a standard
// numerical test: a granular column collapse ("dam break") onto a rough floor. A column of the
// configured grains settles behind a gate in a box periodic across (y), the gate is removed, the
// grains flow out and stop; the slope of the heap that remains, fitted over its middle (between
// 20 % and 80 % of its height), is the angle of repose, which for a cohesionless aggregate is its
// angle of friction. Each seed gives one heap; the result is their mean with the standard error.
// (The paper tuned its rolling resistance until its grains reached about 35 deg by the
// Drucker-Prager criterion; this measures the same property a different, common way.)

namespace regolith::lune {

struct ReposeSettings {
  double gravity = 9.81;       ///< [m/s^2]; the angle of cohesionless grains barely depends on g
  double column_width = 0.3;   ///< [m] along x
  double column_height = 0.4;  ///< [m]
  double box_length = 1.2;     ///< [m] along x
  double box_width = 0.1;      ///< [m] across (periodic)
  std::size_t seeds = 3;
  double max_time = 10.0;  ///< [s] cap on each stage
};

struct ReposeResult {
  double angle = 0.0;                 ///< [rad] mean over seeds
  double uncertainty = 0.0;           ///< [rad] standard error over seeds (fit error with one seed)
  std::vector<double> angles;         ///< [rad] per seed
  std::vector<double> fit_errors;     ///< [rad] per seed, from the line fit's residuals
  std::vector<std::size_t> grains;    ///< per seed, free grains in the column
  double tangential_stiffness = 0.0;  ///< [N/m] used by the test
  double rolling_stiffness = 0.0;     ///< [N m/rad] used by the test
  /// The last seed's heap profile: bin centre x [m], heap top [m].
  std::vector<std::pair<double, double>> profile;
};

/// The slope angle [rad] of a heap profile (x, top) fitted by least squares over the points
/// between 20 % and 80 % of its height range, descending in x; writes the fit's standard error
/// of the angle [rad]. Throws std::invalid_argument with fewer than 3 such points.
double fit_heap_angle(const std::vector<std::pair<double, double>>& profile, double& error);

/// The run's contact law without cohesion and with its springs raised, where needed, so that at the
/// test's load (a column's weight) sliding and rolling reach their Coulomb limits within 1 % of a
/// mean diameter and 0.01 rad: the rigid limit the run's springs are in at asteroid gravity, where
/// the loads are 1e-7 of Earth's. (Keeping the absolute stiffnesses at 9.81 m/s^2 would measure
/// softer, weaker grains than the run has.)
contact::ContactParameters rigid_limit_springs(const LuneConfig& config,
                                               const contact::ContactParameters& run,
                                               const ReposeSettings& settings);

/// Runs the collapse for each seed with the run contact law `contact` (springs as
/// rigid_limit_springs makes them) and the grains of `config` (sizes, density).
/// `progress` (may be empty) gets a line per stage.
ReposeResult measure_repose_angle(const LuneConfig& config,
                                  const contact::ContactParameters& contact,
                                  const ReposeSettings& settings,
                                  const std::function<void(const std::string&)>& progress);

}  // namespace regolith::lune
