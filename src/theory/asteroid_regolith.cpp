#include "theory/asteroid_regolith.hpp"

#include <algorithm>

#include "core/input_error.hpp"
#include "theory/failure_criteria.hpp"
#include "theory/spin_rate.hpp"

namespace regolith::theory {

std::string_view to_string(SurfaceOutcome outcome) {
  switch (outcome) {
    case SurfaceOutcome::intact:
      return "intact";
    case SurfaceOutcome::landslide:
      return "landslide";
    case SurfaceOutcome::fission:
      return "fission";
    case SurfaceOutcome::escape:
      return "escape";
  }
  return "unknown";
}

SurfaceOutcome outcome(const AsteroidRegolith& assessment) {
  if (assessment.failed.empty()) return SurfaceOutcome::intact;
  if (assessment.equatorial_ejecta_escape) return SurfaceOutcome::escape;
  const bool fission =
      std::any_of(assessment.failed.begin(), assessment.failed.end(),
                  [](const LatitudeInterval& i) { return i.mode == FailureMode::fission; });
  return fission ? SurfaceOutcome::fission : SurfaceOutcome::landslide;
}

void validate_material(const RegolithMaterial& material) {
  require_non_negative("cohesion", material.cohesion, "Pa");
  require_positive("density", material.density, "kg/m^3");
  require_positive("grain_size", material.grain_size, "m");
  validate_friction_angle(material.friction_angle);
}

AsteroidRegolith assess_asteroid(double diameter, double period, const RegolithMaterial& material) {
  validate_material(material);
  require_positive("diameter", diameter, "m");
  AsteroidRegolith result{};
  result.spin = spin_from_period(period, material.density);
  result.bond = bond_number(material.cohesion, material.density, material.grain_size,
                            0.5 * diameter, material.gravity);
  result.first_failure = first_failure(result.bond, material.friction_angle);
  result.failed = failed_region(result.spin, result.bond, material.friction_angle);
  result.retained_cap_latitude = result.failed.empty() ? 0.0 : result.failed.back().hi;
  const bool equator_failed =
      std::any_of(result.failed.begin(), result.failed.end(),
                  [](const LatitudeInterval& i) { return i.lo <= 0.0 && i.hi >= 0.0; });
  // A grain leaving the equator carries the surface speed Omega sqrt(mu / R); escape needs
  // sqrt(2) times the circular speed.
  result.equatorial_ejecta_escape = equator_failed && result.spin * result.spin >= 2.0;
  return result;
}

}  // namespace regolith::theory
