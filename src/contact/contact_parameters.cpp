#include "contact/contact_parameters.hpp"

#include <string>

#include "core/input_error.hpp"

namespace regolith::contact {

namespace {

std::string key(std::string_view prefix, std::string_view name) {
  return std::string(prefix) + std::string(name);
}

}  // namespace

void ContactParameters::validate(std::string_view prefix) const {
  if (normal_stiffness > 0.0) {
    require_positive(key(prefix, "normal_stiffness"), normal_stiffness, "N/m^1.5");
  } else {
    require_non_negative(key(prefix, "normal_stiffness"), normal_stiffness, "N/m^1.5");
    require_positive(key(prefix, "youngs_modulus"), youngs_modulus, "Pa");
    require_closed_interval(key(prefix, "poisson_ratio"), poisson_ratio, 0.0, 0.4999999);
  }
  require_non_negative(key(prefix, "normal_damping"), normal_damping, "kg/s");
  require_closed_interval(key(prefix, "restitution"), restitution, 1e-6, 1.0);
  require_non_negative(key(prefix, "tensile_strength"), tensile_strength, "Pa");
  require_non_negative(key(prefix, "surface_energy"), surface_energy, "J/m^2");
  if (adhesion == Adhesion::jkr) {
    if (!(surface_energy > 0.0))
      throw InputError(key(prefix, "adhesion") + " = \"jkr\" needs surface_energy > 0 [J/m^2]");
    // JKR's pull replaces the constant one while the contact holds, in tension too; the
    // paper's pull acts only while the grains overlap, and the two do not add up to a model.
    if (tensile_strength != 0.0)
      throw InputError(key(prefix, "adhesion") +
                       " = \"jkr\" replaces the constant cohesion: tensile_strength must be 0 "
                       "with it");
  }
  require_non_negative(key(prefix, "tangential_stiffness"), tangential_stiffness, "N/m");
  require_non_negative(key(prefix, "tangential_damping"), tangential_damping, "kg/s");
  require_non_negative(key(prefix, "friction"), friction);
  require_non_negative(key(prefix, "rolling_stiffness"), rolling_stiffness, "N m/rad");
  require_non_negative(key(prefix, "rolling_friction"), rolling_friction);
}

void WallParameters::validate(std::string_view prefix) const {
  require_non_negative(key(prefix, "normal_damping"), normal_damping, "kg/s");
  require_non_negative(key(prefix, "normal_stiffness"), normal_stiffness, "N/m^1.5");
  if (normal_stiffness > 0.0) return;
  require_positive(key(prefix, "youngs_modulus"), youngs_modulus, "Pa");
  require_closed_interval(key(prefix, "poisson_ratio"), poisson_ratio, 0.0, 0.4999999);
}

}  // namespace regolith::contact
