#include "scenario/rotating_frame.hpp"

#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "core/flat_columns.hpp"
#include "core/input_error.hpp"
#include "core/sin_cos.hpp"
#include "core/vector_clones.hpp"

namespace regolith::scenario {

SpinSchedule SpinSchedule::constant(double omega) {
  return {[omega](double) { return omega; }, [](double) { return 0.0; }};
}

RotatingFrameField::RotatingFrameField(RotatingFrameOptions options, SpinSchedule spin)
    : options_(options), spin_(std::move(spin)) {
  require_positive("reference_radius", options_.reference_radius, "m");
}

namespace {

struct FrameLoop {
  const Vec3* position;
  const Vec3* velocity;
  const double* mass;
  const std::uint8_t* fixed;
  Vec3* force;
  double omega, omega_rate, reference_radius;
  bool centrifugal, coriolis, euler;
};

// The sum of the enabled forces of frame_parts (rotating_frame.hpp) on one grain or on eight, in
// the order the scalar loop summed them, from a total of zero.
template <class T>
[[gnu::always_inline]] inline FrameComponents<T> frame_total(const FrameLoop& a, T m, T x_z, T v_x,
                                                             T v_y, T v_z, T s, T c) {
  const FrameParts<T> p =
      frame_parts(m, x_z, v_x, v_y, v_z, s, c, a.omega, a.omega_rate, a.reference_radius);
  FrameComponents<T> t{0.0 * m, 0.0 * m, 0.0 * m};  // (+0: m is positive)
  auto add = [&t](const FrameComponents<T>& f) {
    t.x = t.x + f.x;
    t.y = t.y + f.y;
    t.z = t.z + f.z;
  };
  if (a.centrifugal) add(p.centrifugal);
  if (a.coriolis) add(p.coriolis);
  if (a.euler) add(p.euler);
  return t;
}

[[gnu::always_inline]] inline void add_frame_force(const FrameLoop& a, std::size_t i) {
  if (a.fixed[i]) return;
  const Vec3& x = a.position[i];
  const Vec3& v = a.velocity[i];
  const auto [s, c] = sin_cos(x.x / a.reference_radius);
  const auto t = frame_total(a, a.mass[i], x.z, v.x, v.y, v.z, s, c);
  // Summed first, then added once: three read-modify-writes of force[i] in a row each waited
  // on the last (the loop's costliest instructions in a profile of the lune).
  a.force[i] += Vec3{t.x, t.y, t.z};
}

// Eight grains at a time over the flat columns (core/flat_columns.hpp): a grain at a time, the
// loop was an eighth of a one-thread step of the paper's lune. A group with a latitude past
// the sine series' range (none in a lune) goes a grain at a time. The loop is in
// frame_force_loop.inc, compiled once per instruction set.
#define REGOLITH_VECTOR_VERSIONED "scenario/frame_force_loop.inc"
#include "core/vector_versions.inc"

}  // namespace

void RotatingFrameField::add_forces(const state::ParticleState& s, double time,
                                    dynamics::GrainRange grains, std::vector<Vec3>& force) const {
  const FrameLoop loop{s.position.data(),
                       s.velocity.data(),
                       s.mass.data(),
                       s.fixed.data(),
                       force.data(),
                       spin_.rate(time),
                       spin_.acceleration(time),
                       options_.reference_radius,
                       options_.centrifugal,
                       options_.coriolis,
                       options_.euler};
  add_frame_forces(loop, grains.begin, grains.end);
}

double RotatingFrameField::potential_energy(const state::ParticleState& s, double time) const {
  if (!options_.centrifugal) return 0.0;
  const double omega = spin_.rate(time);
  double u = 0.0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (s.fixed[i]) continue;
    const double c = sin_cos(s.position[i].x / options_.reference_radius).cos;  // as the forces'
    const double r = options_.reference_radius + s.position[i].z;
    u -= 0.5 * s.mass[i] * r * r * omega * omega * c * c;
  }
  return u;
}

std::string RotatingFrameField::describe() const {
  return fmt::format("rotating frame (R = {} m): centrifugal {}, Coriolis {}, Euler {}",
                     options_.reference_radius, options_.centrifugal ? "on" : "off",
                     options_.coriolis ? "on" : "off", options_.euler ? "on" : "off");
}

}  // namespace regolith::scenario
