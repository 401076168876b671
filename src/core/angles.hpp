#pragma once

#include "core/constants.hpp"

// Angles are radians inside the code; degrees appear only at the user's edge (CLI, tables, plots).

namespace regolith {

constexpr double degrees_to_radians(double degrees) { return degrees * (pi / 180.0); }
constexpr double radians_to_degrees(double radians) { return radians * (180.0 / pi); }

}  // namespace regolith
