#pragma once

#include <optional>

// The lines of the failure phase diagram (latitude against Bond number, the paper's
// "failure type phase diagram"). The first-failure trace is first_failure() over B.

namespace regolith::theory {

/// Complex line: latitude [rad] where landslide meets fission, atan(B). Independent of friction.
double complex_line_latitude(double bond);

/// Escape line: the Bond number above which a grain fissioned at `latitude` (at that latitude's
/// fission spin) leaves on an unbound orbit, B = sqrt(1 + 4 tan^2(latitude)).
double escape_line_bond(double latitude);

/// Highest latitude [rad] whose fission ejecta escape, atan(sqrt(B^2 - 1) / 2) for B >= 1; none
/// below B = 1. The paper's text gives atan(sqrt((B - 1) / 2)), which contradicts its own
/// inequality except at B = 1 (docs/theory.md).
std::optional<double> escape_latitude(double bond);

}  // namespace regolith::theory
