#pragma once

#include <string>
#include <utility>
#include <vector>

#include "shape/polyhedron.hpp"

// A triangle mesh with per-facet values as VTK XML PolyData (.vtp, ASCII): ParaView and VTK
// read it as is. Cell arrays are Float64 written with 17 significant digits, so a value reads
// back exactly; a non-finite value (a facet that does not fail) is written as -1 and the
// array's name says so.

namespace regolith::shape {

struct CellColumn {
  std::string name;  ///< with its unit, e.g. "slope_deg"
  std::vector<double> values;  ///< one per facet
};

/// The .vtp text; `active` names the array ParaView colours by at first.
std::string mesh_vtp(const Polyhedron& mesh, const std::vector<CellColumn>& cells,
                     const std::string& active);

}  // namespace regolith::shape
