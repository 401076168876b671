#include "theory/failure_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace regolith::theory {

namespace {

// cos(pi/2) evaluates to 6e-17 in double precision; below this the grain sits on the spin axis.
constexpr double pole_cosine = 1e-14;

// Relative tolerance for "B equals tan(latitude)": inputs such as B = 1 at 45 deg differ from
// tan(pi/4) by one rounding step and must still count as the complex line.
constexpr double complex_line_tolerance = 1e-12;

}  // namespace

CentrifugalForce centrifugal_force(double spin, double latitude) {
  const double c = std::cos(latitude);
  const double s = std::abs(std::sin(latitude));
  const double w2 = spin * spin;
  return {w2 * c * c, w2 * s * c};
}

bool landslide_criterion_met(double spin, double latitude, double bond, double friction_angle) {
  const auto f = centrifugal_force(spin, latitude);
  if (f.radial >= 1.0) return false;
  return f.tangential >= (1.0 - f.radial) * std::tan(friction_angle) + bond;
}

bool fission_criterion_met(double spin, double latitude, double bond) {
  const auto f = centrifugal_force(spin, latitude);
  if (f.radial < 1.0) return false;
  return std::hypot(f.tangential, f.radial - 1.0) >= bond;
}

bool surface_fails(double spin, double latitude, double bond, double friction_angle) {
  return landslide_criterion_met(spin, latitude, bond, friction_angle) ||
         fission_criterion_met(spin, latitude, bond);
}

double transition_spin(double latitude) {
  const double c = std::cos(latitude);
  if (c <= pole_cosine) return std::numeric_limits<double>::infinity();
  return 1.0 / c;
}

double landslide_spin(double latitude, double bond, double friction_angle) {
  const double d = std::abs(latitude);
  if (std::cos(d) <= pole_cosine) return std::numeric_limits<double>::infinity();
  const double denominator = std::cos(d) * std::sin(d + friction_angle);
  return std::sqrt((std::sin(friction_angle) + bond * std::cos(friction_angle)) / denominator);
}

double fission_spin(double latitude, double bond) {
  const double c = std::cos(latitude);
  if (c <= pole_cosine) return std::numeric_limits<double>::infinity();
  const double s = std::sin(latitude);
  // B >= tan|d| >= |sin d| wherever this branch applies; clamp rounding just below zero.
  const double excess = std::max(0.0, bond * bond - s * s);
  return std::sqrt(1.0 + std::sqrt(excess) / c);
}

bool on_complex_line(double bond, double latitude) {
  const double t = std::tan(std::abs(latitude));
  return std::abs(bond - t) <= complex_line_tolerance * std::max(1.0, bond);
}

FailureSpin failure_spin(double latitude, double bond, double friction_angle) {
  validate_latitude(latitude);
  validate_bond(bond);
  validate_friction_angle(friction_angle);
  if (std::cos(latitude) <= pole_cosine) {
    return {std::numeric_limits<double>::infinity(), FailureMode::none};
  }
  if (on_complex_line(bond, latitude)) {
    return {transition_spin(latitude), FailureMode::complex};
  }
  if (bond < std::tan(std::abs(latitude))) {
    return {landslide_spin(latitude, bond, friction_angle), FailureMode::landslide};
  }
  return {fission_spin(latitude, bond), FailureMode::fission};
}

void validate_bond(double bond) { require_non_negative("bond", bond); }

void validate_friction_angle(double friction_angle) {
  require_open_interval("friction_angle", friction_angle, 0.0, pi / 2.0, "rad");
}

void validate_latitude(double latitude) {
  require_closed_interval("latitude", latitude, -pi / 2.0, pi / 2.0, "rad");
}

}  // namespace regolith::theory
