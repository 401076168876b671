#include "lune/lune_config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "core/angles.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "io/contact_table.hpp"
#include "io/input_file.hpp"
#include "io/toml_reader.hpp"
#include "lune/scenario.hpp"
#include "lune/sphere_scenario.hpp"
#include "scenario/dem_bond_number.hpp"
#include "theory/first_failure.hpp"

namespace regolith::lune {

scenario::ShellBody BodyConfig::shell() const {
  return {core_radius, surface_radius(), grain_density, filling_fraction};
}

double BodyConfig::surface_gravity() const {
  return scenario::shell_gravity(shell(), surface_radius());
}

double BodyConfig::spin_unit() const { return std::sqrt(surface_gravity() / surface_radius()); }

double GrainsConfig::mean_volume() const {
  const double a = diameter_min, b = diameter_max;
  const double mean_cube = b > a ? (b * b * b * b - a * a * a * a) / (4.0 * (b - a)) : a * a * a;
  return pi / 6.0 * mean_cube;
}

double auto_width_angle(const BodyConfig& body, const GrainsConfig& grains) {
  const double r1 = body.core_radius, h = body.regolith_thickness;
  const double volume = static_cast<double>(grains.count) * grains.mean_volume();
  return volume / (body.filling_fraction * 2.0 * r1 * (r1 * h + 0.5 * h * h));
}

namespace {

using io::TomlReader;

std::string at(TomlReader& t, std::string_view key) { return t.where(key) + t.key_path(key); }

double positive(TomlReader& t, std::string_view key, double fallback, std::string_view unit) {
  const double v = t.number(key, fallback);
  require_positive(at(t, key), v, unit);
  return v;
}

std::size_t count(TomlReader& t, std::string_view key, std::size_t fallback, std::size_t lo) {
  const double v = t.number(key, static_cast<double>(fallback));
  if (!(v >= static_cast<double>(lo)) || v != std::floor(v) || v > 1e12) {
    throw InputError(
        fmt::format("{} = {}: must be a whole number >= {}", at(t, key), format_number(v), lo));
  }
  return static_cast<std::size_t>(v);
}

// A stage's minimum (>= 0) and maximum (> 0, >= the minimum) duration.
void time_bounds(TomlReader& t, std::string_view min_key, double& lo, std::string_view max_key,
                 double& hi, std::string_view unit) {
  lo = t.number(min_key, lo);
  require_non_negative(at(t, min_key), lo, unit);
  hi = positive(t, max_key, hi, unit);
  if (hi < lo) {
    throw InputError(fmt::format("{}: must be >= {} = {}", at(t, max_key), t.key_path(min_key),
                                 format_number(lo)));
  }
}

contact::ContactParameters settle_contact_defaults() {
  contact::ContactParameters p;
  p.damping = contact::NormalDamping::constant_restitution;
  p.restitution = 0.5;
  return p;  // frictionless and cohesionless, as the paper settles
}

contact::ContactParameters run_contact_defaults() {
  contact::ContactParameters p;
  p.damping = contact::NormalDamping::constant_restitution;
  p.restitution = 0.5;
  p.friction = 0.5;
  p.tangential_stiffness = 100.0;
  // Rolling resistance stands in for the grains' shape, as in the paper, which tuned it until its
  // spheres reached about 35 deg: `regolith calibrate` measures 34.5 +- 2.0 deg (6 seeds) for
  // mu_r = 1 (0.1 gives 22 deg, 0.6 gives 29; docs/lune.md).
  p.rolling_friction = 1.0;
  p.rolling_stiffness = 100.0 * 0.006 * 0.006;  // k_t R*^2 for the mean pair
  return p;
}

std::vector<double> default_gravity_stages(const BodyConfig& body) {
  std::vector<double> stages;
  const double floor = body.surface_gravity();
  // Bounded: the body's gravity is at least ~1e-13 m/s^2 inside the config's ranges.
  for (double g = 9.81; g >= floor && stages.size() < 20; g /= 10.0) stages.push_back(g);
  if (stages.empty()) stages.push_back(9.81);
  return stages;
}

// Each reads its table of `top` into `c` and checks it; the order is the file's, so that an
// error names the first bad key a reader meets.
void read_body(TomlReader& top, LuneConfig& c) {
  TomlReader body = top.table("body");
  c.body.core_radius = positive(body, "core_radius", c.body.core_radius, "m");
  c.body.regolith_thickness = positive(body, "regolith_thickness", c.body.regolith_thickness, "m");
  c.body.grain_density = positive(body, "grain_density", c.body.grain_density, "kg/m^3");
  // Ranges far beyond any asteroid that keep the shell gravity and the stage plan finite.
  require_closed_interval(at(body, "core_radius"), c.body.core_radius, 1e-3, 1e6, "m");
  require_closed_interval(at(body, "regolith_thickness"), c.body.regolith_thickness, 1e-4, 1e4,
                          "m");
  require_closed_interval(at(body, "grain_density"), c.body.grain_density, 1.0, 1e5, "kg/m^3");
  c.body.filling_fraction = body.number("filling_fraction", c.body.filling_fraction);
  require_open_interval(at(body, "filling_fraction"), c.body.filling_fraction, 0.0, 1.0);
  body.finish();
}

void read_grains(TomlReader& top, LuneConfig& c) {
  const bool sphere = c.scenario == "sphere";
  TomlReader grains = top.table("grains");
  // On a sphere nothing else adapts to the layer (the lune's width angle does): 0, the default
  // there, fills it.
  c.grains.count = count(grains, "count", sphere ? 0 : c.grains.count, sphere ? 0 : 1);
  c.grains.diameter_min = positive(grains, "diameter_min", c.grains.diameter_min, "m");
  c.grains.diameter_max = positive(grains, "diameter_max", c.grains.diameter_max, "m");
  if (c.grains.diameter_max < c.grains.diameter_min) {
    throw InputError(fmt::format("{}: must be >= grains.diameter_min = {} m",
                                 at(grains, "diameter_max"), format_number(c.grains.diameter_min)));
  }
  c.grains.seed = count(grains, "seed", c.grains.seed, 0);
  grains.finish();
  if (c.grains.count == 0) {
    // Far past what memory holds (some 300 bytes a grain with its contacts): refused by name
    // before the count is converted.
    const double fill = sphere_fill_volume(c.body) / c.grains.mean_volume();
    if (!(fill <= 1e8)) {
      throw InputError(fmt::format(
          "{}: filling body.regolith_thickness = {} m on a core of {} m takes {:.3g} grains of "
          "these sizes (more than 1e8): give grains.count, larger grains or a thinner shell",
          at(grains, "count"), format_number(c.body.regolith_thickness),
          format_number(c.body.core_radius), fill));
    }
    c.grains.count = sphere_fill_count(c.body, c.grains);
  }
  if (c.grains.diameter_max > 0.5 * c.body.regolith_thickness) {
    throw InputError(fmt::format(
        "{}: grains.diameter_max = {} m is more than half the regolith layer "
        "(body.regolith_thickness = {} m): the layer would be one grain thick",
        c.source, format_number(c.grains.diameter_max), format_number(c.body.regolith_thickness)));
  }
}

void read_lune(TomlReader& top, LuneConfig& c) {
  const bool sphere = c.scenario == "sphere";
  TomlReader lune = top.table("lune");
  if (sphere && lune.has("width_angle_deg")) {
    throw InputError(fmt::format("{}: the lune's width; scenario = \"sphere\" has none",
                                 at(lune, "width_angle_deg")));
  }
  const double width_deg = lune.number("width_angle_deg", 0.0);
  if (width_deg != 0.0)
    require_open_interval(at(lune, "width_angle_deg"), width_deg, 0.0, 180.0, "deg");
  lune.finish();
  c.width_angle = sphere             ? 0.0
                  : width_deg != 0.0 ? degrees_to_radians(width_deg)
                                     : auto_width_angle(c.body, c.grains);
  if (!sphere && !(c.width_angle < pi)) {
    throw InputError(fmt::format(
        "{}: {} grains cannot make a {} m layer on a core of radius {} m even with a lune of "
        "180 deg (they need d_lambda = {} deg): use fewer grains or a thicker layer",
        c.source, c.grains.count, format_number(c.body.regolith_thickness),
        format_number(c.body.core_radius), format_number(radians_to_degrees(c.width_angle))));
  }
  const double equator_width = c.body.core_radius * c.width_angle;
  if (!sphere && equator_width < c.grains.diameter_max) {
    throw InputError(fmt::format(
        "{}: the lune is {} m wide at the equator (d_lambda = {} deg), less than one grain "
        "(grains.diameter_max = {} m): use more grains, a thinner layer or a smaller body",
        c.source, format_number(equator_width), format_number(radians_to_degrees(c.width_angle)),
        format_number(c.grains.diameter_max)));
  }
}

void read_settle(TomlReader& top, LuneConfig& c) {
  TomlReader settle = top.table("settle");
  auto& s = c.settle;
  TomlReader settle_contact = settle.table("contact");
  s.contact = io::read_contact_table(settle_contact, settle_contact_defaults());
  settle_contact.finish();
  s.contact.validate(settle_contact.where() + "settle.contact.");
  if (const toml::node* n = settle.raw("gravity_stages")) {
    const toml::array* list = n->as_array();
    if (!list || list->empty()) {
      throw InputError(fmt::format("{}: must be a non-empty array of gravities [m/s^2]",
                                   at(settle, "gravity_stages")));
    }
    for (const auto& item : *list) {
      const auto g = item.value<double>();
      if (!g || !(*g > 0.0) || !std::isfinite(*g) ||
          (!s.gravity_stages.empty() && !(*g < s.gravity_stages.back()))) {
        throw InputError(
            fmt::format("{}: each entry must be a positive gravity [m/s^2], strictly decreasing",
                        at(settle, "gravity_stages")));
      }
      s.gravity_stages.push_back(*g);
    }
  } else {
    s.gravity_stages = default_gravity_stages(c.body);
  }
  s.flatten_stages = count(settle, "flatten_stages", s.flatten_stages, 0);
  s.lattice_spacing = settle.number("lattice_spacing", s.lattice_spacing);
  require_closed_interval(at(settle, "lattice_spacing"), s.lattice_spacing, 1.0, 10.0,
                          "largest diameters");
  s.random_speed = settle.number("random_speed", s.random_speed);
  require_non_negative(at(settle, "random_speed"), s.random_speed, "sqrt(g d)");
  s.closing_time = positive(settle, "closing_time", s.closing_time, "s");
  s.drag_time = positive(settle, "drag_time", s.drag_time, "sqrt(d/g)");
  s.relax_drag_time = positive(settle, "relax_drag_time", s.relax_drag_time, "contact periods");
  time_bounds(settle, "relax_min_time", s.relax_min_time, "relax_max_time", s.relax_max_time,
              "contact periods");
  s.kinetic_energy_threshold =
      positive(settle, "kinetic_energy_threshold", s.kinetic_energy_threshold, "N m g d");
  time_bounds(settle, "min_stage_time", s.min_stage_time, "max_stage_time", s.max_stage_time,
              "sqrt(d/g)");
  s.floor_layer = settle.number("floor_layer", s.floor_layer);
  require_closed_interval(at(settle, "floor_layer"), s.floor_layer, 0.0, 1.0, "d_min");
  s.max_impact_speed_first = settle.number("max_impact_speed_first", 0.0);
  require_non_negative(at(settle, "max_impact_speed_first"), s.max_impact_speed_first, "m/s");
  settle.finish();
}

// theta for the critical spin: given, measured by regolith calibrate (run.calibration), or the
// paper's 35 deg.
void read_friction_angle(TomlReader& run, LuneConfig& c, const std::filesystem::path& base) {
  auto& r = c.run;
  double theta_deg = run.number("friction_angle_deg", radians_to_degrees(r.friction_angle));
  r.friction_angle_source = run.string("friction_angle_source", "the paper's 35 deg");
  if (const std::string dir = run.string("calibration", ""); !dir.empty()) {
    if (run.has("friction_angle_deg")) {
      throw InputError(fmt::format("{}: give run.calibration or run.friction_angle_deg, not both",
                                   at(run, "calibration")));
    }
    std::filesystem::path file = std::filesystem::path(dir) / "calibration.json";
    if (file.is_relative()) file = base / file;
    std::string text;
    try {
      text = io::read_input_file(file, "calibration", std::size_t{1} << 24);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {} (made by regolith calibrate --out DIR)",
                                   at(run, "calibration"), e.what()));
    }
    try {
      theta_deg = nlohmann::json::parse(text).at("angle_deg").get<double>();
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: {} has no readable angle_deg ({})", at(run, "calibration"),
                                   file.string(), e.what()));
    }
    r.friction_angle_source = fmt::format("measured by regolith calibrate ({})", file.string());
  } else if (run.has("friction_angle_deg") && !run.has("friction_angle_source")) {
    r.friction_angle_source = "given in run.friction_angle_deg";
  }
  require_open_interval(at(run, "friction_angle_deg"), theta_deg, 0.0, 90.0, "deg");
  r.friction_angle = degrees_to_radians(theta_deg);
  r.critical_spin = theory::first_failure(r.bond, r.friction_angle).spin;
}

