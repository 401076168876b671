#include "sim/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "contact/hertz.hpp"
#include "contact/sub_models.hpp"
#include "core/input_error.hpp"

namespace regolith::sim {

TimeStepChoice choose_time_step(const state::ParticleState& state,
                                const contact::ContactParameters& p,
                                const contact::WallParameters& wall, double max_impact_speed,
                                double steps_per_period,
                                const std::vector<contact::GrainMaterial>& given_materials) {
  require_positive("max_impact_speed", max_impact_speed, "m/s");
  double r = std::numeric_limits<double>::max();
  double m = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < state.owned; ++i) {
    r = std::min(r, state.radius[i]);
    m = std::min(m, state.mass[i]);
  }
  if (state.owned == 0) return {1e-4, "no grains: 1e-4 s"};

  // The smallest grains against each other give the shortest contacts.
  const double r_eff = 0.5 * r;
  const double m_eff = 0.5 * m;
  std::vector<contact::GrainMaterial> materials = given_materials;
  if (materials.empty()) materials.push_back({p.youngs_modulus, p.poisson_ratio});
  double e_star = 0.0;
  double e_wall = 0.0;
  for (const auto& a : materials) {
    for (const auto& b : materials) {
      e_star = std::max(e_star, contact::effective_modulus(a.youngs_modulus, a.poisson_ratio,
                                                           b.youngs_modulus, b.poisson_ratio));
    }
    e_wall = std::max(e_wall, contact::effective_modulus(a.youngs_modulus, a.poisson_ratio,
                                                         wall.youngs_modulus, wall.poisson_ratio));
  }
  contact::StepScales scales;
  scales.radius = r;
  scales.mass = m;
  scales.effective_radius = r_eff;
  scales.effective_mass = m_eff;
  scales.normal_stiffness =
      p.normal_stiffness > 0.0 ? p.normal_stiffness : contact::hertz_stiffness(e_star, r_eff);
  // Express the Hertz time through k_n so it also holds when k_n is given directly:
  // E* = 3 k_n / (4 sqrt(R*)).
  scales.effective_modulus = 3.0 * scales.normal_stiffness / (4.0 * std::sqrt(r_eff));
  scales.max_impact_speed = max_impact_speed;
  std::vector<contact::StepLimit> limits;
  for (const contact::SubModel* model : contact::active_sub_models(p)) {
    if (!model->step_limit) continue;
    if (auto limit = model->step_limit(p, scales)) limits.push_back(std::move(*limit));
  }
  {
    const double kw =
        wall.normal_stiffness > 0.0 ? wall.normal_stiffness : contact::hertz_stiffness(e_wall, r);
    const double e_w = 3.0 * kw / (4.0 * std::sqrt(r));
    limits.push_back({2.87 * std::pow(m * m / (r * e_w * e_w * max_impact_speed), 0.2),
                      fmt::format("grain-wall Hertz contact time at {} m/s", max_impact_speed)});
  }
  const auto shortest = std::min_element(
      limits.begin(), limits.end(),
      [](const contact::StepLimit& a, const contact::StepLimit& b) { return a.period < b.period; });
  const double dt = shortest->period / steps_per_period;
  return {dt, fmt::format("{:.4g} s = 1/{:g} of the {} ({:.4g} s)", dt, steps_per_period,
                          shortest->what, shortest->period)};
}

}  // namespace regolith::sim
