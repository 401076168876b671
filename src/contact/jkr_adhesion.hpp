#pragma once

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

// JKR adhesion (Johnson, Kendall & Roberts 1971; Johnson, Contact Mechanics, 1985, sec. 5.5):
// two elastic spheres of surface energy gamma [J/m^2] (work of adhesion w = 2 gamma, as LAMMPS'
// `pair granular` `jkr` reads its gamma) touch over a contact radius a that the overlap xi sets
// through
//   xi = a^2 / R* - 2 c sqrt(a),   c = sqrt(pi gamma / E*),
// and press with
//   f = (4/3) E* a^3 / R* - 4 E* c a^(3/2)
// (the Hertz force of a less the adhesive ring's pull). The contact forms when the grains touch
// (xi = 0, where it already pulls with 8/9 of the pull-off force) and holds into tension down to
// xi = -delta_c, where a is a_c = (c R* / 2)^(2/3) and d(xi)/da vanishes; the strongest pull on
// the way, at a^(3/2) = 3 c R* / 2, is the pull-off force 3 pi gamma R*. Both jumps of the
// stored energy, at formation and at rupture, are losses (the adhesion's hysteresis).
// All functions are branch-free: the contact law runs them on vector lanes.

namespace regolith::contact {

/// c = sqrt(pi gamma / E*) [m^(1/2)] of surface energy gamma [J/m^2] and effective modulus [Pa].
[[gnu::always_inline]] inline double jkr_length(double surface_energy, double effective_modulus) {
  return std::sqrt(pi * surface_energy / effective_modulus);
}

/// [m] the overlap at contact radius a [m].
inline double jkr_overlap(double a, double effective_radius, double c) {
  return a * a / effective_radius - 2.0 * c * std::sqrt(a);
}

/// [m] delta_c > 0: the contact breaks where the overlap falls below -delta_c.
/// delta_c = (3/2) c^(4/3) (R*/2)^(1/3) = (3/4) (pi^2 w^2 R* / E*^2)^(1/3).
[[gnu::always_inline]] inline double jkr_separation(double effective_radius, double c) {
  return 1.5 * std::cbrt(c * c * c * c * 0.5 * effective_radius);
}

/// [m] > 0: the overlap is -this at the greatest tension (a^(3/2) = 3 c R* / 2), where LAMMPS
/// breaks the contact: (1/2) 3^(1/3) c^(4/3) (R*/2)^(1/3), 0.48 delta_c.
[[gnu::always_inline]] inline double jkr_pull_off_separation(double effective_radius, double c) {
  return 0.5 * std::cbrt(3.0 * c * c * c * c * 0.5 * effective_radius);
}

/// [m] the contact radius at overlap xi >= -delta_c: the larger root of
/// xi = a^2 / R* - 2 c sqrt(a). With x = sqrt(a) that is the quartic x^4 - 2 c R* x - xi R* = 0,
/// solved by Ferrari's method: its resolvent cubic m^3 + xi R* m - (c R*)^2 / 2 = 0 has one
/// positive root while xi >= -delta_c (its discriminant vanishes at -delta_c, clamped at 0 for
/// the rounding there), taken by Cardano in the form m = -q / (u^2 + p/3 + v^2), which cancels
/// nothing for either sign of xi; then x is the larger root of x^2 - s x + m - c R* / s = 0,
/// s = sqrt(2 m). Needs c > 0.
[[gnu::always_inline]] inline double jkr_contact_radius(double overlap, double effective_radius,
                                                        double c) {
  const double p = overlap * effective_radius;
  const double half_q = -0.25 * c * c * effective_radius * effective_radius;  // q / 2 < 0
  const double discriminant = std::max(0.0, half_q * half_q + p * p * p / 27.0);
  const double u = std::cbrt(std::sqrt(discriminant) - half_q);
  const double v = -p / (3.0 * u);
  const double m = -2.0 * half_q / (u * u + p / 3.0 + v * v);
  const double s = std::sqrt(2.0 * m);
  const double x = 0.5 * (s + std::sqrt(std::max(0.0, 4.0 * c * effective_radius / s - 2.0 * m)));
  return x * x;
}

/// [N] the Hertz part of the force at contact radius a: (4/3) E* a^3 / R* (k_n xi^(3/2) where
/// a^2 = R* xi).
[[gnu::always_inline]] inline double jkr_hertz_force(double a, double effective_radius,
                                                     double effective_modulus) {
  return 4.0 / 3.0 * effective_modulus * a * a * a / effective_radius;
}

/// [N] the adhesive pull at contact radius a: 4 E* c a^(3/2) = sqrt(8 pi w E* a^3).
[[gnu::always_inline]] inline double jkr_pull(double a, double effective_modulus, double c) {
  return 4.0 * effective_modulus * c * a * std::sqrt(a);
}

/// [J] the Hertz part of the stored energy, (8/15) E* a^5 / R*^2 ((2/5) k_n xi^(5/2) at
/// a^2 = R* xi).
[[gnu::always_inline]] inline double jkr_hertz_energy(double a, double effective_radius,
                                                      double effective_modulus) {
  const double a2 = a * a;
  return 8.0 / 15.0 * effective_modulus * a2 * a2 * a / (effective_radius * effective_radius);
}

/// [J] the adhesive part of the stored energy, so that the sum with jkr_hertz_energy is the
/// work integral of the force from a = 0: 2 E* c^2 a^2 - (8/3) E* c a^(7/2) / R*.
[[gnu::always_inline]] inline double jkr_adhesion_energy(double a, double effective_radius,
                                                         double effective_modulus, double c) {
  return effective_modulus * c * a * a *
         (2.0 * c - 8.0 / 3.0 * a * std::sqrt(a) / effective_radius);
}

/// [N] the pull-off force 3 pi gamma R* (the greatest tension the contact holds).
inline double jkr_pull_off_force(double effective_radius, double surface_energy) {
  return 3.0 * pi * surface_energy * effective_radius;
}

/// [m] the contact radius at zero load: a0^3 = 9 pi gamma R*^2 / E* = 9 c^2 R*^2.
inline double jkr_rest_contact_radius(double effective_radius, double c) {
  return std::cbrt(9.0 * c * c * effective_radius * effective_radius);
}

}  // namespace regolith::contact
