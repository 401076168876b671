#include "io/contact_table.hpp"

namespace regolith::io {

namespace {

const char* damping_name(contact::NormalDamping d) {
  return d == contact::NormalDamping::constant_restitution ? "constant_restitution"
                                                           : "linear_dashpot";
}

const char* limit_name(contact::LimitForce l) {
  return l == contact::LimitForce::hertz ? "hertz" : "total";
}

const char* lever_name(contact::SlipLever l) {
  return l == contact::SlipLever::radius ? "radius" : "contact_point";
}

}  // namespace

contact::ContactParameters read_contact_table(TomlReader& contact, contact::ContactParameters p) {
  p.youngs_modulus = contact.number("youngs_modulus", p.youngs_modulus);
  p.poisson_ratio = contact.number("poisson_ratio", p.poisson_ratio);
  p.normal_stiffness = contact.number("normal_stiffness", p.normal_stiffness);
  p.damping = contact.choice("damping", damping_name(p.damping),
                             {"linear_dashpot", "constant_restitution"}) == "constant_restitution"
                  ? contact::NormalDamping::constant_restitution
                  : contact::NormalDamping::linear_dashpot;
  p.normal_damping = contact.number("normal_damping", p.normal_damping);
  p.restitution = contact.number("restitution", p.restitution);
  p.tensile_strength = contact.number("tensile_strength", p.tensile_strength);
  p.surface_energy = contact.number("surface_energy", p.surface_energy);
  p.tangential_stiffness = contact.number("tangential_stiffness", p.tangential_stiffness);
  p.tangential_damping = contact.number("tangential_damping", p.tangential_damping);
  p.friction = contact.number("friction", p.friction);
  p.rolling_stiffness = contact.number("rolling_stiffness", p.rolling_stiffness);
  p.rolling_friction = contact.number("rolling_friction", p.rolling_friction);
  p.limit_force =
      contact.choice("limit_force", limit_name(p.limit_force), {"total", "hertz"}) == "hertz"
          ? contact::LimitForce::hertz
          : contact::LimitForce::total;
  p.no_attraction = contact.boolean("no_attraction", p.no_attraction);
  p.slip_lever = contact.choice("slip_lever", lever_name(p.slip_lever),
                                {"contact_point", "radius"}) == "radius"
                     ? contact::SlipLever::radius
                     : contact::SlipLever::contact_point;
  return p;
}

toml::table contact_table(const contact::ContactParameters& p) {
  toml::table t{{"youngs_modulus", p.youngs_modulus},
                {"poisson_ratio", p.poisson_ratio},
                {"normal_stiffness", p.normal_stiffness},
                {"damping", damping_name(p.damping)},
                {"normal_damping", p.normal_damping},
                {"restitution", p.restitution},
                {"tensile_strength", p.tensile_strength},
                {"tangential_stiffness", p.tangential_stiffness},
                {"tangential_damping", p.tangential_damping},
                {"friction", p.friction},
                {"rolling_stiffness", p.rolling_stiffness},
                {"rolling_friction", p.rolling_friction},
                {"limit_force", limit_name(p.limit_force)},
                {"no_attraction", p.no_attraction},
                {"slip_lever", lever_name(p.slip_lever)}};
  // Written only when used: a config resolved before DMT adhesion existed then reads as this
  // version's own, and a run it started resumes (lune/lune_run.cpp compares the two).
  if (p.surface_energy != 0.0) t.insert("surface_energy", p.surface_energy);
  return t;
}

}  // namespace regolith::io
