#pragma once

#include <string>

#include "core/vec3.hpp"
#include "dynamics/external_field.hpp"

// A gravity of constant strength g pointing to the body's centre: -m g x^ with x^ the unit
// vector from `centre` to the grain. The full sphere's settling stages use it where the lune's
// use a uniform gravity (the same pull at every height, strongest first, before the exact shell
// gravity takes over). Its potential m g (r - reference_radius) is zero on the core's surface.

namespace regolith::sphere {

class CentralGravity final : public dynamics::ExternalField {
 public:
  /// g [m/s^2] > 0; reference_radius [m]: where the potential is zero.
  CentralGravity(double g, const Vec3& centre, double reference_radius);
  void add_forces(const state::ParticleState& state, double time, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override;
  double potential_energy(const state::ParticleState& state, double time) const override;
  std::string describe() const override;
  /// [m/s^2] the acceleration it gives a free grain at x.
  Vec3 acceleration(const Vec3& x) const;

 private:
  double g_;
  Vec3 centre_;
  double reference_radius_;
};

}  // namespace regolith::sphere
