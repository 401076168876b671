#include "sphere/central_gravity.hpp"

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::sphere {

CentralGravity::CentralGravity(double g, const Vec3& centre, double reference_radius)
    : g_(g), centre_(centre), reference_radius_(reference_radius) {
  require_positive("central gravity", g, "m/s^2");
  require_positive("central gravity's reference radius", reference_radius, "m");
}

Vec3 CentralGravity::acceleration(const Vec3& x) const {
  const Vec3 d = x - centre_;
  const double r = norm(d);
  if (!(r > 0.0)) return {};  // the centre itself: no direction (a grain cannot be there)
  return (-g_ / r) * d;
}

void CentralGravity::add_forces(const state::ParticleState& s, double /*time*/,
                                dynamics::GrainRange grains, std::vector<Vec3>& force) const {
  for (std::size_t i = grains.begin; i < grains.end; ++i) {
    if (!s.fixed[i]) force[i] += s.mass[i] * acceleration(s.position[i]);
  }
}

double CentralGravity::potential_energy(const state::ParticleState& s, double /*time*/) const {
  double u = 0.0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!s.fixed[i]) u += s.mass[i] * g_ * (norm(s.position[i] - centre_) - reference_radius_);
  }
  return u;
}

std::string CentralGravity::describe() const {
  return fmt::format("central gravity {} m/s^2 toward ({}, {}, {}) m", g_, centre_.x, centre_.y,
                     centre_.z);
}

}  // namespace regolith::sphere
