#include "scenario/dem_bond_number.hpp"

#include "core/input_error.hpp"

namespace regolith::scenario {

namespace {

void check(double mean_radius, double density, double gravity) {
  require_positive("mean grain radius", mean_radius, "m");
  require_positive("grain density", density, "kg/m^3");
  require_positive("surface gravity", gravity, "m/s^2");
}

}  // namespace

double dem_bond_number(double tensile_strength, double mean_radius, double density,
                       double gravity) {
  check(mean_radius, density, gravity);
  require_non_negative("tensile_strength", tensile_strength, "Pa");
  return 3.0 * tensile_strength / (4.0 * mean_radius * density * gravity);
}

double tensile_strength_for_bond(double bond, double mean_radius, double density, double gravity) {
  check(mean_radius, density, gravity);
  require_non_negative("bond", bond);
  return bond * 4.0 * mean_radius * density * gravity / 3.0;
}

}  // namespace regolith::scenario
