#pragma once

#include <string>
#include <vector>

#include "contact/contact_parameters.hpp"
#include "state/particle_state.hpp"

// Automatic time step: a fraction of the shortest contact oscillation the run can meet, from
//   - the Hertz contact time at the largest expected impact speed v,
//     t_H = 2.87 (m*^2 / (R* E*^2 v))^(1/5)  (smallest grains, the shortest),
//   - the small-oscillation period of the stiffest spring: a cohesive contact at rest, where
//     k_n xi0^(3/2) = f_c and the tangent stiffness is (3/2) k_n sqrt(xi0); the tangential and
//     rolling springs; and grain-wall contacts.

namespace regolith::sim {

struct TimeStepChoice {
  double time_step;    ///< [s]
  std::string reason;  ///< which limit set it, with its numbers
};

/// `steps_per_period` points per shortest period (50 keeps Verlet's energy error < 1e-4 of
/// a collision's).
/// With `materials`, the stiffest material pair sets the Hertz limits.
TimeStepChoice choose_time_step(const state::ParticleState& state,
                                const contact::ContactParameters& p,
                                const contact::WallParameters& wall, double max_impact_speed,
                                double steps_per_period = 50.0,
                                const std::vector<contact::GrainMaterial>& materials = {});

}  // namespace regolith::sim
