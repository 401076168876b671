#pragma once

#include <string>

#include "dynamics/external_field.hpp"

// Gravity inside the regolith shell of the paper's test body (its first equation): a monolithic
// core of radius R1 and density rho1 under a shell of bulk density rho2 = phi rho1, so a grain at
// distance r from the centre (R1 <= r <= R2) feels, radially inward,
//   g(r) = (4/3) pi G (R1^3 (rho1 - rho2) / r^2 + r rho2).
// Potential per unit mass (zero at R1): U(r) = A (1/R1 - 1/r) + (B/2)(r^2 - R1^2),
// with A = (4/3) pi G R1^3 (rho1 - rho2) and B = (4/3) pi G rho2.

namespace regolith::scenario {

struct ShellBody {
  double core_radius;       ///< R1 [m]
  double surface_radius;    ///< R2 [m], R2 > R1
  double grain_density;     ///< rho1 [kg/m^3], core and grains
  double filling_fraction;  ///< phi in (0, 1]: shell bulk density phi rho1

  void validate() const;
  double shell_density() const { return filling_fraction * grain_density; }
};

/// [m/s^2] magnitude of the inward gravity at distance r [m] from the centre.
double shell_gravity(const ShellBody& body, double r);

/// [J/kg] potential per unit mass at r, zero at the core surface (dU/dr = g).
double shell_potential(const ShellBody& body, double r);

/// Shell gravity in the lune's mapped frame: z is the height above the core surface, so
/// r = R1 + z, and the force is -m g(r) along z.
class ShellGravityField final : public dynamics::ExternalField {
 public:
  explicit ShellGravityField(const ShellBody& body);
  void add_forces(const state::ParticleState& state, double time, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override;
  double potential_energy(const state::ParticleState& state, double time) const override;
  std::string describe() const override;

 private:
  ShellBody body_;
};

}  // namespace regolith::scenario
