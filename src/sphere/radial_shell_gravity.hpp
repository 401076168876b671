#pragma once

#include <string>

#include "core/vec3.hpp"
#include "dynamics/external_field.hpp"
#include "scenario/shell_gravity.hpp"

// The paper's shell gravity in plain Cartesian coordinates about the body's centre, for a
// scenario that holds the whole body (the full sphere): a grain at x feels -m g(r) x^ with
// r = |x - centre| and g(r) the shell model's (scenario/shell_gravity.hpp). The lune's field is
// the same law in its mapped frame (r = R1 + z).

namespace regolith::sphere {

class RadialShellGravity final : public dynamics::ExternalField {
 public:
  RadialShellGravity(const scenario::ShellBody& body, const Vec3& centre);
  void add_forces(const state::ParticleState& state, double time, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override;
  /// m U(r), zero on the core's surface (scenario::shell_potential).
  double potential_energy(const state::ParticleState& state, double time) const override;
  std::string describe() const override;
  /// [m/s^2] the acceleration it gives a free grain at x.
  Vec3 acceleration(const Vec3& x) const;

 private:
  scenario::ShellBody body_;
  Vec3 centre_;
};

}  // namespace regolith::sphere
