#include "shape/mesh_vtp.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::shape {

std::string mesh_vtp(const Polyhedron& mesh, const std::vector<CellColumn>& cells,
                     const std::string& active) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n  <PolyData>\n";
  out << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfPolys=\"{}\">\n",
                     mesh.vertices.size(), mesh.facets.size());
  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (const Vec3& v : mesh.vertices) out << fmt::format("{:.17g} {:.17g} {:.17g}\n", v.x, v.y, v.z);
  out << "        </DataArray>\n      </Points>\n      <Polys>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& f : mesh.facets) out << fmt::format("{} {} {}\n", f[0], f[1], f[2]);
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n";
  for (std::size_t k = 1; k <= mesh.facets.size(); ++k) out << 3 * k << "\n";
  out << fmt::format("        </DataArray>\n      </Polys>\n      <CellData Scalars=\"{}\">\n",
                     active);
  for (const CellColumn& c : cells) {
    if (c.values.size() != mesh.facets.size())
      throw InputError(fmt::format("cell array '{}' has {} values for {} facets", c.name,
                                   c.values.size(), mesh.facets.size()));
    out << fmt::format("        <DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n",
                       c.name);
    for (const double v : c.values) out << fmt::format("{:.17g}\n", std::isfinite(v) ? v : -1.0);
    out << "        </DataArray>\n";
  }
  out << "      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out.str();
}

}  // namespace regolith::shape
