#pragma once

// Orbit of a grain released from the surface with the body's rotational speed (section "Orbit
// Elements of Failed Regolith"). With x = (Omega cos d)^2 = (Omega / Omega_T)^2 the grain starts
// at periapsis: e = x - 1, a = R / (2 - x), E = -(mu / R)(1 - x / 2), apoapsis R x / (2 - x).
// The orbit plane contains the spin axis' tilt: inclination |d|, argument of periapsis +90 deg
// (north) or -90 deg (south), ascending node 90 deg before (north) or after (south) the grain's
// longitude. At the equator the node and periapsis are undefined (NaN).

namespace regolith::theory {

struct FissionOrbit {
  double eccentricity;
  double semi_major_axis_over_radius;  ///< a / R; +inf when parabolic, negative when hyperbolic
  double energy_over_mu_r;             ///< specific orbital energy in units of mu / R
  double apoapsis_over_radius;         ///< R_A / R; +inf when unbound
  double inclination;                  ///< [rad]
  double argument_of_periapsis;        ///< [rad] +pi/2 north, -pi/2 south, NaN at the equator
  double node_offset;                  ///< [rad] ascending node minus the grain's longitude
  bool bound;                          ///< x < 2
};

/// Throws InputError when (Omega cos d)^2 < 1: the grain is still pressed to the surface.
FissionOrbit fission_orbit(double latitude, double spin);

}  // namespace regolith::theory
