#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/vec3.hpp"

// A closed triangulated surface: an asteroid's shape model. Read from Wavefront OBJ (vertices
// `v x y z`, triangles `f i j k`, 1-based or negative indices, `i/t/n` forms accepted), in the
// file's length unit scaled to metres, and checked before anything uses it: every facet a
// triangle of positive area, every edge shared by exactly two facets that run it in opposite
// directions (closed and consistently oriented), the enclosed volume positive (the normals point
// out). Each failure is an InputError naming the file and line, or the facet and edge.

namespace regolith::shape {

using Facet = std::array<std::uint32_t, 3>;  ///< vertex indices, counter-clockwise seen from out

struct Polyhedron {
  std::vector<Vec3> vertices;  ///< [m]
  std::vector<Facet> facets;
  std::string source;          ///< where it came from, for messages
};

/// Reads an OBJ file whose coordinates are in units of `metres_per_unit` (1000 for km) and
/// checks it (check_closed_outward). InputError for anything but vertices, triangles, comments
/// and the OBJ keys that carry no geometry (o, g, s, usemtl, mtllib, vn, vt).
Polyhedron read_obj(const std::filesystem::path& path, double metres_per_unit);

/// The same from text (`source` names it in messages).
Polyhedron parse_obj(const std::string& text, const std::string& source, double metres_per_unit);

/// InputError unless every facet has positive area (above 1e-12 of the largest), every edge
/// has exactly two facets running it in opposite directions, and the signed volume is positive.
void check_closed_outward(const Polyhedron& mesh);

/// Outward unit normal and area [m^2] of facet f.
Vec3 facet_normal(const Polyhedron& mesh, std::size_t f);
double facet_area(const Polyhedron& mesh, std::size_t f);
Vec3 facet_centroid(const Polyhedron& mesh, std::size_t f);

/// Mass properties of the solid at constant density: volume [m^3], centre of mass [m], and
/// the inertia tensor per unit density about the centre of mass [m^5] (multiply by the density
/// for kg m^2), with its principal moments (ascending) and axes (unit columns, right-handed).
struct MassProperties {
  double volume = 0.0;
  Vec3 centroid;
  std::array<std::array<double, 3>, 3> inertia{};  ///< per unit density, about the centroid
  std::array<double, 3> principal_moments{};       ///< ascending
  std::array<Vec3, 3> principal_axes;              ///< axes[k] goes with moments[k]
};
MassProperties mass_properties(const Polyhedron& mesh);

/// The mesh moved so that its centre of mass is at the origin and rotated so that the
/// principal axes are x, y, z in ascending moment: the spin axis (largest moment) is z.
Polyhedron in_principal_frame(const Polyhedron& mesh, const MassProperties& properties);

/// The mesh moved so that its centre of mass is at the origin and rotated so that `pole` (a
/// direction in the model's own coordinates, any length > 0) is z; x is the model's x axis
/// (or, if the pole is along it, y) made perpendicular to the pole. InputError for a zero pole.
Polyhedron in_pole_frame(const Polyhedron& mesh, const MassProperties& properties, Vec3 pole);

}  // namespace regolith::shape
