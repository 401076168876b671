#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "state/particle_state.hpp"

// External force fields act on each owned grain: uniform gravity here; the asteroid scenario adds
// shell gravity and the rotating-frame forces. Velocity-dependent fields (Coriolis, drag) see the
// integrator's predicted end-of-step velocities, which keeps the scheme second order.

namespace regolith::dynamics {

/// Owned grains [begin, end): the share of one call of add_forces.
struct GrainRange {
  std::size_t begin;
  std::size_t end;
};

class ExternalField {
 public:
  virtual ~ExternalField() = default;
  /// Adds this field's force [N] on each grain of `grains` (owned ones) to `force`. The
  /// simulation calls it for disjoint ranges from several threads at once, so it writes only
  /// those grains' forces, changes nothing else, and reads no other grain's velocity (a
  /// finished range's grains get their closing kick meanwhile).
  virtual void add_forces(const state::ParticleState& state, double time, GrainRange grains,
                          std::vector<Vec3>& force) const = 0;
  /// [J] potential energy of the owned grains in this field at `time` (0 if it has none).
  virtual double potential_energy(const state::ParticleState& state, double time) const = 0;
  /// [W] power the field removes from the grains (a drag); 0 for conservative fields.
  virtual double dissipated_power(const state::ParticleState& /*state*/) const { return 0.0; }
  /// [W] power a field that changes in time gives the grains beyond its potential's share (a
  /// frame spun up: the spin's work); the ledger books it as supplied. 0 for a steady field.
  virtual double supplied_power(const state::ParticleState& /*state*/, double /*time*/) const {
    return 0.0;
  }
  /// Whether dissipated_power or supplied_power can be other than 0 (the step then reads them
  /// at both ends).
  virtual bool dissipates() const { return false; }
  virtual std::string describe() const = 0;
};

/// Uniform gravity g [m/s^2]: force m g, potential -m g . x.
class UniformGravity final : public ExternalField {
 public:
  explicit UniformGravity(const Vec3& acceleration) : g_(acceleration) {}
  void add_forces(const state::ParticleState& state, double time, GrainRange grains,
                  std::vector<Vec3>& force) const override;
  double potential_energy(const state::ParticleState& state, double time) const override;
  std::string describe() const override;
  const Vec3& acceleration() const { return g_; }

 private:
  Vec3 g_;
};

}  // namespace regolith::dynamics
