#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "contact/contact_parameters.hpp"
#include "scenario/lune_geometry.hpp"
#include "scenario/shell_gravity.hpp"

// The configuration of a lune run (`regolith settle` / `regolith simulate`), SI throughout,
// angles in radians (degrees in the file). Defaults are the paper's (docs/lune.md lists every key
// with its unit); whatever a file leaves out is written back, resolved, to config.resolved.toml.

namespace regolith::lune {

struct BodyConfig {
  double core_radius = 5.3 / 3.141592653589793;  ///< R1 [m]: the box floor is pi R1 = 5.3 m long
  double regolith_thickness = 0.12;              ///< H_reg = R2 - R1 [m], for the shell gravity
  double grain_density = 3200.0;                 ///< rho1 [kg/m^3], grains and core
  double filling_fraction = 0.55;                ///< phi: shell bulk density phi rho1

  double surface_radius() const { return core_radius + regolith_thickness; }
  scenario::ShellBody shell() const;
  /// [m/s^2] shell gravity at the surface R2.
  double surface_gravity() const;
  /// [rad/s] the theory's spin unit sqrt(g(R2) / R2) (Omega = omega / this).
  double spin_unit() const;
};

struct GrainsConfig {
  std::size_t count = 5000;
  double diameter_min = 0.02;  ///< [m]; diameters uniform in [min, max]
  double diameter_max = 0.03;  ///< [m]
  std::uint64_t seed = 1;      ///< of the sizes and the random velocities