void read_run(TomlReader& top, LuneConfig& c, const std::filesystem::path& base) {
  TomlReader run = top.table("run");
  auto& r = c.run;
  r.enabled = run.boolean("enabled", r.enabled);
  r.settled = run.string("settled", "");
  TomlReader run_contact = run.table("contact");
  r.contact = io::read_contact_table(run_contact, run_contact_defaults());
  run_contact.finish();
  const bool bond_given = run.has("bond");
  r.bond = run.number("bond", r.bond);
  require_non_negative(at(run, "bond"), r.bond);
  const double mean_radius = 0.5 * c.grains.mean_diameter();
  if (bond_given) {
    const double strength = scenario::tensile_strength_for_bond(
        r.bond, mean_radius, c.body.grain_density, c.body.surface_gravity());
    // A resolved config carries both; they must agree.
    if (run_contact.has("tensile_strength") &&
        std::abs(r.contact.tensile_strength - strength) > 1e-9 * strength) {
      throw InputError(fmt::format(
          "{}: run.bond = {} means tensile_strength = {} Pa, but run.contact.tensile_strength = "
          "{} Pa: give one of them",
          at(run, "bond"), format_number(r.bond), format_number(strength),
          format_number(r.contact.tensile_strength)));
    }
    r.contact.tensile_strength = strength;
  }
  r.contact.validate(run_contact.where() + "run.contact.");
  r.bond = scenario::dem_bond_number(r.contact.tensile_strength, mean_radius, c.body.grain_density,
                                     c.body.surface_gravity());
  read_friction_angle(run, c, base);
  if (run.has("spin") && run.has("spin_over_critical")) {
    throw InputError(fmt::format("{}: give run.spin or run.spin_over_critical, not both",
                                 at(run, "spin_over_critical")));
  }
  r.spin = run.number("spin", r.critical_spin * run.number("spin_over_critical", 0.0));
  require_non_negative(at(run, "spin"), r.spin, "sqrt(g/R)");
  const bool cohesive = r.bond > 0.0;
  r.spin_up = run.boolean("spin_up", r.spin_up);
  r.spin_up_start = run.number("spin_up_start", cohesive ? 0.1 : 0.9);
  require_non_negative(at(run, "spin_up_start"), r.spin_up_start, "Omega_c");
  r.spin_up_step = positive(run, "spin_up_step", r.spin_up_step, "Omega_c");
  r.spin_up_end = run.number("spin_up_end", r.spin_up_end);
  if (r.spin_up_end < r.spin_up_start) {
    throw InputError(fmt::format("{} = {}: must be >= run.spin_up_start = {}",
                                 at(run, "spin_up_end"), format_number(r.spin_up_end),
                                 format_number(r.spin_up_start)));
  }
  r.spin_up_interval = positive(run, "spin_up_interval", cohesive ? 10.0 : 100.0, "s");
  r.spin_up_ramp = run.number("spin_up_ramp", r.spin_up_ramp);
  require_open_interval(at(run, "spin_up_ramp"), r.spin_up_ramp, 0.0, r.spin_up_interval,
                        "s (below run.spin_up_interval)");
  r.spin_up_beyond_step = run.number("spin_up_beyond_step", r.spin_up_beyond_step);
  require_non_negative(at(run, "spin_up_beyond_step"), r.spin_up_beyond_step, "Omega_c");
  r.spin_up_beyond_interval =
      positive(run, "spin_up_beyond_interval", r.spin_up_interval, "s");
  r.spin_up_beyond_end = run.number("spin_up_beyond_end", r.spin_up_beyond_end);
  if (r.spin_up_beyond_step > 0.0) {
    require_open_interval(at(run, "spin_up_ramp"), r.spin_up_ramp, 0.0,
                          r.spin_up_beyond_interval, "s (below run.spin_up_beyond_interval)");
    if (!(r.spin_up_beyond_end > r.spin_up_end)) {
      throw InputError(fmt::format("{} = {}: must be above run.spin_up_end = {}",
                                   at(run, "spin_up_beyond_end"),
                                   format_number(r.spin_up_beyond_end),
                                   format_number(r.spin_up_end)));
    }
  }
  r.stop_on_onset = run.boolean("stop_on_onset", r.stop_on_onset);
  r.stop_on_rise = run.boolean("stop_on_rise", r.stop_on_rise);
  r.onset_displacement =
      positive(run, "onset_displacement", r.onset_displacement, "mean diameters");
  r.onset_rising_intervals = count(run, "onset_rising_intervals", r.onset_rising_intervals, 1);
  r.onset_rise = run.number("onset_rise", r.onset_rise);
  require_non_negative(at(run, "onset_rise"), r.onset_rise, "mean diameters");
  r.duration = positive(run, "duration", r.duration, "s");
  r.centrifugal = run.boolean("centrifugal", r.centrifugal);
  r.coriolis = run.boolean("coriolis", r.coriolis);
  r.euler = run.boolean("euler", r.euler);
  r.escape_height = run.number("escape_height", 0.5 * c.body.core_radius);
  require_positive(at(run, "escape_height"), r.escape_height, "m");
  const double escape_speed = std::sqrt(2.0 * c.body.surface_gravity() * c.body.surface_radius());
  r.max_impact_speed = run.number("max_impact_speed", escape_speed);
  require_positive(at(run, "max_impact_speed"), r.max_impact_speed, "m/s");
  r.steps_per_contact = run.number("steps_per_contact", r.steps_per_contact);
  if (!(r.steps_per_contact >= 4.0)) {
    throw InputError(fmt::format("{} = {}: must be at least 4 (time steps per shortest contact "
                                 "period)",
                                 at(run, "steps_per_contact"), format_number(r.steps_per_contact)));
  }
  run.finish();
}

