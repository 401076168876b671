#include "theory/bond_number.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "theory/failure_criteria.hpp"

namespace regolith::theory {

double aggregate_tensile_strength(double contact_tensile_strength, double filling_fraction) {
  require_non_negative("contact_tensile_strength", contact_tensile_strength, "Pa");
  require_positive("filling_fraction", filling_fraction);
  require_closed_interval("filling_fraction", filling_fraction, 0.0, 1.0);
  return contact_tensile_strength * filling_fraction * std::cos(pi / 4.0) / std::sqrt(3.0);
}

double cohesion_from_tensile_strength(double aggregate_tensile_strength, double friction_angle) {
  require_non_negative("aggregate_tensile_strength", aggregate_tensile_strength, "Pa");
  validate_friction_angle(friction_angle);
  return aggregate_tensile_strength * std::tan(friction_angle);
}

double surface_gravity(double density, double radius, GravityModel model) {
  require_positive("density", density, "kg/m^3");
  require_positive("body_radius", radius, "m");
  const double factor = model == GravityModel::exact ? 4.0 * pi / 3.0 : 4.0;
  return factor * gravitational_constant * density * radius;
}

double bond_number(double cohesion, double density, double grain_size, double body_radius,
                   GravityModel model) {
  require_non_negative("cohesion", cohesion, "Pa");
  require_positive("grain_size", grain_size, "m");
  return cohesion / (density * grain_size * surface_gravity(density, body_radius, model));
}

double grain_size_at_unit_bond(double cohesion, double density, double body_radius,
                               GravityModel model) {
  require_positive("cohesion", cohesion, "Pa");
  return cohesion / (density * surface_gravity(density, body_radius, model));
}

}  // namespace regolith::theory