  double mean_diameter() const { return 0.5 * (diameter_min + diameter_max); }
  /// [m^3] mean grain volume, pi/6 E[d^3] for uniform d.
  double mean_volume() const;
};

/// The paper's settling procedure, with its knobs in units that carry over between gravities:
/// speeds in sqrt(g d_mean) and kinetic energy in N m_mean g d_mean of the stage's gravity g;
/// times of the first and the flattening stages (grains fall and rearrange) in sqrt(d_mean / g),
/// times of the relaxation stages (the packing only lets its springs relax) in the period of a
/// contact loaded by the layer's weight (rest_contact_period).
struct SettleConfig {
  contact::ContactParameters contact;  ///< frictionless, cohesionless by default
  /// [m/s^2] the uniform gravities, strongest first; a last stage at the exact shell gravity
  /// follows. Empty in a file: decades from 9.81 down to the body's order of magnitude.
  std::vector<double> gravity_stages;
  /// Before the first this many gravity cuts, lower the lid onto the highest grain and
  /// re-randomise the velocities (the paper does it before every cut; each costs a resettle).
  std::size_t flatten_stages = 2;
  double lattice_spacing = 2.1;    ///< HCP spacing in largest diameters
  double random_speed = 0.5;       ///< random velocity magnitude, in sqrt(g d_mean)
  double closing_time = 0.5;       ///< [s] for the side walls to close in (first stage)
  double drag_time = 2.0;          ///< drag relaxation time of the first and flattening stages
  double min_stage_time = 5.0;     ///< such a stage lasts at least this long
  double max_stage_time = 200.0;   ///< and at most this long (logged as a warning)
  double relax_drag_time = 10.0;   ///< drag relaxation time of the relaxation stages
  double relax_min_time = 20.0;    ///< such a stage lasts at least this long
  double relax_max_time = 2000.0;  ///< and at most this long (logged as a warning)
  double kinetic_energy_threshold = 1e-6;  ///< a stage ends below this
  double floor_layer = 0.1;                ///< grains lower than this many d_min above touching the
                             ///< floor are fixed after the first stage (the rough core)
  double max_impact_speed_first = 0.0;  ///< [m/s] for the first stage's time step; 0: estimated
};

struct RunConfig {
  bool enabled = true;                 ///< false in a settle-only config
  std::string settled;                 ///< a settle output folder to start from ("" = settle)
  contact::ContactParameters contact;  ///< the regolith's contact law for the run
  double bond = 0.0;  ///< B (DEM definition); a file gives it or run.contact.tensile_strength
  /// [rad] the aggregate's angle of friction for the theory's critical spin (the paper's 35 deg,
  /// until `regolith calibrate` measures it)
  double friction_angle = 35.0 * 3.141592653589793 / 180.0;
  std::string friction_angle_source;  ///< where theta came from (printed with Omega_c)
  double critical_spin = 0.0;         ///< Omega_c = first_failure(B, theta).spin (derived)
  double spin = 0.0;                  ///< Omega = omega / spin_unit, held (when not spin_up)
  bool spin_up = false;               ///< raise the spin the paper's way instead
  double spin_up_start = 0.0;     ///< first level [Omega_c]; default 0.9 cohesionless, 0.1 cohesive
  double spin_up_step = 0.1;      ///< [Omega_c] per interval
  double spin_up_end = 1.0;       ///< last level [Omega_c]
  double spin_up_interval = 0.0;  ///< [s]; default 100 cohesionless, 10 cohesive
  double spin_up_ramp = 1.0;      ///< [s] each raise is a linear ramp this long
  double spin_up_beyond_step = 0.0;      ///< [Omega_c] past spin_up_end; 0: no such phase
  double spin_up_beyond_interval = 0.0;  ///< [s]; default spin_up_interval
  double spin_up_beyond_end = 1.5;       ///< [Omega_c]
  bool stop_on_onset = false;            ///< stop raising at the failure onset
  bool stop_on_rise = true;       ///< stop raising once an uppermost grain has risen one diameter
  double onset_displacement = 0.1;         ///< [mean diameters] onset: a bin's mean displacement
  std::size_t onset_rising_intervals = 3;  ///< onset: profiles in a row it kept growing
  double onset_rise = 0.001;               ///< [mean diameters] onset: its growth over those
  double duration = 100.0;        ///< [s]
  bool centrifugal = true;
  bool coriolis = true;
  bool euler = true;
  double escape_height = 0.0;     ///< [m] above the floor: grains beyond leave; 0: R1 / 2
  double max_impact_speed = 0.0;  ///< [m/s] for the time step; 0: the escape speed at R2
  /// Time steps per shortest contact period (the Hertz contact time at max_impact_speed): the
  /// largest step whose collision outcomes are within 1 % of a step four times finer
  /// (docs/dem.md, time step).
  double steps_per_contact = 32.0;
};

struct OutputConfig {
  double snapshot_interval = 10.0;          ///< [s] simulated, between .vtp snapshots in the run
  double profile_interval = 5.0;            ///< [s] simulated, between speed profiles in the run
  std::size_t energy_every = 500;           ///< steps between energy.csv rows
  double checkpoint_interval = 100.0;       ///< [s] simulated, between checkpoints in the run
  double checkpoint_wall_interval = 900.0;  ///< [s] wall clock, between checkpoints (any stage)
  std::size_t keep_checkpoints = 3;
};

struct LuneConfig {
  /// The body and its regolith (lune/scenario.hpp): "lune", the paper's lune mapped to a box, or
  /// "sphere", the whole body.
  std::string scenario = "lune";
  BodyConfig body;
  GrainsConfig grains;
  double width_angle = 0.0;  ///< d_lambda [rad] (the lune's); 0 in a file: chosen to fill
                             ///< regolith_thickness; 0 on a sphere
  SettleConfig settle;
  RunConfig run;
  OutputConfig output;
  std::string source;                    ///< the file it came from
  std::filesystem::path base_directory;  ///< relative paths in the file are relative to this

  scenario::LuneGeometry lune() const { return {body.core_radius, width_angle}; }
};

/// d_lambda that makes `grains` a layer of `body.regolith_thickness` at `body.filling_fraction`
/// on the mapped box: volume d_lambda 2 R1 (R1 H + H^2 / 2) of the lune between z = 0 and H.
double auto_width_angle(const BodyConfig& body, const GrainsConfig& grains);

/// Reads and validates a config (TOML). Unknown keys, wrong types and impossible values are
/// InputErrors naming file, line, key and range.
LuneConfig load_lune_config(const std::filesystem::path& path);
/// A config file as TOML (its text in `text` when given): InputError naming the file for one
/// that is not a regular file, does not parse, or holds no keys at all.
toml::table read_config_file(const std::filesystem::path& path, std::string* text = nullptr);
LuneConfig parse_lune_config(const std::string& text, const std::string& source,
                             const std::filesystem::path& base_directory);

/// The config with every value resolved (the width angle chosen, the stages listed), as TOML
/// that load_lune_config reads back to the same config.
std::string resolved_toml(const LuneConfig& config);

/// A key whose value differs between two resolved configs (dotted key, values as TOML text).
struct ConfigChange {
  std::string key, before, after;
};
/// The keys that differ between two TOML texts (tables flattened to dotted keys).
std::vector<ConfigChange> changed_keys(const std::string& before, const std::string& after);

}  // namespace regolith::lune
