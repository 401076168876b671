#pragma once

// The non-dimensional spin Omega = omega / sqrt(mu / R^3). For a uniform sphere
// mu / R^3 = (4/3) pi G rho, so Omega depends on the density alone, not the size.

namespace regolith::theory {

/// [rad/s] orbit rate at the surface of a uniform sphere, sqrt((4/3) pi G rho).
double surface_orbit_rate(double density);

/// Omega from a rotation period [s] and a bulk density [kg/m^3].
double spin_from_period(double period, double density);

/// [s] rotation period at the non-dimensional spin Omega (> 0).
double period_from_spin(double spin, double density);

}  // namespace regolith::theory
