#include "theory/spin_rate.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace regolith::theory {

double surface_orbit_rate(double density) {
  require_positive("density", density, "kg/m^3");
  return std::sqrt(4.0 / 3.0 * pi * gravitational_constant * density);
}

double spin_from_period(double period, double density) {
  require_positive("period", period, "s");
  return (2.0 * pi / period) / surface_orbit_rate(density);
}

double period_from_spin(double spin, double density) {
  require_positive("spin", spin);
  return 2.0 * pi / (spin * surface_orbit_rate(density));
}

}  // namespace regolith::theory
