#pragma once

#include <cstddef>
#include <cstdint>

#include "contact/contact_tally.hpp"
#include "core/vec3.hpp"

// The force of a frictionless wall on the grains of a block that touch it: Hertz with a normal
// dashpot along the wall's normal n, f = max(0, k_n xi^(3/2) + gamma_n (-v . n)), on every free
// grain whose overlap xi = r - d (d its signed distance from the wall) is positive. Eight grains
// at a time: a grain at a time, with a branch on each grain's overlap, the loop was 4-5 % of a
// step of the benchmark bed and of the paper's lune.

namespace regolith::sim {

/// What the wall's force reads and writes, by grain.
struct WallContactColumns {
  const double* radius;
  const Vec3* velocity;  ///< the predicted end-of-step velocity (the dashpot's)
  const std::uint8_t* fixed;
  const std::uint16_t* material;
  const double* wall_modulus;  ///< grain-wall E* [Pa] by material
  /// k_n [N/m^1.5] of every grain when > 0; otherwise each grain's, (4/3) E* sqrt(r).
  double given_stiffness;
  double damping;    ///< gamma_n [kg/s]
  double time_step;  ///< [s], for the energy the dashpot took
  Vec3* force;
};

/// Adds the wall's force to grains [begin, end), from their signed distances and the wall's
/// normals there (distance[k], normal[k] for grain begin + k, as Wall::signed_distances writes
/// them), and adds to `tally` their elastic energy, the dashpots' loss, their largest overlap
/// ratio and their number, grain after grain in order: a grain at a time gives the same bits.
void add_wall_contacts(const WallContactColumns& columns, std::size_t begin, std::size_t end,
                       const double* distance, const Vec3* normal, contact::ContactTally& tally);

}  // namespace regolith::sim
