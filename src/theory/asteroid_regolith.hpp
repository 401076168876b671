#pragma once

#include <string_view>
#include <vector>

#include "theory/bond_number.hpp"
#include "theory/failed_region.hpp"
#include "theory/first_failure.hpp"

// The theory applied to an observed asteroid: from its diameter and rotation period and an
// assumed regolith, where its surface would have failed and what it keeps.

namespace regolith::theory {

struct RegolithMaterial {
  double cohesion;        ///< [Pa] sigma_c
  double density;         ///< [kg/m^3] grain and body density
  double grain_size;      ///< [m]
  double friction_angle;  ///< [rad]
  GravityModel gravity = GravityModel::exact;
};

struct AsteroidRegolith {
  double spin;                           ///< non-dimensional Omega
  double bond;                           ///< B for the material's grain on this body
  FirstFailure first_failure;            ///< at this B
  std::vector<LatitudeInterval> failed;  ///< failed intervals at this spin
  double retained_cap_latitude;          ///< [rad] intact from here to the pole
  bool equatorial_ejecta_escape;         ///< equator failed and (Omega)^2 >= 2
};

/// What the surface of an asteroid shows at its spin, the survey's one-word verdict.
enum class SurfaceOutcome {
  intact,     ///< nothing has failed
  landslide,  ///< only landslide bands have failed
  fission,    ///< some latitudes failed in tension; equatorial ejecta stay bound
  escape,     ///< the equator has failed and its ejecta leave on unbound orbits
};

std::string_view to_string(SurfaceOutcome outcome);

void validate_material(const RegolithMaterial& material);

/// diameter [m], period [s].
AsteroidRegolith assess_asteroid(double diameter, double period, const RegolithMaterial& material);

SurfaceOutcome outcome(const AsteroidRegolith& assessment);

}  // namespace regolith::theory
