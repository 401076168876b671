#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "contact/contact_parameters.hpp"
#include "lune/lune_config.hpp"

// The bulk shear strength of the configured grains, cohesion and friction together, by a simple
// shear test: the grains are packed under gravity in a box periodic in x and y on a floor of
// fixed grains; the grains of the top layer are fixed to form a plate, gravity is switched off,
// the contacts take the run's cohesion (scaled, as in the tension test, so that the bed has the
// run's Bond number at the test's gravity), and the plate is pressed down with a normal stress
// sigma_n (held by a servo) and dragged along x slowly. The shear stress on the plate, tau, rises
// to a peak and settles to a steady (critical-state) value. Repeated at several sigma_n, a
// least-squares line tau = c + sigma_n tan(theta) gives the Mohr-Coulomb cohesion c and the angle
// of friction theta of the aggregate: what the theory's failure criterion takes as given.
//
// Without gravity in the shear the normal stress is sigma_n at every depth, so the bed fails
// where it is weakest, not at the top where gravity's stress would be least.

namespace regolith::lune {

struct ShearSettings {
  double gravity = 9.81;    ///< [m/s^2] packing, and the scale of the Bond number
  double box_width = 0.2;   ///< [m] along x and y (periodic), whole lattice pitches
  double bed_height = 0.2;  ///< [m] the loose lattice's top
  /// sigma_n in units of the weight of one layer of grains, rho phi g d (the paper's layer, about
  /// five grains deep, carries up to five at its base).
  std::vector<double> normal_stresses = {1.0, 2.0, 4.0, 8.0};
  std::size_t seeds = 1;
  /// Plate speed: inertial number I = gamma_dot d / sqrt(sigma_n / rho) at the lowest sigma_n;
  /// below about 1e-2 granular flow is quasi-static (GDR MiDi 2004).
  double inertial_number = 5e-3;
  double shear_distance = 6.0;  ///< [largest diameters] how far the plate is dragged
  double max_time = 10.0;       ///< [s] cap on packing
};

struct ShearPoint {
  double normal = 0.0;  ///< [Pa] sigma_n held
  double peak = 0.0;    ///< [Pa] largest tau
  double steady = 0.0;  ///< [Pa] mean tau over the last two thirds of the drag
};

struct ShearResult {
  std::vector<ShearPoint> points;  ///< per sigma_n (and seed), in the test's units
  double test_tensile_strength = 0.0;  ///< [Pa] sigma_yy of the test (the run's B at its gravity)
  double layer_weight = 0.0;           ///< [Pa] rho phi g d at the test's gravity
  // Fits tau = c + sigma_n tan(theta), of the peak and of the steady stresses.
  double peak_cohesion = 0.0, peak_angle = 0.0;      ///< [Pa], [rad]
  double steady_cohesion = 0.0, steady_angle = 0.0;  ///< [Pa], [rad]
  double peak_cohesion_error = 0.0, peak_angle_error = 0.0;  ///< standard errors of the fit
  /// c / sigma_yy of the peak fit: the run's cohesion is this times its sigma_yy.
  double peak_cohesion_ratio = 0.0;
};

/// Runs the test with the run contact law `contact` (cohesive or not) and the grains of `config`.
ShearResult measure_shear_strength(const LuneConfig& config,
                                   const contact::ContactParameters& contact,
                                   const ShearSettings& settings,
                                   const std::function<void(const std::string&)>& progress);

/// Least-squares line y = a + b x; returns {a, b, se(a), se(b)} (errors 0 for two points).
std::array<double, 4> fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace regolith::lune
