#pragma once

// Physical constants used across the project, SI units.

namespace regolith {

/// Newtonian constant of gravitation [m^3 kg^-1 s^-2], CODATA 2018.
inline constexpr double gravitational_constant = 6.67430e-11;

inline constexpr double pi = 3.14159265358979323846;

/// Seconds per hour [s/h].
inline constexpr double seconds_per_hour = 3600.0;

}  // namespace regolith
