#pragma once

#include <functional>
#include <string>

#include "core/sin_cos.hpp"
#include "dynamics/external_field.hpp"

// Forces of the body's rotating frame on grains of the lune, in the mapped frame: x along the
// meridian (northward; latitude delta = x / R), y across the lune (west, so x, y, z is
// right-handed), z up (radial; r = R + z from the centre). The spin axis at latitude delta is
// omega (cos delta, 0, sin delta). For a grain of mass m and velocity v:
//   centrifugal  -m Omega x (Omega x r z^) = m r omega^2 (-sin(delta) cos(delta), 0, cos^2(delta))
//                (the paper's radial m r omega^2 cos^2 and tangential -m r omega^2 cos sin,
//                toward the equator)
//   Coriolis     -2 m Omega x v
//   Euler        -m (dOmega/dt) x r z^ = m r (domega/dt) cos(delta) y^  (westward in a spin-up)
// The paper includes only the centrifugal term; Coriolis and Euler are on by default here
// (switchable), as real rotating-frame physics.

namespace regolith::scenario {

struct RotatingFrameOptions {
  double reference_radius;  ///< R [m]: latitude = x / R, distance from the centre r = R + z
  bool centrifugal = true;
  bool coriolis = true;
  bool euler = true;
};

/// Spin omega(t) [rad/s] and its rate domega/dt [rad/s^2].
struct SpinSchedule {
  std::function<double(double)> rate;
  std::function<double(double)> acceleration;
  static SpinSchedule constant(double omega);
};

/// The three frame forces [N] on one grain (RotatingFrameField's, and for tests and diagnostics).
struct FrameForces {
  Vec3 centrifugal;
  Vec3 coriolis;
  Vec3 euler;
};
template <class T>
struct FrameComponents {
  T x, y, z;
};
template <class T>
struct FrameParts {
  FrameComponents<T> centrifugal, coriolis, euler;
};
/// The three forces' components on one grain, or on eight lanes (T = flat::Double8, in the
/// field's loop), from the latitude's sine s and cosine c: one text for both, so that each lane
/// has the scalar's bits. Each is a factor times a vector, the products written out as Vec3's
/// operators form them (0 * v included: IEEE arithmetic keeps it).
template <class T>
[[gnu::always_inline]] inline FrameParts<T> frame_parts(T m, T x_z, T v_x, T v_y, T v_z, T s, T c,
                                                        double omega, double omega_rate,
                                                        double reference_radius) {
  const T r = reference_radius + x_z;
  const T k_centrifugal = m * r * omega * omega;  // times (-s c, 0, c^2)
  const T k_coriolis = -2.0 * m * omega;          // times axis x v, axis = (c, 0, s)
  const T k_euler = -m * omega_rate;              // times axis x (0, 0, r)
  return {{(-s * c) * k_centrifugal, 0.0 * k_centrifugal, (c * c) * k_centrifugal},
          {(0.0 * v_z - s * v_y) * k_coriolis, (s * v_x - c * v_z) * k_coriolis,
           (c * v_y - 0.0 * v_x) * k_coriolis},
          {(0.0 * r - s * 0.0) * k_euler, (s * 0.0 - c * r) * k_euler,
           (c * 0.0 - 0.0 * 0.0) * k_euler}};
}
inline FrameForces frame_forces(double m, const Vec3& x, const Vec3& v, double omega,
                                double omega_rate, double reference_radius) {
  const auto [s, c] = sin_cos(x.x / reference_radius);  // (core/sin_cos.hpp: not libm's call)
  const FrameParts<double> p =
      frame_parts(m, x.z, v.x, v.y, v.z, s, c, omega, omega_rate, reference_radius);
  return {{p.centrifugal.x, p.centrifugal.y, p.centrifugal.z},
          {p.coriolis.x, p.coriolis.y, p.coriolis.z},
          {p.euler.x, p.euler.y, p.euler.z}};
}

class RotatingFrameField final : public dynamics::ExternalField {
 public:
  RotatingFrameField(RotatingFrameOptions options, SpinSchedule spin);
  void add_forces(const state::ParticleState& state, double time, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override;
  /// Centrifugal potential -m r^2 omega^2 cos^2(delta) / 2 (of the current spin). In the mapped
  /// frame the tangential term is exact only at r = R, so the ledger sees a small remainder of
  /// order (height / R).
  double potential_energy(const state::ParticleState& state, double time) const override;
  std::string describe() const override;

 private:
  RotatingFrameOptions options_;
  SpinSchedule spin_;
};

}  // namespace regolith::scenario
