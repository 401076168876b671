#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "state/particle_state.hpp"

// The full sphere's start: grains on concentric spheres about the body's centre, each sphere a
// Fibonacci lattice (points evenly spread, no two closer than the spacing), the spheres
// `spacing * sqrt(2/3)` apart from half a spacing above the core outward (the hexagonal close
// packing's layer distance, as the lune's lattice), the last sphere filled from the equator out.
// Each sphere is turned about the axis by a random angle, so the lattices do not stack in columns.

namespace regolith::sphere {

/// The points of a Fibonacci lattice of `count` points on a sphere of `radius` about the origin,
/// from the north pole (+z) down.
std::vector<Vec3> fibonacci_sphere(std::size_t count, double radius);

/// The least distance between two of `points`, which must come as fibonacci_sphere gives them
/// (ordered by z, a z step of 2 radius / count per point).
double least_spacing(const std::vector<Vec3>& points, double radius);

struct ShellPackingSpec {
  double core_radius = 0.0;   ///< [m]
  std::size_t count = 0;      ///< grains
  double diameter_min = 0.0;  ///< [m]; diameters uniform in [min, max]
  double diameter_max = 0.0;  ///< [m]
  double spacing = 0.0;       ///< [m] least distance between centres, >= diameter_max
  double density = 0.0;       ///< [kg/m^3]
  std::uint64_t seed = 1;     ///< of the sizes and the turns
};

struct ShellPacking {
  state::ParticleState grains;  ///< ids 0..count-1, at rest
  double top = 0.0;             ///< [m] highest grain top above the core's surface
};

/// InputError for a spec that cannot be packed (a spacing below the largest diameter, grains
/// as large as the core).
ShellPacking shell_packing(const ShellPackingSpec& spec);

}  // namespace regolith::sphere
