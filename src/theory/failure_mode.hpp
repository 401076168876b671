#pragma once

#include <string_view>

namespace regolith::theory {

/// How a patch of surface regolith fails as the spin rises past its failure spin.
enum class FailureMode {
  none,       ///< never fails at any spin (the poles)
  landslide,  ///< Coulomb sliding while the effective weight still points down (f_r < m g)
  fission,    ///< tensile failure once the centrifugal pull exceeds gravity (f_r >= m g)
  complex,    ///< on the line B = tan(latitude), where both criteria are met at the same spin
};

std::string_view to_string(FailureMode mode);

}  // namespace regolith::theory
