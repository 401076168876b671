#pragma once

#include "core/constants.hpp"

// Cohesion of the paper's "Granular Mechanics Model": a constant attractive force
// f_c = 2 pi r1^2 r2^2 / (r1^2 + r2^2) sigma_yy while the grains overlap (pi r^2 sigma_yy for equal
// radii), sigma_yy being the grain-grain contact tensile strength [Pa].

namespace regolith::contact {

/// [N] cohesive pull between grains of radii r1, r2 [m].
inline double cohesive_force(double r1, double r2, double tensile_strength) {
  const double a = r1 * r1;
  const double b = r2 * r2;
  return 2.0 * pi * a * b / (a + b) * tensile_strength;
}

}  // namespace regolith::contact
