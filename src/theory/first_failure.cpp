#include "theory/first_failure.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "theory/failure_criteria.hpp"

namespace regolith::theory {

namespace {

// B = 1 is a point where the whole band 0..45 deg fails at once; a user typing 1 means it.
constexpr double unit_bond_tolerance = 1e-12;

}  // namespace

double landslide_minimum_latitude(double friction_angle) { return pi / 4.0 - friction_angle / 2.0; }

FirstFailure first_failure(double bond, double friction_angle) {
  validate_bond(bond);
  validate_friction_angle(friction_angle);

  const double d_star = landslide_minimum_latitude(friction_angle);
  if (std::abs(bond - 1.0) <= unit_bond_tolerance) {
    return {0.0, pi / 4.0, std::sqrt(2.0), FailureMode::fission};
  }
  if (bond > 1.0) {
    return {0.0, 0.0, std::sqrt(1.0 + bond), FailureMode::fission};
  }
  if (on_complex_line(bond, d_star)) {
    return {d_star, d_star, std::sqrt(1.0 + bond * bond), FailureMode::complex};
  }
  if (bond < std::tan(d_star)) {
    const double s = std::sin(friction_angle);
    const double spin2 = 2.0 * (s + bond * std::cos(friction_angle)) / (1.0 + s);
    return {d_star, d_star, std::sqrt(spin2), FailureMode::landslide};
  }
  const double d = std::atan(bond);
  return {d, d, std::sqrt(1.0 + bond * bond), FailureMode::complex};
}

}  // namespace regolith::theory
