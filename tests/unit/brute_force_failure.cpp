#include "brute_force_failure.hpp"

#include <cmath>
#include <limits>

namespace regolith::testing {

bool fails_dimensional(double omega, double latitude, double bond, double friction_angle,
                       const BruteForceBody& body) {
  const double m = body.grain_mass;
  const double g = body.mu / (body.radius * body.radius);
  const double weight = m * g;
  const double f_c = bond * weight;
  const double c = std::cos(latitude);
  const double s = std::sin(std::abs(latitude));
  const double f_r = m * body.radius * omega * omega * c * c;
  const double f_t = m * body.radius * omega * omega * c * s;
  if (weight > f_r) {
    // eq. (landslide): |f_t| >= (m g - f_r) tan(theta) + f_c
    return f_t >= (weight - f_r) * std::tan(friction_angle) + f_c;
  }
  // eq. (fission): sqrt(f_t^2 + (f_r - m g)^2) >= f_c
  return std::sqrt(f_t * f_t + (f_r - weight) * (f_r - weight)) >= f_c;
}

double brute_force_failure_spin(double latitude, double bond, double friction_angle,
                                const BruteForceBody& body) {
  const double rate = std::sqrt(body.mu / std::pow(body.radius, 3));
  double lo = 0.0;
  double hi = 1e4;
  if (!fails_dimensional(hi * rate, latitude, bond, friction_angle, body)) {
    return std::numeric_limits<double>::infinity();
  }
  while (hi - lo > 1e-14 * hi) {
    const double mid = 0.5 * (lo + hi);
    (fails_dimensional(mid * rate, latitude, bond, friction_angle, body) ? hi : lo) = mid;
  }
  return hi;
}

bool fails_by_landslide(double latitude, double bond, double friction_angle) {
  const double spin = brute_force_failure_spin(latitude, bond, friction_angle);
  return spin * std::cos(latitude) < 1.0;
}

}  // namespace regolith::testing
