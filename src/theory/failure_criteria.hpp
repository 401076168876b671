#pragma once

#include "theory/failure_mode.hpp"

// Coulomb failure of a thin regolith layer on a spinning sphere (Sanchez & Scheeres,
// "Cohesive Regolith on Fast Rotating Asteroids", section "Failure Theory").
//
// Everything is non-dimensional: forces in units of the grain weight m g with g = mu / R^2,
// spin Omega = omega / sqrt(mu / R^3), Bond number B = sigma_c dA / (m g) (cohesion sigma_c, not
// the paper's sigma_yy^a: see docs/theory.md). Angles in radians. Southern latitudes behave as
// their northern mirror, so every function uses |latitude|.

namespace regolith::theory {

/// Centrifugal force on a grain at rest on the surface, in units of m g.
struct CentrifugalForce {
  double radial;      ///< outward: Omega^2 cos^2(latitude)
  double tangential;  ///< toward the equator: Omega^2 sin|latitude| cos(latitude)
};

CentrifugalForce centrifugal_force(double spin, double latitude);

/// Landslide criterion, eq. (landslide): applies while f_r < 1 and holds when
/// f_t >= (1 - f_r) tan(friction_angle) + B.
bool landslide_criterion_met(double spin, double latitude, double bond, double friction_angle);

/// Fission criterion, eq. (fission): applies once f_r >= 1 and holds when
/// sqrt(f_t^2 + (f_r - 1)^2) >= B.
bool fission_criterion_met(double spin, double latitude, double bond);

/// True when the applicable criterion of the two (chosen by the sign of 1 - f_r) holds.
bool surface_fails(double spin, double latitude, double bond, double friction_angle);

/// Spin at which the effective weight vanishes, Omega_T = 1 / cos(latitude).
double transition_spin(double latitude);

/// Omega_L = sqrt((sin th + B cos th) / (cos d sin(d + th))); the failure spin where B < tan|d|.
double landslide_spin(double latitude, double bond, double friction_angle);

/// Omega_F = sqrt(1 + sqrt((B^2 - sin^2 d) / cos^2 d)); the failure spin where B >= tan|d|.
double fission_spin(double latitude, double bond);

/// Failure spin at one latitude and the mode that fails there first.
struct FailureSpin {
  double spin;  ///< +infinity at the poles (never fails)
  FailureMode mode;
};

FailureSpin failure_spin(double latitude, double bond, double friction_angle);

/// Checks the theory's inputs: bond >= 0, friction_angle in (0, pi/2), |latitude| <= pi/2.
/// The names are the library's; callers with their own names validate before calling.
void validate_bond(double bond);
void validate_friction_angle(double friction_angle);
void validate_latitude(double latitude);

/// True when b lies on the complex line tan(latitude) to within rounding.
bool on_complex_line(double bond, double latitude);

}  // namespace regolith::theory
