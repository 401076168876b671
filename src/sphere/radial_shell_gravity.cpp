#include "sphere/radial_shell_gravity.hpp"

#include <fmt/format.h>

namespace regolith::sphere {

RadialShellGravity::RadialShellGravity(const scenario::ShellBody& body, const Vec3& centre)
    : body_(body), centre_(centre) {
  body_.validate();
}

Vec3 RadialShellGravity::acceleration(const Vec3& x) const {
  const Vec3 d = x - centre_;
  const double r = norm(d);
  if (!(r > 0.0)) return {};  // the centre itself: no direction (a grain cannot be there)
  return (-scenario::shell_gravity(body_, r) / r) * d;
}

void RadialShellGravity::add_forces(const state::ParticleState& s, double /*time*/,
                                    dynamics::GrainRange grains, std::vector<Vec3>& force) const {
  for (std::size_t i = grains.begin; i < grains.end; ++i) {
    if (!s.fixed[i]) force[i] += s.mass[i] * acceleration(s.position[i]);
  }
}

double RadialShellGravity::potential_energy(const state::ParticleState& s, double /*time*/) const {
  double u = 0.0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!s.fixed[i])
      u += s.mass[i] * scenario::shell_potential(body_, norm(s.position[i] - centre_));
  }
  return u;
}

std::string RadialShellGravity::describe() const {
  return fmt::format(
      "radial shell gravity about ({}, {}, {}) m: core {} m, surface {} m, rho1 {} kg/m^3, phi {}",
      centre_.x, centre_.y, centre_.z, body_.core_radius, body_.surface_radius, body_.grain_density,
      body_.filling_fraction);
}

}  // namespace regolith::sphere
