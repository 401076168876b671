#pragma once

#include <pybind11/pybind11.h>

namespace regolith {

/// Adds regolith.Simulation, regolith.Snapshot and regolith.run_lune to the module.
void bind_engine(pybind11::module_& m);

}  // namespace regolith
