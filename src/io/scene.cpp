#include "io/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <optional>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "dynamics/external_field.hpp"
#include "dynamics/stokes_drag.hpp"
#include "dynamics/wall.hpp"
#include "io/contact_table.hpp"
#include "io/csv_reader.hpp"
#include "io/input_file.hpp"
#include "io/toml_reader.hpp"
#include "neighbor/neighbor_list.hpp"
#include "scenario/rotating_frame.hpp"
#include "scenario/shell_gravity.hpp"
#include "sim/time_step.hpp"
#include "sphere/body_spin.hpp"
#include "sphere/radial_shell_gravity.hpp"
#include "sphere/sphere_wall.hpp"

namespace regolith::io {

const char* const grain_csv_header =
    "id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,radius_m,density_kg_m3,fixed,"
    "material,tag";

namespace {

struct GrainInput {
  Vec3 x, v, w;
  double radius;
  double density;
  bool fixed;
  std::size_t material = 0;
  std::string where;  // for error messages
};

void check_grain(const GrainInput& g) {
  // Upper bounds far beyond any grain (osmium is 22590 kg/m^3) that keep mass and inertia finite.
  require_positive(g.where + " radius", g.radius, "m");
  require_positive(g.where + " density", g.density, "kg/m^3");
  require_open_interval(g.where + " radius", g.radius, 0.0, 1e4, "m");
  require_closed_interval(g.where + " density", g.density, 1.0, 1e5, "kg/m^3");
  if (g.fixed && (g.v != Vec3{} || g.w != Vec3{})) {
    // A fixed grain keeps its velocity; a non-zero one would make it drift through the scene.
    throw InputError(fmt::format("{}: a fixed grain must have zero velocity and spin", g.where));
  }
}

std::vector<GrainInput> read_grain_csv(const std::filesystem::path& path) {
  std::istringstream in(read_input_file(path, "grains.file ="));
  CsvReader reader(in, path.string());
  reader.read_header();
  const char* names[] = {"x_m",      "y_m",      "z_m",      "vx_m_s",   "vy_m_s",        "vz_m_s",
                         "wx_rad_s", "wy_rad_s", "wz_rad_s", "radius_m", "density_kg_m3", "fixed"};
  std::size_t col[12];
  for (std::size_t k = 0; k < 12; ++k) {
    const auto c = reader.column(names[k]);
    if (!c)
      throw InputError(fmt::format("{}: the header has no '{}' column (needed: {})", path.string(),
                                   names[k], grain_csv_header));
    col[k] = *c;
  }
  const auto material_col = reader.column("material");  // optional: 0 when absent
  std::vector<GrainInput> grains;
  while (auto row = reader.next()) {
    const std::string where = fmt::format("{}:{}", path.string(), reader.line_number());
    double value[12];
    for (std::size_t k = 0; k < 12; ++k) {
      const std::string& text = (*row)[col[k]];
      const std::optional<double> number = parse_finite_number(text);
      if (!number) {
        throw InputError(fmt::format("{}: {} = '{}' is not a number", where, names[k], text));
      }
      value[k] = *number;
    }
    std::size_t material = 0;
    if (material_col) {
      const std::string& text = (*row)[*material_col];
      std::size_t used = 0;
      unsigned long index = 0;
      try {
        index = std::stoul(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != text.size()) {
        throw InputError(fmt::format("{}: material = '{}' is not a material index", where, text));
      }
      material = index;
    }
    grains.push_back({{value[0], value[1], value[2]},
                      {value[3], value[4], value[5]},
                      {value[6], value[7], value[8]},
                      value[9],
                      value[10],
                      value[11] != 0.0,
                      material,
                      where});
  }
  return grains;
}

void check_initial_overlaps(const state::ParticleState& state, double tolerance,
                            const std::vector<GrainInput>& inputs) {
  neighbor::NeighborList list(1e-12 + 1e-9 * (state.owned ? state.radius[0] : 1.0));
  list.update(state, true);
  for (std::size_t i = 0; i < state.owned; ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      const double overlap =
          state.radius[i] + state.radius[j] - norm(state.position[j] - state.position[i]);
      const double allowed = tolerance * std::min(state.radius[i], state.radius[j]);
      if (overlap > allowed) {
        throw InputError(fmt::format(
            "{} and {} overlap by {:.4g} m at the start, more than run.overlap_tolerance = {} of "
            "the smaller radius ({:.4g} m)",
            inputs[i].where, inputs[j].where, overlap, tolerance, allowed));
      }
    }
  }
}

}  // namespace

namespace {

scenario::ShellBody read_shell_body(TomlReader& t, const char* name) {
  scenario::ShellBody body{t.required_number("core_radius"), t.required_number("surface_radius"),
                           t.required_number("grain_density"), t.number("filling_fraction", 1.0)};
  try {
    body.validate();
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}fields.{}: {}", t.where(), name, e.what()));
  }
  return body;
}

// [fields.body_spin]: the whole body's rotating frame (sphere/body_spin.hpp), a constant spin or
// a linear spin-up to spin_max.
std::unique_ptr<dynamics::ExternalField> read_body_spin(TomlReader t) {
  sphere::BodySpinOptions o;
  o.centre = t.vector("centre", {});
  o.axis = t.vector("axis", {0.0, 0.0, 1.0});
  if (!(norm(o.axis) > 0.0)) {
    throw InputError(
        fmt::format("{}{}: must be a non-zero vector", t.where("axis"), t.key_path("axis")));
  }
  const double spin = t.required_number("spin");
  require_non_negative(t.where("spin") + t.key_path("spin"), spin, "rad/s");
  const double rate = t.number("spin_rate", 0.0);
  require_non_negative(t.where("spin_rate") + t.key_path("spin_rate"), rate, "rad/s^2");
  // Without a spin-up a spin_max would cap the spin below `spin` silently: refused.
  if (rate == 0.0 && t.has("spin_max")) {
    throw InputError(fmt::format("{}{}: only a spin-up (spin_rate > 0) has a spin_max",
                                 t.where("spin_max"), t.key_path("spin_max")));
  }
  const double spin_max = t.number("spin_max", rate > 0.0 ? 0.0 : spin);
  require_non_negative(t.where("spin_max") + t.key_path("spin_max"), spin_max, "rad/s");
  if (rate > 0.0 && !(spin_max > spin)) {
    throw InputError(fmt::format(
        "{}{} = {}: a spin-up (spin_rate > 0) needs spin_max [rad/s] above spin = {}",
        t.where("spin_max"), t.key_path("spin_max"), format_number(spin_max), format_number(spin)));
  }
  o.centrifugal = t.boolean("centrifugal", true);
  o.coriolis = t.boolean("coriolis", true);
  o.euler = t.boolean("euler", true);
  t.finish();
  return std::make_unique<sphere::BodySpinField>(o, sphere::spin_ramp(spin, rate, spin_max),
                                                 rate > 0.0);
}

// [fields.*]: the engine's fields beyond uniform gravity. Shell gravity and the rotating frame
// are the lune's, in its mapped frame (scenario/: x along the meridian, latitude = x / R; z the
// height above the core surface), so a scene can hold what a lune holds; radial_gravity and
// body_spin are the same laws in plain Cartesian coordinates about the body's centre, for a
// scene that holds the whole body (sphere/); drag is Stokes drag.
void read_fields(TomlReader fields, sim::SimulationSetup& setup) {
  if (fields.has("shell_gravity")) {
    TomlReader t = fields.table("shell_gravity");
    const scenario::ShellBody body = read_shell_body(t, "shell_gravity");
    t.finish();
    setup.fields.push_back(std::make_unique<scenario::ShellGravityField>(body));
  }
  if (fields.has("radial_gravity")) {
    TomlReader t = fields.table("radial_gravity");
    const scenario::ShellBody body = read_shell_body(t, "radial_gravity");
    const Vec3 centre = t.vector("centre", {});
    t.finish();
    setup.fields.push_back(std::make_unique<sphere::RadialShellGravity>(body, centre));
  }
  if (fields.has("body_spin")) setup.fields.push_back(read_body_spin(fields.table("body_spin")));
  if (fields.has("rotating_frame")) {
    TomlReader t = fields.table("rotating_frame");
    scenario::RotatingFrameOptions o;
    o.reference_radius = t.required_number("reference_radius");
    require_positive(t.where("reference_radius") + t.key_path("reference_radius"),
                     o.reference_radius, "m");
    const double spin = t.required_number("spin");
    require_non_negative(t.where("spin") + t.key_path("spin"), spin, "rad/s");
    o.centrifugal = t.boolean("centrifugal", true);
    o.coriolis = t.boolean("coriolis", true);
    o.euler = false;  // a constant spin: no Euler force
    t.finish();
    setup.fields.push_back(std::make_unique<scenario::RotatingFrameField>(
        o, scenario::SpinSchedule::constant(spin)));
  }
  if (fields.has("drag")) {
    TomlReader t = fields.table("drag");
    const double tau = t.required_number("relaxation_time");
    require_positive(t.where("relaxation_time") + t.key_path("relaxation_time"), tau, "s");
    t.finish();
    setup.fields.push_back(std::make_unique<dynamics::StokesDrag>(tau));
  }
  fields.finish();
}

}  // namespace

