#pragma once

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

#include "core/vec3.hpp"

// Grain state as a structure of arrays. Indices [0, owned) are the grains this process owns and
// integrates; [owned, size) are ghost copies of grains owned elsewhere (a periodic image or, under
// a future MPI domain decomposition, a neighbouring rank's grain). Ghosts take part in contacts
// but are never integrated; the neighbour search pairs owned grains with owned and ghost grains.

namespace regolith::state {

struct ParticleState {
  std::vector<std::uint64_t> id;        ///< global id, stable across reordering and ranks
  std::vector<Vec3> position;           ///< [m]
  std::vector<Vec3> velocity;           ///< [m/s]
  std::vector<Vec3> angular_velocity;   ///< [rad/s]
  std::vector<Vec3> force;              ///< [N], accumulated each step
  std::vector<Vec3> torque;             ///< [N m]
  std::vector<double> radius;           ///< [m]
  std::vector<double> mass;             ///< [kg]
  std::vector<double> inverse_mass;     ///< [1/kg], 0 for fixed grains
  std::vector<double> inverse_inertia;  ///< [1/(kg m^2)], 0 for fixed grains
  std::vector<std::uint8_t> fixed;      ///< 1: held in place (velocity and spin stay as given)
  std::vector<std::uint16_t> material;  ///< index into the contact material table
  /// A label carried with the grain and written to the outputs; the engine never reads it (the
  /// lune scenario marks the fixed floor and the uppermost layer with it).
  std::vector<std::uint8_t> tag;
  std::size_t owned = 0;
  // For each ghost k (grain owned + k): the owned grain it copies and the shift of its position
  // (a periodic image is its owner moved by a box length).
  std::vector<std::uint32_t> ghost_owner;
  std::vector<Vec3> ghost_shift;

  std::size_t size() const { return id.size(); }

  /// The per-grain columns, in one fixed order (the checkpoint's): the one list that resizing,
  /// ghosts, extraction, permutation, the checkpoint and the memory count walk, so a column
  /// added to the struct is added here once.
  auto columns() {
    return std::tie(id, position, velocity, angular_velocity, force, torque, radius, mass,
                    inverse_mass, inverse_inertia, fixed, material, tag);
  }
  auto columns() const {
    return std::tie(id, position, velocity, angular_velocity, force, torque, radius, mass,
                    inverse_mass, inverse_inertia, fixed, material, tag);
  }
  /// f(column) for each column of columns(), in its order.
  template <class F>
  void for_each_column(F&& f) {
    std::apply([&f](auto&... column) { (f(column), ...); }, columns());
  }
  template <class F>
  void for_each_column(F&& f) const {
    std::apply([&f](const auto&... column) { (f(column), ...); }, columns());
  }

  /// Appends an owned grain (before any ghost). Solid sphere: I = 2/5 m r^2.
  void add_grain(std::uint64_t grain_id, const Vec3& x, const Vec3& v, const Vec3& w, double r,
                 double density, bool is_fixed, std::uint16_t material_index = 0);

  /// Appends a ghost copy of owned grain `owner`, displaced by `shift` [m]; it keeps the
  /// owner's id, so contact histories follow the pair whichever image touches.
  void add_ghost(std::size_t owner, const Vec3& shift);

  /// Drops all ghost copies, leaving the owned grains.
  void clear_ghosts();

  /// Removes the owned grains with remove[i] != 0 (ghosts must have been cleared), keeping the
  /// order of the rest; returns the removed ones as a state of their own.
  ParticleState extract(const std::vector<std::uint8_t>& remove);

  /// Re-orders the owned grains (ghosts must have been cleared): grain k becomes the grain that
  /// was at order[k], every column moved together. `order` must be a permutation of [0, owned).
  void permute(const std::vector<std::uint32_t>& order);

  /// Makes grain i fixed (kinematic, zero velocity and spin) or free. In a running simulation the
  /// neighbour list leaves out pairs of two fixed grains: freeing a grain takes effect with the
  /// next rebuild (Simulation::restore or continue_from makes one).
  void set_fixed(std::size_t i, bool is_fixed);

  /// Bytes the columns hold on the heap (ghosts included).
  std::size_t heap_bytes() const;
};

}  // namespace regolith::state
