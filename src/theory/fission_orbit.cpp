#include "theory/fission_orbit.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "theory/failure_criteria.hpp"

namespace regolith::theory {

FissionOrbit fission_orbit(double latitude, double spin) {
  validate_latitude(latitude);
  require_non_negative("spin", spin);
  const double c = std::cos(latitude);
  const double x = spin * spin * c * c;
  if (x < 1.0) {
    throw InputError(fmt::format(
        "spin = {} at latitude {} rad: (spin cos(latitude))^2 = {} < 1, the grain is still pressed "
        "to the surface and does not enter orbit; the orbit needs spin >= 1 / cos(latitude) = {}",
        format_number(spin), format_number(latitude), format_number(x),
        format_number(transition_spin(latitude))));
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const double hemisphere = latitude > 0.0 ? 1.0 : (latitude < 0.0 ? -1.0 : nan);

  FissionOrbit orbit{};
  orbit.eccentricity = x - 1.0;
  orbit.semi_major_axis_over_radius = x == 2.0 ? inf : 1.0 / (2.0 - x);
  orbit.energy_over_mu_r = -(1.0 - 0.5 * x);
  orbit.bound = x < 2.0;
  orbit.apoapsis_over_radius = orbit.bound ? x / (2.0 - x) : inf;
  orbit.inclination = std::abs(latitude);
  orbit.argument_of_periapsis = hemisphere * (pi / 2.0);
  orbit.node_offset = -hemisphere * (pi / 2.0);
  return orbit;
}

}  // namespace regolith::theory