Scene load_scene(const std::filesystem::path& path) {
  toml::table root;
  const std::string text = read_input_file(path, "scene", std::size_t{1} << 28);
  try {
    root = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(
        fmt::format("{}:{}: {}", path.string(), e.source().begin.line, e.description()));
  }
  TomlReader top(root, "", path.string());
  Scene scene;
  auto& setup = scene.setup;

  TomlReader run = top.table("run");
  scene.run.duration = run.required_number("duration");
  require_positive(run.where("duration") + run.key_path("duration"), scene.run.duration, "s");
  scene.run.output_interval = run.number("output_interval", scene.run.duration / 10.0);
  require_positive(run.where("output_interval") + run.key_path("output_interval"),
                   scene.run.output_interval, "s");
  const double max_impact_speed = run.number("max_impact_speed", 1.0);
  require_positive(run.where("max_impact_speed") + run.key_path("max_impact_speed"),
                   max_impact_speed, "m/s");
  scene.run.max_impact_speed = max_impact_speed;
  const double overlap_tolerance = run.number("overlap_tolerance", 1e-3);
  require_non_negative(run.where("overlap_tolerance") + run.key_path("overlap_tolerance"),
                       overlap_tolerance);
  std::optional<double> time_step;  // none: automatic
  if (const toml::node* dt = run.raw("time_step")) {
    if (!dt->is_string()) {
      time_step = run.required_number("time_step");
      require_positive(run.where("time_step") + "run.time_step", *time_step, "s");
    } else if (run.string("time_step", "auto") != "auto") {
      throw InputError(
          fmt::format("{}run.time_step: must be a number [s] or \"auto\"", run.where("time_step")));
    }
  }
  setup.options.skin = run.number("skin", 0.0);
  require_non_negative(run.where("skin") + "run.skin", setup.options.skin, "m");
  const double reorder =
      run.number("reorder_interval", static_cast<double>(sim::default_reorder_interval));
  if (!(reorder >= 0.0) || reorder != std::floor(reorder) || reorder > 1e12) {
    throw InputError(fmt::format(
        "{}run.reorder_interval = {}: must be a whole number of steps, 0 (keep the scene's "
        "order) or more",
        run.where("reorder_interval"), reorder));
  }
  setup.options.reorder_interval = static_cast<std::size_t>(reorder);
  run.finish();

  TomlReader contact = top.table("contact");
  auto& p = setup.contact;
  p = read_contact_table(contact, contact::ContactParameters{});
  contact.finish();
  p.validate(fmt::format("{}contact.", contact.where()));

  std::vector<std::string> material_names;
  for (auto& m : top.array_of_tables("materials")) {
    material_names.push_back(m.string("name", fmt::format("material{}", material_names.size())));
    contact::GrainMaterial material;
    material.youngs_modulus = m.required_number("youngs_modulus");
    material.poisson_ratio = m.number("poisson_ratio", 0.25);
    require_positive(m.where("youngs_modulus") + m.key_path("youngs_modulus"),
                     material.youngs_modulus, "Pa");
    require_closed_interval(m.where("poisson_ratio") + m.key_path("poisson_ratio"),
                            material.poisson_ratio, 0.0, 0.4999999);
    m.finish();
    setup.materials.push_back(material);
  }

  if (!setup.materials.empty() && (contact.has("youngs_modulus") || contact.has("poisson_ratio"))) {
    throw InputError(
        fmt::format("{}contact.youngs_modulus/poisson_ratio: give the elastic constants "
                    "either there or in [[materials]], not both",
                    contact.where()));
  }

  TomlReader walls = top.table("walls");
  // With [[materials]] there is no contact.youngs_modulus for the walls to take: a wall left at
  // the default would be far softer than the grains against it, silently.
  if (!setup.materials.empty() && (walls.has("plane") || walls.has("sphere")) &&
      !walls.has("youngs_modulus") && !walls.has("normal_stiffness")) {
    throw InputError(fmt::format(
        "{}walls.youngs_modulus: with [[materials]], give the walls' own elastic constants "
        "(walls.youngs_modulus [Pa], walls.poisson_ratio) or walls.normal_stiffness [N/m]",
        walls.where()));
  }
  auto& w = setup.wall;
  w.youngs_modulus = walls.number("youngs_modulus", p.youngs_modulus);
  w.poisson_ratio = walls.number("poisson_ratio", p.poisson_ratio);
  w.normal_stiffness = walls.number("normal_stiffness", 0.0);
  w.normal_damping = walls.number("normal_damping", 0.0);
  for (auto& plane : walls.array_of_tables("plane")) {
    const Vec3 point = plane.required_vector("point");
    const Vec3 normal = plane.required_vector("normal");
    if (!(norm(normal) > 0.0)) {
      throw InputError(fmt::format("{}{}: must be a non-zero vector", plane.where("normal"),
                                   plane.key_path("normal")));
    }
    plane.finish();
    setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(point, normal));
  }
  for (auto& sphere : walls.array_of_tables("sphere")) {
    const Vec3 centre = sphere.vector("centre", {});
    const double radius = sphere.required_number("radius");
    require_positive(sphere.where("radius") + sphere.key_path("radius"), radius, "m");
    // "outside": a core, the grains around it; "inside": a container.
    const std::string side = sphere.choice("side", "outside", {"outside", "inside"});
    sphere.finish();
    setup.walls.push_back(std::make_unique<sphere::SphereWall>(
        centre, radius,
        side == "outside" ? sphere::SphereSide::outside : sphere::SphereSide::inside));
  }
  walls.finish();
  w.validate(fmt::format("{}walls.", walls.where()));

  TomlReader domain = top.table("domain");
  if (const toml::node* axes = domain.raw("periodic")) {
    const toml::array* list = axes->as_array();
    if (!list) {
      throw InputError(
          fmt::format("{}domain.periodic: must be an array of axis names, e.g. [\"x\", \"y\"]",
                      domain.where("periodic")));
    }
    for (const auto& item : *list) {
      const auto name = item.value<std::string>();
      const int axis =
          !name ? -1 : (*name == "x" ? 0 : (*name == "y" ? 1 : (*name == "z" ? 2 : -1)));
      if (axis < 0) {
        throw InputError(fmt::format("{}domain.periodic: each entry must be \"x\", \"y\" or \"z\"",
                                     domain.where("periodic")));
      }
      setup.options.periodic[static_cast<std::size_t>(axis)] = true;
    }
  }
  const bool any_periodic =
      setup.options.periodic[0] || setup.options.periodic[1] || setup.options.periodic[2];
  if (any_periodic) {
    setup.options.box_lo = domain.required_vector("lo");
    setup.options.box_hi = domain.required_vector("hi");
  }
  domain.finish();

  TomlReader gravity = top.table("gravity");
  const Vec3 g = gravity.vector("acceleration", {});
  gravity.finish();
  if (g != Vec3{}) setup.fields.push_back(std::make_unique<dynamics::UniformGravity>(g));
  read_fields(top.table("fields"), setup);

  TomlReader grains = top.table("grains");
  std::vector<GrainInput> inputs;
  const std::string file = grains.string("file", "");
  if (!file.empty()) {
    const auto csv = std::filesystem::path(file).is_absolute() ? std::filesystem::path(file)
                                                               : path.parent_path() / file;
    inputs = read_grain_csv(csv);
  }
  for (auto& grain : grains.array_of_tables("grain")) {
    GrainInput g;
    g.where = grain.where() + grain.path();
    g.x = grain.required_vector("position");
    g.v = grain.vector("velocity", {});
    g.w = grain.vector("angular_velocity", {});
    g.radius = grain.required_number("radius");
    g.density = grain.number("density", 3200.0);
    g.fixed = grain.boolean("fixed", false);
    const std::string material =
        grain.string("material", material_names.empty() ? "" : material_names.front());
    if (!material.empty() || !material_names.empty()) {
      const auto it = std::find(material_names.begin(), material_names.end(), material);
      if (it == material_names.end()) {
        throw InputError(fmt::format("{}{} = \"{}\": no such [[materials]] name (known: {})",
                                     grain.where("material"), grain.key_path("material"), material,
                                     fmt::join(material_names, ", ")));
      }
      g.material = static_cast<std::size_t>(it - material_names.begin());
    }
    grain.finish();
    inputs.push_back(g);
  }
  grains.finish();
  top.finish();
  if (inputs.empty()) {
    throw InputError(
        fmt::format("{}: no grains: give grains.file or [[grains.grain]] entries", path.string()));
  }
  const std::size_t material_count = std::max<std::size_t>(1, setup.materials.size());
  std::uint64_t id = 0;
  for (const auto& g : inputs) {
    check_grain(g);
    if (g.material >= material_count) {
      throw InputError(fmt::format("{}: material {} but the scene defines {} material(s)", g.where,
                                   g.material, material_count));
    }
    setup.grains.add_grain(id++, g.x, g.v, g.w, g.radius, g.density, g.fixed,
                           static_cast<std::uint16_t>(g.material));
  }
  check_initial_overlaps(setup.grains, overlap_tolerance, inputs);

  if (time_step) {
    setup.options.time_step = *time_step;
    scene.run.time_step_reason = fmt::format("{:.4g} s, given in run.time_step", *time_step);
  } else {
    const auto choice =
        sim::choose_time_step(setup.grains, p, w, max_impact_speed, 50.0, setup.materials);
    setup.options.time_step = choice.time_step;
    scene.run.time_step_reason = "automatic: " + choice.reason;
  }
  return scene;
}

}  // namespace regolith::io
