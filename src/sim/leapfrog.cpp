#include "sim/leapfrog.hpp"

#include <cstdint>
#include <cstring>
#include <limits>

#include "core/prefetch.hpp"
#include "core/vector_clones.hpp"

namespace regolith::sim {

namespace {

// GCC's generic vectors, as in contact/batch_gather.cpp: one source for the AVX-512, AVX2 and
// SSE2 clones. (Internal helpers, always inlined: no call passes a vector by value.)
#pragma GCC diagnostic ignored "-Wpsabi"
using Double8 = double __attribute__((vector_size(64)));
using Mask8 = std::int64_t __attribute__((vector_size(64)));  // a comparison's lanes: 0 or -1

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

constexpr std::size_t group = 8;  // grains per step of the vector loop: three vectors of a column

// The 24 doubles of eight consecutive grains' vectors, x0 y0 z0 x1 ... z7.
struct Flat {
  Double8 part[3];
};

[[gnu::always_inline]] inline Double8 load8(const double* p) {
  Double8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline Flat load(const Vec3* a) {
  const auto* p = reinterpret_cast<const double*>(a);
  return {{load8(p), load8(p + 8), load8(p + 16)}};
}

[[gnu::always_inline]] inline void store(Vec3* a, int k, Double8 v) {
  std::memcpy(reinterpret_cast<double*>(a) + 8 * k, &v, sizeof v);
}

// Eight grains' scalars, each repeated for its grain's three components.
[[gnu::always_inline]] inline Flat spread(const double* s) {
  const Double8 m = load8(s);
  return {{__builtin_shufflevector(m, m, 0, 0, 0, 1, 1, 1, 2, 2),
           __builtin_shufflevector(m, m, 2, 3, 3, 3, 4, 4, 4, 5),
           __builtin_shufflevector(m, m, 5, 5, 6, 6, 6, 7, 7, 7)}};
}

// A Vec3's three components laid end to end eight times: part k, lane l holds axis (8k + l) % 3.
[[gnu::always_inline]] inline Flat repeated(const double (&axis)[3]) {
  Flat f;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 8; ++l) f.part[k][l] = axis[(8 * k + l) % 3];
  return f;
}

// Whether grain i, drifted to p, crossed the limits: the exact test, for each grain.
bool crosses(const MoveLimits& limits, std::size_t i, const Vec3& p) {
  const double x[] = {p.x, p.y, p.z};
  const double lo[] = {limits.box_lo.x, limits.box_lo.y, limits.box_lo.z};
  const double hi[] = {limits.box_hi.x, limits.box_hi.y, limits.box_hi.z};
  for (int a = 0; a < 3; ++a)
    if (limits.periodic[a] && !(x[a] >= lo[a] && x[a] < hi[a])) return true;
  return limits.positions_at_build != nullptr &&
         norm2(p - limits.positions_at_build[i]) > limits.max_move2;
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
  // (crosses) passes, and some more; where one of its grains fails them, the exact test is run
  // on each. A periodic axis's faces: inside where (x - lo)(hi - x) > 0 (false at x = lo, which
  // is inside, and for NaN); a closed axis's are at infinity. The distance moved: below the
  // limit where each squared component is below a third of it (the sum's two roundings leave
  // room to spare at 3.5).
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const double lo_axes[] = {limits.periodic[0] ? limits.box_lo.x : -infinity,
                            limits.periodic[1] ? limits.box_lo.y : -infinity,
                            limits.periodic[2] ? limits.box_lo.z : -infinity};
  const double hi_axes[] = {limits.periodic[0] ? limits.box_hi.x : infinity,
                            limits.periodic[1] ? limits.box_hi.y : infinity,
                            limits.periodic[2] ? limits.box_hi.z : infinity};
  const Flat lo = repeated(lo_axes);
  const Flat hi = repeated(hi_axes);
  const bool check_moved = limits.positions_at_build != nullptr;
  const Double8 component_bound = Double8{} + limits.max_move2 / 3.5;
  const Double8 zero{};
  Mask8 passed = ~Mask8{};  // lanes whose every grain so far passed the screen
  std::size_t i = begin;
  for (; i + group <= end; i += group) {
    if (write_ahead)
      WriteAhead<Vec3>::at(i, begin, end, c.position, c.velocity, c.angular_velocity,
                           c.drift_velocity, c.drift_angular_velocity);
    const Flat f = load(c.force + i);
    const Flat t = load(c.torque + i);
    const Flat x = load(c.position + i);
    const Flat v = load(c.velocity + i);
    const Flat w = load(c.angular_velocity + i);
    const Flat inverse_mass = spread(c.inverse_mass + i);
    const Flat inverse_inertia = spread(c.inverse_inertia + i);
    for (int k = 0; k < 3; ++k) {
      const Double8 accel = f.part[k] * inverse_mass.part[k];
      const Double8 alpha = t.part[k] * inverse_inertia.part[k];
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
  bool all_passed = true;
  for (int l = 0; l < 8; ++l) all_passed = all_passed && passed[l] != 0;
  bool moves = false;
  for (std::size_t g = all_passed ? i : begin; g < i && !moves; ++g)
    moves = crosses(limits, g, c.position[g]);
  for (; i < end; ++i) {
    if (write_ahead)
      WriteAhead<Vec3>::at(i, begin, end, c.position, c.velocity, c.angular_velocity,
                           c.drift_velocity, c.drift_angular_velocity);
    drift_one(c, i, dt);
    if (crosses(limits, i, c.position[i])) moves = true;
  }
  return moves;
}

REGOLITH_VECTOR_CLONES void closing_kick(const LeapfrogColumns& c, std::size_t begin,
                                         std::size_t end, double dt) {
  const double half = 0.5 * dt;
  std::size_t i = begin;
  for (; i + group <= end; i += group) {
    const Flat f = load(c.force + i);
    const Flat t = load(c.torque + i);
    const Flat v_half = load(c.drift_velocity + i);
    const Flat w_half = load(c.drift_angular_velocity + i);
    const Flat inverse_mass = spread(c.inverse_mass + i);
    const Flat inverse_inertia = spread(c.inverse_inertia + i);
    for (int k = 0; k < 3; ++k) {
      store(c.velocity + i, k, v_half.part[k] + half * (f.part[k] * inverse_mass.part[k]));
      store(c.angular_velocity + i, k,
            w_half.part[k] + half * (t.part[k] * inverse_inertia.part[k]));
    }
  }
  for (; i < end; ++i) {
    c.velocity[i] = c.drift_velocity[i] + half * (c.force[i] * c.inverse_mass[i]);
    c.angular_velocity[i] =
        c.drift_angular_velocity[i] + half * (c.torque[i] * c.inverse_inertia[i]);
  }
}

}  // namespace regolith::sim
