#include "lune/stage_plan.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "contact/hertz.hpp"

namespace regolith::lune {

double rest_contact_period(const LuneConfig& c, double gravity) {
  const auto& p = c.settle.contact;
  const double d = c.grains.mean_diameter();
  const double m = c.body.grain_density * c.grains.mean_volume();
  const double k_n =
      p.normal_stiffness > 0.0
          ? p.normal_stiffness
          : contact::hertz_stiffness(contact::effective_modulus(p.youngs_modulus, p.poisson_ratio,
                                                                p.youngs_modulus, p.poisson_ratio),
                                     0.25 * d);
  const double layers = std::max(1.0, c.body.regolith_thickness / d);
  return contact::loaded_contact_period(k_n, m * gravity * layers, 0.5 * m);
}

std::vector<StageSpec> plan_stages(const LuneConfig& c, bool with_run) {
  std::vector<StageSpec> stages;
  const double d = c.grains.mean_diameter();
  const double m = c.body.grain_density * c.grains.mean_volume();
  const auto free_grains = static_cast<double>(c.grains.count);
  const auto& s = c.settle;
  if (c.run.settled.empty()) {
    const std::size_t uniform = s.gravity_stages.size();
    for (std::size_t k = 0; k <= uniform; ++k) {
      StageSpec st;
      st.kind = StageSpec::Kind::settle;
      const bool shell = k == uniform;
      const double g = shell ? c.body.surface_gravity() : s.gravity_stages[k];
      st.gravity = shell ? 0.0 : g;
      st.name = shell ? "settle_shell_gravity" : fmt::format("settle_{:.3g}", g);
      st.close_walls = k == 0;
      st.randomize = k == 0;
      st.flatten = k > 0 && k <= s.flatten_stages;
      st.fix_floor_after = k == 0;
      st.tag_top_after = shell;
      st.random_speed = st.randomize || st.flatten ? s.random_speed * std::sqrt(g * d) : 0.0;
      if (k == 0 || st.flatten) {
        // Grains fall and rearrange: the time unit is the fall across a grain.
        const double tau = std::sqrt(d / g);
        st.drag_time = s.drag_time * tau;
        st.min_time = s.min_stage_time * tau;
        st.max_time = s.max_stage_time * tau;
      } else {
        // The packing only relaxes its springs: the time unit is a loaded contact's period.
        const double period = rest_contact_period(c, g);
        st.drag_time = s.relax_drag_time * period;
        st.min_time = s.relax_min_time * period;
        st.max_time = s.relax_max_time * period;
      }
      if (k == 0) st.min_time = std::max(st.min_time, s.closing_time);
      st.kinetic_threshold = s.kinetic_energy_threshold * free_grains * m * g * d;
      // The fastest impacts: the random speed plus a fall of two largest diameters, or, in the
      // first stage, the fall from the lattice at the drag's terminal speed g tau_drag.
      const double fall = std::sqrt(2.0 * g * 2.0 * c.grains.diameter_max);
      st.max_impact_speed = st.random_speed + (k == 0 ? std::max(fall, g * st.drag_time) : fall);
      if (k == 0 && s.max_impact_speed_first > 0.0) st.max_impact_speed = s.max_impact_speed_first;
      stages.push_back(st);
    }
  }
  if (with_run && c.run.enabled) {
    StageSpec st;
    st.kind = StageSpec::Kind::run;
    st.name = "run";
    st.max_time = c.run.duration;
    st.min_time = c.run.duration;
    st.max_impact_speed = c.run.max_impact_speed;
    stages.push_back(st);
  }
  return stages;
}

std::string stage_kind_name(StageSpec::Kind k) {
  return k == StageSpec::Kind::run ? "run" : "settle";
}

}  // namespace regolith::lune
