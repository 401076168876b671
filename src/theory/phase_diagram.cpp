#include "theory/phase_diagram.hpp"

#include <cmath>

#include "theory/failure_criteria.hpp"

namespace regolith::theory {

double complex_line_latitude(double bond) {
  validate_bond(bond);
  return std::atan(bond);
}

double escape_line_bond(double latitude) {
  validate_latitude(latitude);
  const double t = std::tan(latitude);
  return std::sqrt(1.0 + 4.0 * t * t);
}

std::optional<double> escape_latitude(double bond) {
  validate_bond(bond);
  if (bond < 1.0) return std::nullopt;
  return std::atan(std::sqrt(bond * bond - 1.0) / 2.0);
}

}  // namespace regolith::theory
