#include "sim/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "contact/cohesion.hpp"
#include "contact/hertz.hpp"
#include "contact/jkr_adhesion.hpp"
#include "core/constants.hpp"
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
  const double kn =
      p.normal_stiffness > 0.0 ? p.normal_stiffness : contact::hertz_stiffness(e_star, r_eff);
  // Express the Hertz time through k_n so it also holds when k_n is given directly:
  // E* = 3 k_n / (4 sqrt(R*)).
  const double e_from_kn = 3.0 * kn / (4.0 * std::sqrt(r_eff));
  struct Limit {
    double period;
    std::string what;
  };
  std::vector<Limit> limits;
  limits.push_back(
      {2.87 * std::pow(m_eff * m_eff / (r_eff * e_from_kn * e_from_kn * max_impact_speed), 0.2),
       fmt::format("Hertz contact time at {} m/s", max_impact_speed)});
  if (p.jkr()) {
    // At rest a JKR contact has the contact radius a0 of zero load, where its tangent stiffness
    // is (6/5) E* a0, below Hertz's 2 E* a0 at the same radius: the Hertz period at the overlap
    // a0^2 / R* is the shorter one. (Near rupture the stiffness grows without bound, as the
    // contact snaps apart.)
    const double a0 =
        contact::jkr_rest_contact_radius(r_eff, contact::jkr_length(p.surface_energy, e_from_kn));
    const double xi0 = a0 * a0 / r_eff;
    limits.push_back({contact::loaded_contact_period(kn, contact::hertz_force(xi0, kn), m_eff),
                      fmt::format("JKR contact at rest (contact radius {:.3g} m)", a0)});
  }
  const double f_c =
      p.jkr() ? 0.0 : contact::cohesive_pull(r, r, 0.5 * r, p.tensile_strength, p.surface_energy);
  if (f_c > 0.0) {
    limits.push_back({contact::loaded_contact_period(kn, f_c, m_eff),
                      fmt::format("cohesive contact at rest (overlap {:.3g} m)",
                                  std::pow(f_c / kn, 2.0 / 3.0))});
  }
  if (p.tangential_stiffness > 0.0) {
    // The contact point moves with translation and spin: for solid spheres its effective mass
    // is 2/7 of m* (1/m + r^2/I = 7/(2m) per grain).
    limits.push_back(
        {2.0 * pi * std::sqrt(2.0 / 7.0 * m_eff / p.tangential_stiffness), "tangential spring"});
  }
  if (p.rolling_stiffness > 0.0) {
    const double inertia_eff = 0.5 * 0.4 * m * r * r;
    limits.push_back({2.0 * pi * std::sqrt(inertia_eff / p.rolling_stiffness), "rolling spring"});
  }
  {
    const double kw =
        wall.normal_stiffness > 0.0 ? wall.normal_stiffness : contact::hertz_stiffness(e_wall, r);
    const double e_w = 3.0 * kw / (4.0 * std::sqrt(r));
    limits.push_back({2.87 * std::pow(m * m / (r * e_w * e_w * max_impact_speed), 0.2),
                      fmt::format("grain-wall Hertz contact time at {} m/s", max_impact_speed)});
  }
  const auto shortest =
      std::min_element(limits.begin(), limits.end(),
                       [](const Limit& a, const Limit& b) { return a.period < b.period; });
  const double dt = shortest->period / steps_per_period;
  return {dt, fmt::format("{:.4g} s = 1/{:g} of the {} ({:.4g} s)", dt, steps_per_period,
                          shortest->what, shortest->period)};
}

}  // namespace regolith::sim
