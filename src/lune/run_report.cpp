#include "lune/run_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/angles.hpp"

namespace regolith::lune {

std::string describe_lune(const LuneConfig& c) {
  return fmt::format(
      "lune: {} grains, d = {}..{} m, core R1 = {:.4g} m (floor {:.4g} m pole to pole), "
      "regolith {:.4g} m, d_lambda = {:.4f} deg{}",
      c.grains.count, c.grains.diameter_min, c.grains.diameter_max, c.body.core_radius,
      c.lune().pole_to_pole_length(), c.body.regolith_thickness, radians_to_degrees(c.width_angle),
      std::abs(c.width_angle / auto_width_angle(c.body, c.grains) - 1.0) < 1e-9
          ? " (chosen to fill the layer)"
          : "");
}

std::string describe_body_and_run(const LuneConfig& c) {
  const std::string protocol =
      c.run.spin_up
          ? fmt::format(
                "spin-up from {} to {} Omega_c by {} every {} s{}{}", c.run.spin_up_start,
                c.run.spin_up_end, c.run.spin_up_step, c.run.spin_up_interval,
                c.run.spin_up_beyond_step > 0.0
                    ? fmt::format(", then to {} Omega_c by {} every {} s", c.run.spin_up_beyond_end,
                                  c.run.spin_up_beyond_step, c.run.spin_up_beyond_interval)
                    : "",
                c.run.stop_on_onset ? ", stopping at the failure onset" : "")
          : fmt::format("held at Omega = {:.4g} ({:.3f} Omega_c, omega = {:.4g} rad/s)", c.run.spin,
                        c.run.spin / c.run.critical_spin, c.run.spin * c.body.spin_unit());
  return fmt::format(
      "surface gravity {:.4g} m/s^2, spin unit sqrt(g/R2) = {:.4g} rad/s; Bond number "
      "B = 3 sigma_yy / (4 r rho g) = {:.4g} (sigma_yy = {:.4g} Pa); critical spin Omega_c = "
      "{:.4f} (theory: first failure at B = {:.4g}, theta = {:.2f} deg, {}); run: {}",
      c.body.surface_gravity(), c.body.spin_unit(), c.run.bond, c.run.contact.tensile_strength,
      c.run.critical_spin, c.run.bond, radians_to_degrees(c.run.friction_angle),
      c.run.friction_angle_source, protocol);
}

std::optional<std::string> euler_force_warning(const LuneConfig& c) {
  if (!(c.run.enabled && c.run.spin_up && c.run.euler)) return std::nullopt;
  const double g = c.body.surface_gravity();
  const double rate =
      c.run.spin_up_step * c.run.critical_spin * c.body.spin_unit() / c.run.spin_up_ramp;
  const double euler = c.body.surface_radius() * rate;
  if (!(euler > 0.1 * g)) return std::nullopt;
  return fmt::format(
      "the Euler force of this spin-up (R2 domega/dt = {:.3g} m/s^2 during each {} s ramp) is "
      "{:.3g} times the surface gravity: it shakes the bed at every raise (the paper has no "
      "Euler force; run.euler = false reproduces its physics)",
      euler, c.run.spin_up_ramp, euler / g);
}

std::string progress_text(const LuneProgress& p, bool may_end_early) {
  const char* at_most = may_end_early ? "at most " : "";
  return fmt::format(
      "[{}/{} {}] t = {:.6g} s (stage {:.4g} / {}{:.4g} s), spin {:.3f} Omega_c, lost {}, "
      "{:.0f} steps/s, ETA {}{:.0f} s",
      p.stage_index + 1, p.stages, p.stage, p.time_s, p.stage_time_s, at_most, p.stage_max_s,
      p.spin_over_critical, p.lost, p.steps_per_s, at_most, p.eta_s);
}

}  // namespace regolith::lune
