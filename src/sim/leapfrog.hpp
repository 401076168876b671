#pragma once

#include <cstddef>

#include "core/vec3.hpp"

// The leapfrog's two loops over the grains: the drift (a half kick, the drift, and the
// end-of-step velocity predicted for the force evaluation) at the start of a step, and the
// closing kick at its end. Written a grain at a time, the compiler kept them scalar (the
// portable build's SSE2, a Vec3's components one by one): a tenth of the benchmark bed's step.
// Here the Vec3 columns are read as flat arrays of doubles, eight grains (24 doubles, three
// vectors) at a time, each grain's inverse mass spread over its three components by a shuffle.
// Every component sees the same operations in the same order as a grain at a time, so the bits
// do not change; the functions are compiled for each instruction set (core/vector_clones.hpp).

namespace regolith::sim {

/// The columns the two kicks and the drift read and write, by grain.
struct LeapfrogColumns {
  Vec3* position;
  Vec3* velocity;          ///< v(t) in; the drift leaves the prediction v*(t+dt), the kick v(t+dt)
  Vec3* angular_velocity;  ///< the same for the spin
  Vec3* drift_velocity;    ///< v(t+dt/2): written by the drift, read by the kick
  Vec3* drift_angular_velocity;
  const Vec3* force;  ///< F(t) for the drift, F(t+dt) for the kick
  const Vec3* torque;
  const double* inverse_mass;     ///< 0 for a fixed grain
  const double* inverse_inertia;  ///< the same
};

/// When a drifted grain asks for a new neighbour list: it has left the box along a periodic
/// axis (it is then wrapped), or it has moved too far from where it was at the list's build.
struct MoveLimits {
  bool periodic[3] = {false, false, false};
  Vec3 box_lo, box_hi;  ///< the box's faces; only those of periodic axes are read
  /// Null: the distance moved is not checked. Otherwise a grain moved too far where the
  /// squared distance from its entry here exceeds max_move2.
  const Vec3* positions_at_build = nullptr;
  double max_move2 = 0.0;  ///< [m^2]

  /// Whether x lies outside the box along a periodic axis (it is then to be wrapped).
  bool outside_box(const Vec3& x) const {
    const double c[] = {x.x, x.y, x.z};
    const double lo[] = {box_lo.x, box_lo.y, box_lo.z};
    const double hi[] = {box_hi.x, box_hi.y, box_hi.z};
    for (int a = 0; a < 3; ++a)
      if (periodic[a] && !(c[a] >= lo[a] && c[a] < hi[a])) return true;
    return false;
  }
  /// Whether grain i, now at x, crossed the limits: out of the box, or moved too far.
  bool crossed(std::size_t i, const Vec3& x) const {
    return outside_box(x) ||
           (positions_at_build != nullptr && norm2(x - positions_at_build[i]) > max_move2);
  }
};

/// Drifts grains [begin, end) by a step dt, from their forces F(t) and velocities v(t):
///   v(t+dt/2) = v(t) + dt/2 F/m,   x(t+dt) = x(t) + dt v(t+dt/2),   v* = v(t+dt/2) + dt/2 F/m,
/// and the same for the spins (torque and inverse inertia). Returns whether any of them crossed
/// `limits` (NaN counts as outside a periodic box, and as not moved too far, as
/// !(lo <= x < hi) and |d|^2 > max say). write_ahead: ask for the grains' lines ahead, for
/// writing (core/prefetch.hpp: a thread's first rows are read by another thread).
bool drift(const LeapfrogColumns& columns, std::size_t begin, std::size_t end, double dt,
           const MoveLimits& limits, bool write_ahead);

/// The closing kick of grains [begin, end): v(t+dt) = v(t+dt/2) + dt/2 F(t+dt)/m, and the same
/// for the spins.
void closing_kick(const LeapfrogColumns& columns, std::size_t begin, std::size_t end, double dt);

}  // namespace regolith::sim
