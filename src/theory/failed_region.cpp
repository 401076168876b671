#include "theory/failed_region.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "theory/failure_criteria.hpp"
#include "theory/first_failure.hpp"

namespace regolith::theory {

namespace {

// Bisection to this width in latitude [rad] (about 1e-11 deg): far below any use of the result.
constexpr double latitude_resolution = 1e-13;

double spin_at(double latitude, double bond, double friction_angle) {
  return failure_spin(latitude, bond, friction_angle).spin;
}

// The failure spin falls monotonically from the equator to the first-failure latitude and rises
// monotonically from there to the pole (docs/theory.md shows why), so each edge of the failed
// region is the one crossing of Omega on its side and bisection finds it.
template <class Fails>
double bisect_edge(double inside, double outside, Fails fails) {
  while (std::abs(outside - inside) > latitude_resolution) {
    const double mid = 0.5 * (inside + outside);
    (fails(mid) ? inside : outside) = mid;
  }
  return inside;
}

}  // namespace

std::vector<LatitudeInterval> failed_region(double spin, double bond, double friction_angle) {
  validate_bond(bond);
  validate_friction_angle(friction_angle);
  require_non_negative("spin", spin);

  const FirstFailure first = first_failure(bond, friction_angle);
  if (spin < first.spin) return {};

  auto fails = [&](double latitude) { return spin_at(latitude, bond, friction_angle) <= spin; };
  const double north_lo = fails(0.0) ? 0.0 : bisect_edge(first.latitude_lo, 0.0, fails);
  const double north_hi = bisect_edge(first.latitude_hi, pi / 2.0, fails);

  // Latitudes below atan(B) fail by fission, those above by landslide.
  const double complex_latitude = std::atan(bond);
  std::vector<LatitudeInterval> northern;
  if (north_lo < complex_latitude) {
    northern.push_back({north_lo, std::min(north_hi, complex_latitude), FailureMode::fission});
  }
  if (north_hi > complex_latitude) {
    northern.push_back({std::max(north_lo, complex_latitude), north_hi, FailureMode::landslide});
  }

  std::vector<LatitudeInterval> region;
  for (auto it = northern.rbegin(); it != northern.rend(); ++it) {
    region.push_back({-it->hi, -it->lo, it->mode});
  }
  for (const auto& interval : northern) {
    if (!region.empty() && interval.lo == 0.0 && region.back().hi == 0.0 &&
        region.back().mode == interval.mode) {
      region.back().hi = interval.hi;
    } else {
      region.push_back(interval);
    }
  }
  return region;
}

double retained_cap_latitude(double spin, double bond, double friction_angle) {
  const auto region = failed_region(spin, bond, friction_angle);
  return region.empty() ? 0.0 : region.back().hi;
}

}  // namespace regolith::theory
