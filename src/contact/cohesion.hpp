#pragma once

#include "core/constants.hpp"

// Cohesion: constant attractive forces while the grains overlap.
// - The paper's "Granular Mechanics Model": f_c = 2 pi r1^2 r2^2 / (r1^2 + r2^2) sigma_yy (pi r^2
//   sigma_yy for equal radii), sigma_yy the grain-grain contact tensile strength [Pa].
// - DMT adhesion (Derjaguin, Muller & Toporov 1975): f_c = 4 pi gamma R*, the pull-off force of
//   two spheres of surface energy gamma [J/m^2] (work of adhesion w = 2 gamma: 2 pi w R*), as
//   LAMMPS' `pair granular` `dmt` gives it. It grows with R*, the paper's with the radii squared.
// The law pulls with their sum: the one left at zero adds exactly +0, so either alone keeps its
// own bits.

namespace regolith::contact {

/// [N] cohesive pull between grains of radii r1, r2 [m].
inline double cohesive_force(double r1, double r2, double tensile_strength) {
  const double a = r1 * r1;
  const double b = r2 * r2;
  return 2.0 * pi * a * b / (a + b) * tensile_strength;
}

/// [N] DMT pull-off force at effective radius R* [m] for surface energy gamma [J/m^2].
inline double dmt_force(double effective_radius, double surface_energy) {
  return 4.0 * pi * surface_energy * effective_radius;
}

/// [N] the contact law's cohesive pull: the paper's plus DMT's.
inline double cohesive_pull(double r1, double r2, double effective_radius, double tensile_strength,
                            double surface_energy) {
  return cohesive_force(r1, r2, tensile_strength) + dmt_force(effective_radius, surface_energy);
}

}  // namespace regolith::contact