void read_output(TomlReader& top, LuneConfig& c) {
  TomlReader output = top.table("output");
  auto& o = c.output;
  o.snapshot_interval = positive(output, "snapshot_interval", o.snapshot_interval, "s");
  o.profile_interval = positive(output, "profile_interval", o.profile_interval, "s");
  o.energy_every = count(output, "energy_every", o.energy_every, 1);
  o.checkpoint_interval = positive(output, "checkpoint_interval", o.checkpoint_interval, "s");
  o.checkpoint_wall_interval =
      positive(output, "checkpoint_wall_interval", o.checkpoint_wall_interval, "s");
  o.keep_checkpoints = count(output, "keep_checkpoints", o.keep_checkpoints, 1);
  output.finish();
}

LuneConfig read(const toml::table& root, const std::string& source,
                const std::filesystem::path& base) {
  LuneConfig c;
  c.source = source;
  c.base_directory = base;
  TomlReader top(root, "", source);
  c.scenario = top.string("scenario", c.scenario);
  const auto& names = scenario_names();
  if (std::find(names.begin(), names.end(), c.scenario) == names.end()) {
    throw InputError(fmt::format("{} = \"{}\": not a scenario (one of {})", at(top, "scenario"),
                                 c.scenario, fmt::join(names, ", ")));
  }
  read_body(top, c);
  read_grains(top, c);
  read_lune(top, c);
  read_settle(top, c);
  read_run(top, c, base);
  read_output(top, c);
  top.finish();
  return c;
}

}  // namespace

