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
[[gnu::always_inline]] inline void drift_one(const LeapfrogColumns& c, std::size_t i, double dt) {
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

// drift_grains, eight grains at a time, in one version per instruction set.
#define REGOLITH_VECTOR_VERSIONED "sim/drift_loop.inc"
#include "core/vector_versions.inc"

}  // namespace

bool drift(const LeapfrogColumns& c, std::size_t begin, std::size_t end, double dt,
           const MoveLimits& limits, bool write_ahead) {
  return drift_grains(c, begin, end, dt, limits, write_ahead);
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
