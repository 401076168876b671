#include "dynamics/external_field.hpp"

#include <fmt/format.h>

namespace regolith::dynamics {

void UniformGravity::add_forces(const sim::ParticleState& state, double /*time*/, GrainRange grains,
                                std::vector<Vec3>& force) const {
  for (std::size_t i = grains.begin; i < grains.end; ++i) {
    if (!state.fixed[i]) force[i] += state.mass[i] * g_;
  }
}

double UniformGravity::potential_energy(const sim::ParticleState& state, double /*time*/) const {
  double u = 0.0;
  for (std::size_t i = 0; i < state.owned; ++i) {
    if (!state.fixed[i]) u -= state.mass[i] * dot(g_, state.position[i]);
  }
  return u;
}

std::string UniformGravity::describe() const {
  return fmt::format("uniform gravity ({}, {}, {}) m/s^2", g_.x, g_.y, g_.z);
}

}  // namespace regolith::dynamics