LuneConfig parse_lune_config(const std::string& text, const std::string& source,
                             const std::filesystem::path& base_directory) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: {}", source, e.source().begin.line, e.description()));
  }
  return read(root, source, base_directory);
}

toml::table read_config_file(const std::filesystem::path& path, std::string* text_out) {
  const std::string text = io::read_input_file(path, "config", std::size_t{1} << 24);
  toml::table root;
  try {
    root = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(
        fmt::format("{}:{}: {}", path.string(), e.source().begin.line, e.description()));
  }
  // An empty file would otherwise run the full 5000-grain default for hours.
  if (root.empty()) {
    throw InputError(fmt::format(
        "{}: nothing configured (the file has no keys); for the paper's default lune give "
        "examples/lune/paper_lune.toml (or regolith reproduce --scale paper)",
        path.string()));
  }
  if (text_out) *text_out = text;
  return root;
}

LuneConfig load_lune_config(const std::filesystem::path& path) {
  return read(read_config_file(path), path.string(), path.parent_path());
}

namespace {

void flatten(const toml::table& table, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  for (const auto& [key, node] : table) {
    const std::string name = prefix.empty() ? std::string(key.str())
                                            : fmt::format("{}.{}", prefix, key.str());
    if (const toml::table* sub = node.as_table()) {
      flatten(*sub, name, out);
    } else {
      std::ostringstream text;
      node.visit([&](const auto& value) { text << value; });
      out[name] = text.str();
    }
  }
}

}  // namespace

