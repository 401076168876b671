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
/// Inline: the field's loop calls it for every free grain at every step, and a call returning
/// three vectors through memory cost as much as the forces.
inline FrameForces frame_forces(double m, const Vec3& x, const Vec3& v, double omega,
                                double omega_rate, double reference_radius) {
  const double latitude = x.x / reference_radius;
  const auto [s, c] = sin_cos(latitude);  // (core/sin_cos.hpp: not libm's call)
  const double r = reference_radius + x.z;
  const Vec3 axis{c, 0.0, s};
  FrameForces f;
  f.centrifugal = m * r * omega * omega * Vec3{-s * c, 0.0, c * c};
  f.coriolis = -2.0 * m * omega * cross(axis, v);
  f.euler = -m * omega_rate * cross(axis, Vec3{0.0, 0.0, r});
  return f;
}

class RotatingFrameField final : public dynamics::ExternalField {
 public:
  RotatingFrameField(RotatingFrameOptions options, SpinSchedule spin);
  void add_forces(const sim::ParticleState& state, double time, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override;
  /// Centrifugal potential -m r^2 omega^2 cos^2(delta) / 2 (of the current spin). In the mapped
  /// frame the tangential term is exact only at r = R, so the ledger sees a small remainder of
  /// order (height / R).
  double potential_energy(const sim::ParticleState& state, double time) const override;
  std::string describe() const override;

 private:
  RotatingFrameOptions options_;
  SpinSchedule spin_;
};

}  // namespace regolith::scenario
