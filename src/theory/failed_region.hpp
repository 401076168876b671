#pragma once

#include <vector>

#include "theory/failure_mode.hpp"

// The part of the surface that has failed once the spin has reached Omega: every latitude whose
// failure spin is at most Omega, split by the mode in which each latitude failed first. As the
// spin rises, the region grows from the first-failure latitude toward the equator and the pole
// (the migration the paper describes); the poles never fail.

namespace regolith::theory {

struct LatitudeInterval {
  double lo;  ///< [rad]
  double hi;  ///< [rad]
  FailureMode mode;
};

/// Failed intervals over [-pi/2, pi/2], sorted by latitude; empty when nothing has failed.
/// Intervals of one mode that meet at the equator are merged.
std::vector<LatitudeInterval> failed_region(double spin, double bond, double friction_angle);

/// Lowest latitude [rad] from which the surface up to the pole is intact at this spin: the upper
/// end of the failed region, or 0 when nothing has failed.
double retained_cap_latitude(double spin, double bond, double friction_angle);

}  // namespace regolith::theory
