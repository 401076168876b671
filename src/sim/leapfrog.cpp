#include "sim/leapfrog.hpp"

#include <cstdint>
#include <cstring>
#include <limits>

#include "core/flat_columns.hpp"
#include "core/prefetch.hpp"
#include "core/vector_clones.hpp"

namespace regolith::sim {

namespace {

using namespace flat;

// F/m and torque / I of eight grains from i, for the drift and the kick alike.
struct Accelerations {
  Flat linear, angular;
};
[[gnu::always_inline]] inline Accelerations accelerations(const LeapfrogColumns& c, std::size_t i) {
  const Flat f = load(c.force + i);
  const Flat t = load(c.torque + i);
  const Flat inverse_mass = spread(c.inverse_mass + i);
  const Flat inverse_inertia = spread(c.inverse_inertia + i);
  Accelerations a;
  for (int k = 0; k < 3; ++k) {
    a.linear.part[k] = f.part[k] * inverse_mass.part[k];
    a.angular.part[k] = t.part[k] * inverse_inertia.part[k];
  }
  return a;
}

// A grain at a time, as the vector loop computes each component: the loop's end.
void drift_one(const LeapfrogColumns& c, std::size_t i, double dt) {
  const double half = 0.5 * dt;
  const Vec3 accel = c.force[i] * c.inverse_mass[i];
  const Vec3 alpha = c.torque[i] * c.inverse_inertia[i];
  const Vec3 v_half = c.velocity[i] + half * accel;
  const Vec3 w_half = c.angular_velocity[i] + half * alpha;
  c.position[i] = c.position[i] + dt * v_half;
  c.drift_velocity[i] = v_half;
  c.drift_angular_velocity[i] = w_half;
  c.velocity[i] = v_half + half * accel;
  c.angular_velocity[i] = w_half + half * alpha;
}

}  // namespace

REGOLITH_VECTOR_CLONES bool drift(const LeapfrogColumns& c, std::size_t begin, std::size_t end,
                                  double dt, const MoveLimits& limits, bool write_ahead) {
  const double half = 0.5 * dt;
  // The vector loop only screens the grains, with tests that pass every grain the exact test
  // (MoveLimits::crossed) passes, and some more; where one of its grains fails them, the exact test
  // is run on each. A periodic axis's faces: inside where (x - lo)(hi - x) > 0 (false at x = lo,
  // which is inside, and for NaN); a closed axis's are at infinity. The distance moved: below the
  // limit where each squared component is below a third of it (the sum's two roundings leave
  // room to spare at 3.5).
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const Flat lo = repeated({limits.periodic[0] ? limits.box_lo.x : -infinity,
                            limits.periodic[1] ? limits.box_lo.y : -infinity,
                            limits.periodic[2] ? limits.box_lo.z : -infinity});
  const Flat hi = repeated({limits.periodic[0] ? limits.box_hi.x : infinity,
                            limits.periodic[1] ? limits.box_hi.y : infinity,
                            limits.periodic[2] ? limits.box_hi.z : infinity});
  const bool check_moved = limits.positions_at_build != nullptr;
  const Double8 component_bound = Double8{} + limits.max_move2 / 3.5;
  const Double8 zero{};
  Mask8 passed = ~Mask8{};  // lanes whose every grain so far passed the screen
  std::size_t i = begin;
  for (; i + group <= end; i += group) {
    if (write_ahead)
      WriteAhead<Vec3>::at(i, begin, end, c.position, c.velocity, c.angular_velocity,
                           c.drift_velocity, c.drift_angular_velocity);
    const Accelerations a = accelerations(c, i);
    const Flat x = load(c.position + i);
    const Flat v = load(c.velocity + i);
    const Flat w = load(c.angular_velocity + i);
    for (int k = 0; k < 3; ++k) {
      const Double8 accel = a.linear.part[k];
      const Double8 alpha = a.angular.part[k];
      const Double8 v_half = v.part[k] + half * accel;
      const Double8 w_half = w.part[k] + half * alpha;
      const Double8 p = x.part[k] + dt * v_half;
      store(c.position + i, k, p);
      store(c.drift_velocity + i, k, v_half);
      store(c.drift_angular_velocity + i, k, w_half);
      store(c.velocity + i, k, v_half + half * accel);
      store(c.angular_velocity + i, k, w_half + half * alpha);
      passed &= (p - lo.part[k]) * (hi.part[k] - p) > zero;
      if (check_moved) {
        const Double8 d = p - load(limits.positions_at_build + i).part[k];
        passed &= d * d < component_bound;
      }
    }
  }
  bool moves = false;
  for (std::size_t g = all_set(passed) ? i : begin; g < i && !moves; ++g)
    moves = limits.crossed(g, c.position[g]);
  for (; i < end; ++i) {
    if (write_ahead)
      WriteAhead<Vec3>::at(i, begin, end, c.position, c.velocity, c.angular_velocity,
                           c.drift_velocity, c.drift_angular_velocity);
    drift_one(c, i, dt);
    if (limits.crossed(i, c.position[i])) moves = true;
  }
  return moves;
}

REGOLITH_VECTOR_CLONES void closing_kick(const LeapfrogColumns& c, std::size_t begin,
                                         std::size_t end, double dt) {
  const double half = 0.5 * dt;
  std::size_t i = begin;
  for (; i + group <= end; i += group) {
    const Accelerations a = accelerations(c, i);
    const Flat v_half = load(c.drift_velocity + i);
    const Flat w_half = load(c.drift_angular_velocity + i);
    for (int k = 0; k < 3; ++k) {
      store(c.velocity + i, k, v_half.part[k] + half * a.linear.part[k]);
      store(c.angular_velocity + i, k, w_half.part[k] + half * a.angular.part[k]);
    }
  }
  for (; i < end; ++i) {
    c.velocity[i] = c.drift_velocity[i] + half * (c.force[i] * c.inverse_mass[i]);
    c.angular_velocity[i] =
        c.drift_angular_velocity[i] + half * (c.torque[i] * c.inverse_inertia[i]);
  }
}

}  // namespace regolith::sim