std::vector<ConfigChange> changed_keys(const std::string& before, const std::string& after) {
  std::map<std::string, std::string> a, b;
  flatten(toml::parse(before), "", a);
  flatten(toml::parse(after), "", b);
  std::vector<ConfigChange> changes;
  for (const auto& [key, value] : a) {
    const auto it = b.find(key);
    if (it == b.end()) {
      changes.push_back({key, value, "(absent)"});
    } else if (it->second != value) {
      changes.push_back({key, value, it->second});
    }
  }
  for (const auto& [key, value] : b) {
    if (!a.count(key)) changes.push_back({key, "(absent)", value});
  }
  return changes;
}

std::string resolved_toml(const LuneConfig& c) {
  toml::array stages;
  for (double g : c.settle.gravity_stages) stages.push_back(g);
  toml::table settle_contact = io::contact_table(c.settle.contact);
  toml::table run_contact = io::contact_table(c.run.contact);
  toml::table root{
      {"body", toml::table{{"core_radius", c.body.core_radius},
                           {"regolith_thickness", c.body.regolith_thickness},
                           {"grain_density", c.body.grain_density},
                           {"filling_fraction", c.body.filling_fraction}}},
      {"grains", toml::table{{"count", static_cast<std::int64_t>(c.grains.count)},
                             {"diameter_min", c.grains.diameter_min},
                             {"diameter_max", c.grains.diameter_max},
                             {"seed", static_cast<std::int64_t>(c.grains.seed)}}},
      {"settle", toml::table{{"gravity_stages", stages},
                             {"flatten_stages", static_cast<std::int64_t>(c.settle.flatten_stages)},
                             {"lattice_spacing", c.settle.lattice_spacing},
                             {"random_speed", c.settle.random_speed},
                             {"closing_time", c.settle.closing_time},
                             {"drag_time", c.settle.drag_time},
                             {"relax_drag_time", c.settle.relax_drag_time},
                             {"relax_min_time", c.settle.relax_min_time},
                             {"relax_max_time", c.settle.relax_max_time},
                             {"kinetic_energy_threshold", c.settle.kinetic_energy_threshold},
                             {"min_stage_time", c.settle.min_stage_time},
                             {"max_stage_time", c.settle.max_stage_time},
                             {"floor_layer", c.settle.floor_layer},
                             {"max_impact_speed_first", c.settle.max_impact_speed_first},
                             {"contact", settle_contact}}},
      {"run", toml::table{{"enabled", c.run.enabled},
                          {"settled", c.run.settled},
                          {"bond", c.run.bond},
                          {"friction_angle_deg", radians_to_degrees(c.run.friction_angle)},
                          {"friction_angle_source", c.run.friction_angle_source},
                          {"spin", c.run.spin},
                          {"spin_up", c.run.spin_up},
                          {"spin_up_start", c.run.spin_up_start},
                          {"spin_up_step", c.run.spin_up_step},
                          {"spin_up_end", c.run.spin_up_end},
                          {"spin_up_interval", c.run.spin_up_interval},
                          {"spin_up_ramp", c.run.spin_up_ramp},
                          {"spin_up_beyond_step", c.run.spin_up_beyond_step},
                          {"spin_up_beyond_interval", c.run.spin_up_beyond_interval},
                          {"spin_up_beyond_end", c.run.spin_up_beyond_end},
                          {"stop_on_onset", c.run.stop_on_onset},
                          {"stop_on_rise", c.run.stop_on_rise},
                          {"onset_displacement", c.run.onset_displacement},
                          {"onset_rising_intervals",
                           static_cast<std::int64_t>(c.run.onset_rising_intervals)},
                          {"onset_rise", c.run.onset_rise},
                          {"duration", c.run.duration},
                          {"centrifugal", c.run.centrifugal},
                          {"coriolis", c.run.coriolis},
                          {"euler", c.run.euler},
                          {"escape_height", c.run.escape_height},
                          {"max_impact_speed", c.run.max_impact_speed},
                          {"steps_per_contact", c.run.steps_per_contact},
                          {"contact", run_contact}}},
      {"output",
       toml::table{{"snapshot_interval", c.output.snapshot_interval},
                   {"profile_interval", c.output.profile_interval},
                   {"energy_every", static_cast<std::int64_t>(c.output.energy_every)},
                   {"checkpoint_interval", c.output.checkpoint_interval},
                   {"checkpoint_wall_interval", c.output.checkpoint_wall_interval},
                   {"keep_checkpoints", static_cast<std::int64_t>(c.output.keep_checkpoints)}}},
  };
  // A lune's resolved config reads as it did before scenarios had names (its hash, which a
  // resume compares, stays the same).
  if (c.scenario == "lune") {
    root.insert("lune", toml::table{{"width_angle_deg", radians_to_degrees(c.width_angle)}});
  } else {
    root.insert("scenario", c.scenario);
  }
  std::ostringstream out;
  out << "# Every setting of this run, defaults included (regolith writes this file).\n"
      << "# Lengths [m], times [s], gravities [m/s^2], densities [kg/m^3], angles [deg];\n"
      << "# settle: times in sqrt(d_mean/g) (relax_*: in loaded-contact periods), speeds in\n"
      << "# sqrt(g d_mean), energies in N m g d.\n"
      << root << '\n';
  return out.str();
}

}  // namespace regolith::lune
