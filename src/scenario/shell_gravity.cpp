#include "scenario/shell_gravity.hpp"

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace regolith::scenario {

void ShellBody::validate() const {
  require_positive("body.core_radius", core_radius, "m");
  require_positive("body.surface_radius", surface_radius, "m");
  if (!(surface_radius > core_radius)) {
    throw InputError(fmt::format("body.surface_radius = {}: must exceed body.core_radius = {} m",
                                 format_number(surface_radius), format_number(core_radius)));
  }
  require_positive("body.grain_density", grain_density, "kg/m^3");
  require_open_interval("body.filling_fraction", filling_fraction, 0.0, 1.0 + 1e-12);
}

double shell_gravity(const ShellBody& b, double r) {
  const double rho2 = b.shell_density();
  const double r1_cubed = b.core_radius * b.core_radius * b.core_radius;
  return 4.0 / 3.0 * pi * gravitational_constant *
         (r1_cubed * (b.grain_density - rho2) / (r * r) + r * rho2);
}

double shell_potential(const ShellBody& b, double r) {
  const double k = 4.0 / 3.0 * pi * gravitational_constant;
  const double a =
      k * b.core_radius * b.core_radius * b.core_radius * (b.grain_density - b.shell_density());
  const double c = k * b.shell_density();
  return a * (1.0 / b.core_radius - 1.0 / r) + 0.5 * c * (r * r - b.core_radius * b.core_radius);
}

ShellGravityField::ShellGravityField(const ShellBody& body) : body_(body) { body_.validate(); }

void ShellGravityField::add_forces(const state::ParticleState& s, double /*time*/,
                                   dynamics::GrainRange grains, std::vector<Vec3>& force) const {
  for (std::size_t i = grains.begin; i < grains.end; ++i) {
    if (s.fixed[i]) continue;
    force[i].z -= s.mass[i] * shell_gravity(body_, body_.core_radius + s.position[i].z);
  }
}

double ShellGravityField::potential_energy(const state::ParticleState& s, double /*time*/) const {
  double u = 0.0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!s.fixed[i]) u += s.mass[i] * shell_potential(body_, body_.core_radius + s.position[i].z);
  }
  return u;
}

std::string ShellGravityField::describe() const {
  return fmt::format("shell gravity: core {} m, surface {} m, rho1 {} kg/m^3, phi {}",
                     body_.core_radius, body_.surface_radius, body_.grain_density,
                     body_.filling_fraction);
}

}  // namespace regolith::scenario
