#include "shape_commands.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "command_output.hpp"
#include "core/angles.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/input_file.hpp"
#include "shape/mesh_vtp.hpp"
#include "shape/polyhedron.hpp"
#include "shape/surface_failure.hpp"
#include "theory/failure_criteria.hpp"
#include "theory/failure_mode.hpp"

namespace regolith::app {

namespace {

using io::Record;

struct ShapeOptions {
  std::string model;
  std::string units = "km";
  double density = 0.0;
  std::optional<double> period_h;
  std::optional<double> spin_rad_s;
  std::optional<double> bond;
  std::optional<double> cohesion_pa;
  std::optional<double> grain_size_m;
  std::optional<double> grain_density;
  double friction_angle_deg = 35.0;
  double max_spin = 3.0;  // in units of sqrt(G M / R_eq^3)
  bool facets = false;
  std::string vtk;
  std::vector<double> pole_deg;  // longitude, latitude of the spin axis in the model's frame
  OutputOptions output;
};

// The mesh as read, checked and put in its principal frame (spin axis z, the largest moment).
struct LoadedShape {
  shape::Polyhedron mesh;  // principal frame
  shape::MassProperties properties;  // of the mesh as read
};

LoadedShape load_shape(const ShapeOptions& o) {
  io::require_regular_file(o.model, "shape model");
  double unit = 0.0;
  if (o.units == "km") unit = 1000.0;
  else if (o.units == "m") unit = 1.0;
  else throw InputError(fmt::format("--units = '{}': must be km or m", o.units));
  const shape::Polyhedron read = shape::read_obj(o.model, unit);
  const shape::MassProperties p = shape::mass_properties(read);
  if (o.pole_deg.empty()) return {shape::in_principal_frame(read, p), p};
  require_closed_interval("--pole latitude", o.pole_deg[1], -90.0, 90.0, "deg");
  const double lon = degrees_to_radians(o.pole_deg[0]), lat = degrees_to_radians(o.pole_deg[1]);
  const Vec3 pole{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  return {shape::in_pole_frame(read, p, pole), p};
}

// The spin [rad/s] the user gave (--period or --spin), 0 when neither.
double given_spin(const ShapeOptions& o) {
  if (o.period_h) {
    require_positive("--period", *o.period_h, "h");
    return 2.0 * pi / (*o.period_h * 3600.0);
  }
  if (o.spin_rad_s) {
    require_positive("--spin", *o.spin_rad_s, "rad/s");
    return *o.spin_rad_s;
  }
  return 0.0;
}

double period_h(double spin) {
  return spin > 0.0 && std::isfinite(spin) ? 2.0 * pi / spin / 3600.0
                                           : std::numeric_limits<double>::infinity();
}

void run_info(const ShapeOptions& o) {
  const LoadedShape s = load_shape(o);
  const auto& p = s.properties;
  Record r{{"model", o.model},
           {"vertices", s.mesh.vertices.size()},
           {"facets", s.mesh.facets.size()},
           {"volume_m3", p.volume},
           {"equivalent_radius_m", std::cbrt(3.0 * p.volume / (4.0 * pi))},
           {"centroid_m", {p.centroid.x, p.centroid.y, p.centroid.z}},
           {"principal_moments_per_density_m5",
            {p.principal_moments[0], p.principal_moments[1], p.principal_moments[2]}},
           {"spin_axis", {p.principal_axes[2].x, p.principal_axes[2].y, p.principal_axes[2].z}}};
  if (o.density != 0.0) {
    require_positive("--density", o.density, "kg/m^3");
    const double gm = gravitational_constant * o.density * p.volume;
    const double r_eq = std::cbrt(3.0 * p.volume / (4.0 * pi));
    r["mass_kg"] = o.density * p.volume;
    r["gm_m3_s2"] = gm;
    r["reference_gravity_m_s2"] = gm / (r_eq * r_eq);
    r["spin_unit_rad_s"] = std::sqrt(gm / (r_eq * r_eq * r_eq));
    r["spin_unit_period_h"] = period_h(std::sqrt(gm / (r_eq * r_eq * r_eq)));
  }
  emit(r, o.output);
}

// The Bond number the options give: --bond, or --cohesion and --grain-size (grains of the
// body's density unless --grain-density), with where it came from.
struct ResolvedBond {
  double bond = 0.0;
  std::string from;
};

void check_bond_options(const ShapeOptions& o) {
  if (o.bond) require_non_negative("--bond", *o.bond);
  if (o.cohesion_pa) require_non_negative("--cohesion", *o.cohesion_pa, "Pa");
  if (o.grain_size_m) require_positive("--grain-size", *o.grain_size_m, "m");
  if (o.grain_density) require_positive("--grain-density", *o.grain_density, "kg/m^3");
  if (o.cohesion_pa.has_value() != o.grain_size_m.has_value())
    throw InputError("--cohesion and --grain-size go together (the Bond number needs both)");
  if (o.grain_density && !o.cohesion_pa)
    throw InputError("--grain-density goes with --cohesion and --grain-size");
}

ResolvedBond resolve_bond(const ShapeOptions& o, const shape::SurfaceModel& model) {
  if (!o.cohesion_pa) return {o.bond.value_or(0.0), o.bond ? "--bond" : "default (cohesionless)"};
  const double rho = o.grain_density.value_or(o.density);
  const double b = shape::bond_number(model, *o.cohesion_pa, rho, *o.grain_size_m);
  theory::validate_bond(b);
  return {b, fmt::format("--cohesion {:g} Pa, --grain-size {:g} m, grains of {:g} kg/m^3: "
                         "B = sigma_c / (rho d g_ref)",
                         *o.cohesion_pa, *o.grain_size_m, rho)};
}

template <class Value>
shape::CellColumn column(const char* name, std::size_t n, Value value) {
  shape::CellColumn c{name, std::vector<double>(n)};
  for (std::size_t f = 0; f < n; ++f) c.values[f] = value(f);
  return c;
}

// The surface's per-facet quantities with their units: the VTK cells and the table's rows.
struct SurfaceQuantity {
  const char* name;
  double (*value)(const shape::SurfaceLoad&);
};
const SurfaceQuantity surface_quantities[] = {
    {"slope_deg", [](const shape::SurfaceLoad& l) { return radians_to_degrees(l.slope); }},
    {"effective_acceleration_m_s2", [](const shape::SurfaceLoad& l) { return norm(l.acceleration); }},
    {"normal_acceleration_m_s2", [](const shape::SurfaceLoad& l) { return l.normal; }},
    {"tangential_acceleration_m_s2", [](const shape::SurfaceLoad& l) { return l.along; }},
    {"geopotential_m2_s2", [](const shape::SurfaceLoad& l) { return l.geopotential; }}};

std::vector<shape::SurfaceLoad> loads_at(const shape::SurfaceModel& model, double spin) {
  std::vector<shape::SurfaceLoad> loads(model.facets());
  for (std::size_t f = 0; f < loads.size(); ++f) loads[f] = model.load(f, spin);
  return loads;
}

std::vector<shape::CellColumn> surface_columns(const std::vector<shape::SurfaceLoad>& loads) {
  std::vector<shape::CellColumn> cells;
  for (const SurfaceQuantity& q : surface_quantities)
    cells.push_back(column(q.name, loads.size(), [&](std::size_t f) { return q.value(loads[f]); }));
  return cells;
}

Record facet_place(const shape::SurfaceModel& model, std::size_t f) {
  const Vec3& c = model.centroid(f);
  return Record{{"facet", f + 1},
                {"latitude_deg", radians_to_degrees(model.latitude(f))},
                {"longitude_deg", radians_to_degrees(std::atan2(c.y, c.x))},
                {"area_m2", model.area(f)}};
}

void run_surface(const ShapeOptions& o) {
  require_positive("--density", o.density, "kg/m^3");
  require_open_interval("--friction-angle", o.friction_angle_deg, 0.0, 90.0, "deg");
  const double spin = given_spin(o);
  if (!o.vtk.empty()) io::check_output_file(o.vtk, "--vtk");
  const LoadedShape s = load_shape(o);
  const shape::SurfaceModel model(s.mesh, o.density);
  const double theta = degrees_to_radians(o.friction_angle_deg);
  const std::vector<shape::SurfaceLoad> loads = loads_at(model, spin);
  if (!o.vtk.empty())
    io::write_file_atomically(o.vtk, shape::mesh_vtp(s.mesh, surface_columns(loads), "slope_deg"));
  if (o.facets) {
    Record rows = Record::array();
    for (std::size_t f = 0; f < model.facets(); ++f) {
      Record r = facet_place(model, f);
      for (const SurfaceQuantity& q : surface_quantities) r[q.name] = q.value(loads[f]);
      rows.push_back(r);
    }
    emit(rows, o.output);
    return;
  }
  double area = 0.0, mean_slope = 0.0, max_slope = 0.0, steep = 0.0, pulled_off = 0.0;
  double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo;
  double a_lo = u_lo, a_hi = -u_lo;
  for (std::size_t f = 0; f < model.facets(); ++f) {
    const shape::SurfaceLoad& l = loads[f];
    const double w = model.area(f);
    area += w;
    mean_slope += w * l.slope;
    max_slope = std::max(max_slope, l.slope);
    if (l.slope > theta) steep += w;
    if (l.normal <= 0.0) pulled_off += w;
    u_lo = std::min(u_lo, l.geopotential);
    u_hi = std::max(u_hi, l.geopotential);
    a_lo = std::min(a_lo, norm(l.acceleration));
    a_hi = std::max(a_hi, norm(l.acceleration));
  }
  emit(Record{{"model", o.model},
              {"facets", model.facets()},
              {"density_kg_m3", o.density},
              {"spin_rad_s", spin},
              {"period_h", period_h(spin)},
              {"area_m2", area},
              {"mean_slope_deg", radians_to_degrees(mean_slope / area)},
              {"max_slope_deg", radians_to_degrees(max_slope)},
              {"friction_angle_deg", o.friction_angle_deg},
              {"steeper_than_friction_angle_area_fraction", steep / area},
              {"pulled_off_area_fraction", pulled_off / area},
              {"geopotential_min_m2_s2", u_lo},
              {"geopotential_max_m2_s2", u_hi},
              {"effective_acceleration_min_m_s2", a_lo},
              {"effective_acceleration_max_m_s2", a_hi}},
       o.output);
}

void run_failure(const ShapeOptions& o) {
  require_positive("--density", o.density, "kg/m^3");
  check_bond_options(o);
  require_open_interval("--friction-angle", o.friction_angle_deg, 0.0, 90.0, "deg");
  require_positive("--max-spin", o.max_spin);
  const double spin = given_spin(o);
  if (!o.vtk.empty()) io::check_output_file(o.vtk, "--vtk");  // before the work, not after it
  const LoadedShape s = load_shape(o);
  const auto t0 = std::chrono::steady_clock::now();
  const shape::SurfaceModel model(s.mesh, o.density);
  const double theta = degrees_to_radians(o.friction_angle_deg);
  const ResolvedBond bond = resolve_bond(o, model);
  const std::vector<shape::FacetFailure> failures =
      shape::facet_failures(model, bond.bond, theta, o.max_spin * model.spin_unit());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> spins;
  if (spin > 0.0) spins.push_back(spin);
  const shape::BodyFailure body = shape::body_failure(model, failures, spins);
  if (!o.vtk.empty()) {
    std::vector<shape::CellColumn> cells = surface_columns(loads_at(model, spin));
    const std::size_t n = model.facets();
    cells.push_back(column("failure_spin_rad_s", n, [&](std::size_t f) { return failures[f].spin; }));
    cells.push_back(
        column("failure_period_h", n, [&](std::size_t f) { return period_h(failures[f].spin); }));
    cells.push_back(column("failure_mode", n, [&](std::size_t f) {
      return static_cast<double>(static_cast<int>(failures[f].mode));
    }));
    io::write_file_atomically(o.vtk, shape::mesh_vtp(s.mesh, cells, "failure_period_h"));
  }
  auto facet_record = [&](std::size_t f) {
    Record r = facet_place(model, f);
    r["failure_spin_rad_s"] = failures[f].spin;
    r["failure_spin"] = failures[f].spin / model.spin_unit();
    r["failure_period_h"] = period_h(failures[f].spin);
    r["mode"] = theory::to_string(failures[f].mode);
    r["escapes"] = failures[f].escapes;
    return r;
  };
  if (o.facets) {
    Record rows = Record::array();
    for (std::size_t f = 0; f < model.facets(); ++f) {
      Record r = facet_record(f);
      if (spin > 0.0) {
        const shape::SurfaceLoad l = model.load(f, spin);
        r["slope_deg"] = radians_to_degrees(l.slope);
        r["failed"] = failures[f].spin <= spin;
      }
      rows.push_back(r);
    }
    emit(rows, o.output);
    return;
  }
  // No facet at all when none fails below the scan's top.
  auto place_of = [&](std::size_t f, const shape::FacetFailure& fail) {
    Record r = facet_record(f);
    if (!std::isfinite(fail.spin))
      for (const char* k : {"facet", "latitude_deg", "longitude_deg"}) r[k] = nullptr;
    return r;
  };
  Record first = place_of(body.first_facet, body.first);
  Record r{{"model", o.model},
           {"facets", model.facets()},
           {"density_kg_m3", o.density},
           {"bond", bond.bond},
           {"bond_from", bond.from},
           {"friction_angle_deg", o.friction_angle_deg},
           {"reference_gravity_m_s2", model.reference_gravity()},
           {"spin_unit_rad_s", model.spin_unit()},
           {"first_failure_facet", first["facet"]},
           {"first_failure_latitude_deg", first["latitude_deg"]},
           {"first_failure_longitude_deg", first["longitude_deg"]},
           {"first_failure_spin_rad_s", first["failure_spin_rad_s"]},
           {"first_failure_period_h", first["failure_period_h"]},
           {"first_failure_mode", first["mode"]},
           {"first_failure_escapes", first["escapes"]},
           {"failed_at_rest_area_fraction", body.failed_at_rest_area_fraction}};
  // Where spinning up starts a failure, when the steepest facets fail at rest already.
  Record spun = place_of(body.first_spun_facet, body.first_spun);
  r["first_spun_failure_facet"] = spun["facet"];
  r["first_spun_failure_latitude_deg"] = spun["latitude_deg"];
  r["first_spun_failure_longitude_deg"] = spun["longitude_deg"];
  r["first_spun_failure_spin_rad_s"] = body.first_spun.spin;
  r["first_spun_failure_period_h"] = period_h(body.first_spun.spin);
  r["first_spun_failure_mode"] = theory::to_string(body.first_spun.mode);
  r["first_spun_failure_escapes"] = body.first_spun.escapes;
  if (spin > 0.0) {
    r["spin_rad_s"] = spin;
    r["period_h"] = period_h(spin);
    r["failed_area_fraction"] = body.failed_area_fraction.front();
  }
  r["compute_s"] = seconds;
  emit(r, o.output);
}

void add_model_options(CLI::App& c, ShapeOptions& o) {
  c.add_option("model", o.model, "Shape model (Wavefront OBJ, triangles), e.g. data/shapes/*.obj")
      ->required();
  c.add_option("--units", o.units, "Length unit of the model's coordinates: km or m")
      ->capture_default_str();
  c.add_option("--pole", o.pole_deg,
               "Spin axis as LON LAT [deg] in the model's own coordinates (0 90: the model's z); "
               "default: the axis of largest inertia")
      ->expected(2);
  o.output.add_to(c);
}

}  // namespace

void add_shape_commands(CLI::App& app) {
  CLI::App* shape = app.add_subcommand(
      "shape",
      "Shape models: mass properties, the surface's loads and slopes, and the regolith's "
      "failure facet by facet (docs/shapes.md)");
  shape->require_subcommand(1);
  {
    auto o = std::make_shared<ShapeOptions>();
    auto* c = shape->add_subcommand("info", "Facets, volume, centre of mass, principal moments, "
                                            "and with --density the mass and spin unit");
    add_model_options(*c, *o);
    c->add_option("--density", o->density, "Bulk density [kg/m^3]");
    c->callback([o] { run_info(*o); });
  }
  auto add_spin = [](CLI::App& c, ShapeOptions& o) {
    auto* period = c.add_option("--period", o.period_h, "Rotation period [h]");
    auto* spin = c.add_option("--spin", o.spin_rad_s, "Spin rate [rad/s]");
    period->excludes(spin);
    spin->excludes(period);
  };
  {
    auto o = std::make_shared<ShapeOptions>();
    auto* c = shape->add_subcommand(
        "surface",
        "Each facet's effective acceleration (gravity + centrifugal), its normal and tangential "
        "parts, slope and geopotential at --period/--spin (at rest without); a summary, or "
        "--facets for the rows");
    add_model_options(*c, *o);
    c->add_option("--density", o->density, "Bulk density [kg/m^3]")->required();
    add_spin(*c, *o);
    c->add_option("--friction-angle", o->friction_angle_deg,
                  "Angle of friction [deg], for the area steeper than it")
        ->capture_default_str();
    c->add_flag("--facets", o->facets, "One row per facet instead of the summary");
    c->add_option("--vtk", o->vtk, "Also write the mesh with per-facet data here (.vtp)");
    c->callback([o] { run_surface(*o); });
  }
  {
    auto o = std::make_shared<ShapeOptions>();
    auto* c = shape->add_subcommand(
        "failure",
        "Each facet's failure spin and mode (the paper's criteria on the facet's slope), the "
        "first facet to fail, and at --period/--spin the failed area");
    add_model_options(*c, *o);
    c->add_option("--density", o->density, "Bulk density [kg/m^3]")->required();
    add_spin(*c, *o);
    auto* bond = c->add_option(
        "--bond", o->bond, "Bond number B >= 0 (cohesion B g_ref per unit grain mass); default 0");
    auto* cohesion = c->add_option("--cohesion", o->cohesion_pa,
                                   "Regolith cohesion [Pa], with --grain-size: B from them");
    c->add_option("--grain-size", o->grain_size_m, "Grain size [m], with --cohesion");
    c->add_option("--grain-density", o->grain_density,
                  "Grain density [kg/m^3], with --cohesion (default: --density)");
    bond->excludes(cohesion);
    cohesion->excludes(bond);
    c->add_option("--friction-angle", o->friction_angle_deg, "Angle of friction [deg]")
        ->capture_default_str();
    c->add_option("--max-spin", o->max_spin,
                  "Top of the spin scan, in units of sqrt(G M / R_eq^3)")
        ->capture_default_str();
    c->add_flag("--facets", o->facets, "One row per facet instead of the body's summary");
    c->add_option("--vtk", o->vtk, "Also write the mesh with per-facet data here (.vtp)");
    c->callback([o] { run_failure(*o); });
  }
}

}  // namespace regolith::app
