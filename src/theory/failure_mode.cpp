#include "theory/failure_mode.hpp"

namespace regolith::theory {

std::string_view to_string(FailureMode mode) {
  switch (mode) {
    case FailureMode::none:
      return "none";
    case FailureMode::landslide:
      return "landslide";
    case FailureMode::fission:
      return "fission";
    case FailureMode::complex:
      return "complex";
  }
  return "unknown";
}

}  // namespace regolith::theory
