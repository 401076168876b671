#include "dynamics/stokes_drag.hpp"

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::dynamics {

StokesDrag::StokesDrag(double relaxation_time) : tau_(relaxation_time) {
  require_positive("drag relaxation time", tau_, "s");
}

void StokesDrag::add_forces(const state::ParticleState& state, double /*time*/, GrainRange grains,
                            std::vector<Vec3>& force) const {
  for (std::size_t i = grains.begin; i < grains.end; ++i) {
    if (!state.fixed[i]) force[i] -= (state.mass[i] / tau_) * state.velocity[i];
  }
}

double StokesDrag::dissipated_power(const state::ParticleState& state) const {
  double power = 0.0;
  for (std::size_t i = 0; i < state.owned; ++i) {
    if (!state.fixed[i]) power += state.mass[i] / tau_ * norm2(state.velocity[i]);
  }
  return power;
}

std::string StokesDrag::describe() const {
  return fmt::format("Stokes-like drag -m v / tau, tau = {:.4g} s", tau_);
}

}  // namespace regolith::dynamics
