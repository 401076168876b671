#include "io/contact_table.hpp"

#include <array>

#include "contact/law_registry.hpp"

namespace regolith::io {

namespace {

using contact::adhesion_names;
using contact::damping_names;
using contact::jkr_rupture_names;
using contact::limit_names;
using contact::slip_lever_names;

template <class Value, std::size_t N>
Value read_choice(TomlReader& t, const char* key,
                  const std::array<contact::NamedValue<Value>, N>& table, Value fallback) {
  return contact::value_of(
      table, t.choice(key, contact::name_of(table, fallback), contact::names_of(table)));
}

}  // namespace

contact::ContactParameters read_contact_table(TomlReader& contact, contact::ContactParameters p) {
  p.youngs_modulus = contact.number("youngs_modulus", p.youngs_modulus);
  p.poisson_ratio = contact.number("poisson_ratio", p.poisson_ratio);
  p.normal_stiffness = contact.number("normal_stiffness", p.normal_stiffness);
  p.damping = read_choice(contact, "damping", damping_names, p.damping);
  p.normal_damping = contact.number("normal_damping", p.normal_damping);
  p.restitution = contact.number("restitution", p.restitution);
  p.tensile_strength = contact.number("tensile_strength", p.tensile_strength);
  p.surface_energy = contact.number("surface_energy", p.surface_energy);
  p.adhesion = read_choice(contact, "adhesion", adhesion_names, p.adhesion);
  p.jkr_rupture = read_choice(contact, "jkr_rupture", jkr_rupture_names, p.jkr_rupture);
  p.tangential_stiffness = contact.number("tangential_stiffness", p.tangential_stiffness);
  p.tangential_damping = contact.number("tangential_damping", p.tangential_damping);
  p.friction = contact.number("friction", p.friction);
  p.rolling_stiffness = contact.number("rolling_stiffness", p.rolling_stiffness);
  p.rolling_friction = contact.number("rolling_friction", p.rolling_friction);
  p.limit_force = read_choice(contact, "limit_force", limit_names, p.limit_force);
  p.no_attraction = contact.boolean("no_attraction", p.no_attraction);
  p.slip_lever = read_choice(contact, "slip_lever", slip_lever_names, p.slip_lever);
  return p;
}

toml::table contact_table(const contact::ContactParameters& p) {
  toml::table t{{"youngs_modulus", p.youngs_modulus},
                {"poisson_ratio", p.poisson_ratio},
                {"normal_stiffness", p.normal_stiffness},
                {"damping", contact::name_of(damping_names, p.damping)},
                {"normal_damping", p.normal_damping},
                {"restitution", p.restitution},
                {"tensile_strength", p.tensile_strength},
                {"tangential_stiffness", p.tangential_stiffness},
                {"tangential_damping", p.tangential_damping},
                {"friction", p.friction},
                {"rolling_stiffness", p.rolling_stiffness},
                {"rolling_friction", p.rolling_friction},
                {"limit_force", contact::name_of(limit_names, p.limit_force)},
                {"no_attraction", p.no_attraction},
                {"slip_lever", contact::name_of(slip_lever_names, p.slip_lever)}};
  // Written only when used: a config resolved before DMT and JKR adhesion existed then reads as
  // this version's own, and a run it started resumes (lune/lune_run.cpp compares the two).
  if (p.surface_energy != 0.0) t.insert("surface_energy", p.surface_energy);
  if (p.adhesion != contact::Adhesion::dmt)
    t.insert("adhesion", contact::name_of(adhesion_names, p.adhesion));
  if (p.jkr_rupture != contact::JkrRupture::turning_point)
    t.insert("jkr_rupture", contact::name_of(jkr_rupture_names, p.jkr_rupture));
  return t;
}

}  // namespace regolith::io
