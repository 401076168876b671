#pragma once

#include <string>

#include "core/vec3.hpp"
#include "dynamics/external_field.hpp"
#include "scenario/rotating_frame.hpp"

// The body's rotating frame in plain Cartesian coordinates, for a scenario that holds the whole
// body: the spin vector is omega(t) a about the unit axis a through `centre`, and a grain of mass
// m at x (d = x - centre) with velocity v feels
//   centrifugal  -m Omega x (Omega x d) = m omega^2 (d - (a . d) a)   (exact at every height)
//   Coriolis     -2 m Omega x v
//   Euler        -m (dOmega/dt) x d
// The centrifugal force has the potential -m omega^2 |d - (a . d) a|^2 / 2 of the current spin;
// while the spin changes, the work the frame does beyond that potential (its explicit change in
// time and the Euler force's work) is booked as supplied, so the ledger's total stays conserved.

namespace regolith::sphere {

struct BodySpinOptions {
  Vec3 centre{};
  Vec3 axis{0.0, 0.0, 1.0};  ///< normalised by the field
  bool centrifugal = true;
  bool coriolis = true;
  bool euler = true;
};

/// omega(t) = min(omega0 + rate t, omega_max) [rad/s]: a linear spin-up that then holds (rate 0:
/// a constant spin). The rate is that of the ramp until it reaches omega_max, then 0.
scenario::SpinSchedule spin_ramp(double omega0, double rate, double omega_max);

class BodySpinField final : public dynamics::ExternalField {
 public:
  /// `changes`: whether the schedule's rate can be other than 0 (the step then books the work).
  BodySpinField(const BodySpinOptions& options, scenario::SpinSchedule spin, bool changes);
  void add_forces(const state::ParticleState& state, double time, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override;
  double potential_energy(const state::ParticleState& state, double time) const override;
  double supplied_power(const state::ParticleState& state, double time) const override;
  bool dissipates() const override { return changes_; }
  std::string describe() const override;

  /// The three forces [N] on one grain (for tests and diagnostics).
  scenario::FrameForces forces(double mass, const Vec3& x, const Vec3& v, double time) const;
  double spin(double time) const { return spin_.rate(time); }

 private:
  /// x's offset from the spin axis [m]: d - (a . d) a, d = x - centre.
  Vec3 from_axis(const Vec3& x) const;
  /// The three forces at spin `omega` [rad/s] changing at `rate` [rad/s^2] (read once per
  /// range of grains: the schedule is two calls through std::function).
  scenario::FrameForces forces_at(double mass, const Vec3& x, const Vec3& v, double omega,
                                  double rate) const;

  BodySpinOptions options_;
  scenario::SpinSchedule spin_;
  bool changes_;
};

}  // namespace regolith::sphere
