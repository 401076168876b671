#include "contact/sub_models.hpp"

#include <cmath>

#include <fmt/format.h>

#include "contact/cohesion.hpp"
#include "contact/hertz.hpp"
#include "contact/jkr_adhesion.hpp"
#include "core/constants.hpp"

namespace regolith::contact {

namespace {

bool always(const ContactParameters&) { return true; }

std::optional<StepLimit> hertz_limit(const ContactParameters&, const StepScales& s) {
  const double m = s.effective_mass, e = s.effective_modulus;
  return StepLimit{2.87 * std::pow(m * m / (s.effective_radius * e * e * s.max_impact_speed), 0.2),
                   fmt::format("Hertz contact time at {} m/s", s.max_impact_speed)};
}

// At rest a JKR contact has the contact radius a0 of zero load, where its tangent stiffness is
// (6/5) E* a0, below Hertz's 2 E* a0 at the same radius: the Hertz period at the overlap
// a0^2 / R* is the shorter one. (Near rupture the stiffness grows without bound, as the contact
// snaps apart.)
std::optional<StepLimit> jkr_limit(const ContactParameters& p, const StepScales& s) {
  const double a0 = jkr_rest_contact_radius(s.effective_radius,
                                            jkr_length(p.surface_energy, s.effective_modulus));
  const double xi0 = a0 * a0 / s.effective_radius;
  const double kn = s.normal_stiffness;
  return StepLimit{loaded_contact_period(kn, hertz_force(xi0, kn), s.effective_mass),
                   fmt::format("JKR contact at rest (contact radius {:.3g} m)", a0)};
}

// The paper's pull and DMT's add (cohesion.hpp): one contact at rest under both.
std::optional<StepLimit> pull_limit(const ContactParameters& p, const StepScales& s) {
  const double r = s.radius;
  const double f_c = cohesive_pull(r, r, 0.5 * r, p.tensile_strength, p.surface_energy);
  if (!(f_c > 0.0)) return std::nullopt;
  const double kn = s.normal_stiffness;
  return StepLimit{
      loaded_contact_period(kn, f_c, s.effective_mass),
      fmt::format("cohesive contact at rest (overlap {:.3g} m)", std::pow(f_c / kn, 2.0 / 3.0))};
}

// The contact point moves with translation and spin: for solid spheres its effective mass is
// 2/7 of m* (1/m + r^2/I = 7/(2m) per grain).
std::optional<StepLimit> tangential_limit(const ContactParameters& p, const StepScales& s) {
  if (!(p.tangential_stiffness > 0.0)) return std::nullopt;
  return StepLimit{2.0 * pi * std::sqrt(2.0 / 7.0 * s.effective_mass / p.tangential_stiffness),
                   "tangential spring"};
}

std::optional<StepLimit> rolling_limit(const ContactParameters& p, const StepScales& s) {
  if (!(p.rolling_stiffness > 0.0)) return std::nullopt;
  const double inertia_eff = 0.5 * 0.4 * s.mass * s.radius * s.radius;
  return StepLimit{2.0 * pi * std::sqrt(inertia_eff / p.rolling_stiffness), "rolling spring"};
}

}  // namespace

const std::vector<SubModel>& sub_models() {
  static const std::vector<SubModel> models{
      {Family::normal,
       "hertz",
       "k_n xi^(3/2), k_n = (4/3) E* sqrt(R*)",
       "Hertz (1882), J. reine angew. Math. 92, 156; the paper's normal force",
       {"youngs_modulus", "poisson_ratio", "normal_stiffness"},
       {"hertz"},
       {},
       always,  // JKR's force replaces Hertz's but keeps its stiffness, and its impact time
       hertz_limit},
      {Family::cohesion,
       "jkr",
       "(4/3) E* a^3 / R* - 4 E* c a^(3/2) of the contact radius a, holding into tension",
       "Johnson, Kendall & Roberts (1971), Proc. R. Soc. Lond. A 324, 301; rupture at the end "
       "of the equilibrium branch: Thornton & Ning (1998), Powder Technol. 99, 154",
       {"surface_energy", "adhesion", "jkr_rupture"},
       {"hertz", "cohesion", "dissipated_adhesion"},
       {{"contact radius a", "m", 1, false}},
       [](const ContactParameters& p) { return p.jkr(); },
       jkr_limit},
      {Family::cohesion,
       "tensile_pull",
       "-2 pi r_i^2 r_j^2 / (r_i^2 + r_j^2) sigma_yy while the grains overlap",
       "Sanchez & Scheeres, Cohesive regolith on fast rotating asteroids (the paper's cohesion)",
       {"tensile_strength"},
       {"cohesion"},
       {},
       [](const ContactParameters& p) { return p.tensile_strength != 0.0; },
       pull_limit},
      {Family::cohesion,
       "dmt",
       "-4 pi gamma R* while the grains overlap",
       "Derjaguin, Muller & Toporov (1975), J. Colloid Interface Sci. 53, 314",
       {"surface_energy", "adhesion"},
       {"cohesion"},
       {},
       [](const ContactParameters& p) { return p.surface_energy != 0.0 && !p.jkr(); },
       pull_limit},
      {Family::damping,
       "linear_dashpot",
       "gamma_n dxi/dt, gamma_n constant",
       "Sanchez & Scheeres, Cohesive regolith on fast rotating asteroids (the paper's dashpot)",
       {"damping", "normal_damping"},
       {"dissipated_normal_damping"},
       {{"the dashpot's power at the last step", "W", 1, false}},
       [](const ContactParameters& p) { return p.damping == NormalDamping::linear_dashpot; },
       nullptr},
      {Family::damping,
       "constant_restitution",
       "alpha sqrt(m* k_n) xi^(1/4) dxi/dt, alpha calibrated for the restitution e",
       "Tsuji, Tanaka & Ishida (1992), Powder Technol. 71, 239 (the form); alpha(e) calibrated "
       "here (normal_damping.cpp)",
       {"damping", "restitution"},
       {"dissipated_normal_damping"},
       {{"the dashpot's power at the last step", "W", 1, false}},
       [](const ContactParameters& p) { return p.damping == NormalDamping::constant_restitution; },
       nullptr},
      {Family::tangential,
       "spring_coulomb",
       "-k_t s - gamma_t v_t, |f_t| <= mu F_lim, s carried in the tangent plane",
       "Cundall & Strack (1979), Geotechnique 29, 47",
       {"tangential_stiffness", "tangential_damping", "friction"},
       {"tangential_spring", "dissipated_tangential_damping", "dissipated_sliding"},
       {{"spring displacement s", "m", 3, true},
        {"the tangential dashpot's power at the last step", "W", 1, false}},
       always,
       tangential_limit},
      {Family::rolling,
       "rolling_spring",
       "-k_r phi, |M| <= mu_r R* F_lim",
       "Iwashita & Oda (1998), J. Eng. Mech. 124, 285; the elastic-plastic spring of Ai et al. "
       "(2011), Powder Technol. 206, 269",
       {"rolling_stiffness", "rolling_friction"},
       {"rolling_spring", "dissipated_rolling"},
       {{"relative rolling rotation phi", "rad", 3, true}},
       always,
       rolling_limit},
  };
  return models;
}

std::vector<const SubModel*> active_sub_models(const ContactParameters& p) {
  std::vector<const SubModel*> on;
  for (const SubModel& m : sub_models()) {
    if (m.active(p)) on.push_back(&m);
  }
  return on;
}

const std::vector<const char*>& law_parameters() {
  // The force of the Coulomb limits, the dashpot's clamp and the spins' lever: how the
  // sub-models are put together (contact_law.hpp).
  static const std::vector<const char*> keys{"limit_force", "no_attraction", "slip_lever"};
  return keys;
}

const char* family_name(Family family) {
  switch (family) {
    case Family::normal:
      return "normal";
    case Family::damping:
      return "damping";
    case Family::cohesion:
      return "cohesion";
    case Family::tangential:
      return "tangential";
    case Family::rolling:
      return "rolling";
  }
  return "?";
}

}  // namespace regolith::contact
