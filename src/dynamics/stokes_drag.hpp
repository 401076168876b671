#pragma once

#include "dynamics/external_field.hpp"

// A Stokes-like drag that removes the energy released while a packing settles: each free grain
// feels -m v / tau, so its velocity relaxes with the time constant tau whatever its size. It is a
// numerical device of the settling procedure (the paper's), not physics of the asteroid.

namespace regolith::dynamics {

class StokesDrag final : public ExternalField {
 public:
  /// `relaxation_time` tau [s] > 0.
  explicit StokesDrag(double relaxation_time);
  void add_forces(const state::ParticleState& state, double time, GrainRange grains,
                  std::vector<Vec3>& force) const override;
  double potential_energy(const state::ParticleState& /*state*/, double /*time*/) const override {
    return 0.0;
  }
  /// [W] sum of m v^2 / tau over the free grains.
  double dissipated_power(const state::ParticleState& state) const override;
  bool dissipates() const override { return true; }
  std::string describe() const override;
  double relaxation_time() const { return tau_; }

 private:
  double tau_;
};

}  // namespace regolith::dynamics
