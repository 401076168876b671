#pragma once

// An independent reference for the theory tests: the paper's two force-balance inequalities
// written in dimensional form (a body of radius R and gravitational parameter mu, a grain of
// mass m, cohesive force f_c = B m g) and solved for the failure spin by bisection on omega.
// It shares no code with src/theory, so a wrong closed form there cannot hide here.

namespace regolith::testing {

struct BruteForceBody {
  double radius = 1700.0;    // [m] arbitrary: the non-dimensional results must not depend on it
  double mu = 3.1;           // [m^3/s^2]
  double grain_mass = 0.02;  // [kg]
};

/// True when the grain at latitude [rad] fails at spin rate omega [rad/s].
bool fails_dimensional(double omega, double latitude, double bond, double friction_angle,
                       const BruteForceBody& body = {});

/// Lowest Omega = omega / sqrt(mu / R^3) at which the grain fails, by bisection to 1e-14;
/// returns +inf when it does not fail below Omega = 1e4.
double brute_force_failure_spin(double latitude, double bond, double friction_angle,
                                const BruteForceBody& body = {});

/// True when the effective weight at the failure spin still points down (landslide side).
bool fails_by_landslide(double latitude, double bond, double friction_angle);

}  // namespace regolith::testing
