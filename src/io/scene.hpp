#pragma once

#include <filesystem>
#include <string>

#include "sim/simulation.hpp"

// A scene file (TOML) for `regolith run`: grains, contact law, walls, gravity, time step,
// duration and outputs. See examples/*.toml and docs/dem.md for every key with its unit.

namespace regolith::io {

struct RunSettings {
  double duration = 0.0;         ///< [s] simulated time
  double output_interval = 0.0;  ///< [s] between outputs
  std::string time_step_reason;  ///< how the time step was chosen
  double max_impact_speed = 1.0; ///< [m/s] the fastest impact the time step allows for
};

struct Scene {
  sim::SimulationSetup setup;
  RunSettings run;
};

/// Reads and validates a scene. Throws InputError naming file, line, key, value and range for
/// unknown or missing keys, impossible values and overlapping initial grains.
Scene load_scene(const std::filesystem::path& path);

/// Grain CSV columns (input and output): id, x_m, y_m, z_m, vx_m_s, vy_m_s, vz_m_s,
/// wx_rad_s, wy_rad_s, wz_rad_s, radius_m, density_kg_m3, fixed, material (index into the
/// scene's [[materials]]; optional on input), tag (the grain's label, e.g. the lune's layer:
/// 0 bulk, 1 fixed floor, 2 uppermost layer; ignored on input). Written files add time_s (the
/// state's simulated time [s], in every row; ignored on input).
extern const char* const grain_csv_header;

}  // namespace regolith::io
