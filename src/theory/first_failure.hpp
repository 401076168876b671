#pragma once

#include "theory/failure_mode.hpp"

// Where and at which spin the surface fails first as the spin rises from zero, over all
// latitudes (section "Failure Spin Rates and Latitudes" and theory-notes.md):
//   B <= tan(d*), d* = pi/4 - theta/2 : landslide at d*, Omega^2 = 2 (sin th + B cos th) / (1 + sin
//   th) tan(d*) < B < 1                   : complex, at d = atan(B), Omega^2 = 1 + B^2 B = 1 :
//   fission over the whole band 0..45 deg at Omega = sqrt(2) B > 1                             :
//   fission at the equator, Omega^2 = 1 + B

namespace regolith::theory {

struct FirstFailure {
  double latitude_lo;  ///< [rad] lower end of the failing band (the failure latitude itself
                       ///< except at B = 1)
  double latitude_hi;  ///< [rad] upper end (equal to latitude_lo except at B = 1)
  double spin;         ///< non-dimensional Omega
  FailureMode mode;
};

/// Latitude of the landslide minimum, d* = pi/4 - friction_angle/2 [rad].
double landslide_minimum_latitude(double friction_angle);

FirstFailure first_failure(double bond, double friction_angle);

}  // namespace regolith::theory
