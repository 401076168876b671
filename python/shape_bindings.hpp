#pragma once

#include <pybind11/pybind11.h>

namespace regolith {

/// Adds regolith.Shape to the module.
void bind_shape(pybind11::module_& m);

}  // namespace regolith
