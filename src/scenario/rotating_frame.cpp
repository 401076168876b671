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

template <class T>
struct Components3 {
  T x, y, z;
};

// The sum of the enabled forces of frame_forces (rotating_frame.hpp) on one grain or on eight
// (T = flat::Double8), from its latitude's sine and cosine: written once for both, so that every
// lane performs frame_forces' operations (0 * v included, as IEEE arithmetic keeps it), in the
// order the scalar loop summed them, from a total of zero.
template <class T>
[[gnu::always_inline]] inline Components3<T> frame_total(const FrameLoop& a, T m, T x_z, T v_x,
                                                         T v_y, T v_z, T s, T c) {
  const T r = a.reference_radius + x_z;
  Components3<T> t{0.0 * m, 0.0 * m, 0.0 * m};  // (+0: m is positive)
  if (a.centrifugal) {                          // m r omega^2 (-s c, 0, c^2)
    const T k = m * r * a.omega * a.omega;
    t.x = t.x + (-s * c) * k;
    t.y = t.y + 0.0 * k;
    t.z = t.z + (c * c) * k;
  }
  if (a.coriolis) {  // -2 m omega (axis x v), axis = (c, 0, s)
    const T k = -2.0 * m * a.omega;
    t.x = t.x + (0.0 * v_z - s * v_y) * k;
    t.y = t.y + (s * v_x - c * v_z) * k;
    t.z = t.z + (c * v_y - 0.0 * v_x) * k;
  }
  if (a.euler) {  // -m domega/dt (axis x r z^)
    const T k = -m * a.omega_rate;
    t.x = t.x + (0.0 * r - s * 0.0) * k;
    t.y = t.y + (s * 0.0 - c * r) * k;
    t.z = t.z + (c * 0.0 - 0.0 * 0.0) * k;
  }
  return t;
}

void add_frame_force(const FrameLoop& a, std::size_t i) {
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
// the sine series' range (none in a lune) goes a grain at a time.
REGOLITH_VECTOR_CLONES void add_frame_forces(const FrameLoop& a, std::size_t begin,
                                             std::size_t end) {
  using namespace flat;
  std::size_t i = begin;
  for (; i + group <= end; i += group) {
    const Components x = components(load(a.position + i));
    const Double8 latitude = x.x / a.reference_radius;
    const Mask8 in_range = (latitude <= sin_cos_series_range) & (latitude >= -sin_cos_series_range);
    bool all_in_range = true;
    for (std::size_t l = 0; l < group; ++l) all_in_range = all_in_range && in_range[l] != 0;
    if (!all_in_range) {
      for (std::size_t k = i; k < i + group; ++k) add_frame_force(a, k);
      continue;
    }
    const Components v = components(load(a.velocity + i));
    const auto [s, c] = sin_cos_series(latitude);
    const auto t = frame_total(a, load8(a.mass + i), x.z, v.x, v.y, v.z, s, c);
    const Flat total = interleave({t.x, t.y, t.z});
    const FlatMask held = spread_mask(byte_mask(a.fixed + i));
    const Flat f = load(a.force + i);
    for (int k = 0; k < 3; ++k)
      store(a.force + i, k, select(held.part[k], f.part[k], f.part[k] + total.part[k]));
  }
  for (; i < end; ++i) add_frame_force(a, i);
}

}  // namespace

void RotatingFrameField::add_forces(const sim::ParticleState& s, double time,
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

double RotatingFrameField::potential_energy(const sim::ParticleState& s, double time) const {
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
