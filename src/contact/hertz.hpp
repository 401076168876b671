#pragma once

#include <cmath>

#include "core/constants.hpp"

// Hertz elastic normal force between spheres: f = k_n xi^(3/2), k_n = (4/3) E* sqrt(R*)
// (Johnson, Contact Mechanics, 1985, ch. 4). Valid for small overlaps xi << R*.

namespace regolith::contact {

/// Effective modulus E* [Pa] of two materials: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.
inline double effective_modulus(double e1, double nu1, double e2, double nu2) {
  return 1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2);
}

/// k_n [N/m^1.5] from E* [Pa] and R* [m].
inline double hertz_stiffness(double effective_modulus, double effective_radius) {
  return 4.0 / 3.0 * effective_modulus * std::sqrt(effective_radius);
}

/// [N] repulsive Hertz force at overlap xi [m] >= 0.
inline double hertz_force(double overlap, double kn) { return kn * overlap * std::sqrt(overlap); }

/// [s] small-oscillation period of a Hertz contact of stiffness k_n holding `load` [N] at rest,
/// for an effective mass [kg]: the overlap xi0 = (load / k_n)^(2/3) sets the tangent stiffness
/// (3/2) k_n sqrt(xi0), and the period is 2 pi sqrt(m / that).
inline double loaded_contact_period(double kn, double load, double effective_mass) {
  const double xi0 = std::pow(load / kn, 2.0 / 3.0);
  return 2.0 * pi * std::sqrt(effective_mass / (1.5 * kn * std::sqrt(xi0)));
}

/// [J] elastic energy stored at overlap xi: (2/5) k_n xi^(5/2).
inline double hertz_energy(double overlap, double kn) {
  return 0.4 * kn * overlap * overlap * std::sqrt(overlap);
}

}  // namespace regolith::contact
