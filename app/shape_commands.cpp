#include "shape_commands.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "command_output.hpp"
#include "core/angles.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/input_file.hpp"
#include "shape/polyhedron.hpp"
#include "shape/surface_failure.hpp"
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
  double bond = 0.0;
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

int mode_code(theory::FailureMode m) { return static_cast<int>(m); }

// The mesh with per-facet cell data, ASCII VTK PolyData (opens in ParaView).
std::string failure_vtp(const shape::Polyhedron& mesh, const shape::SurfaceModel& model,
                        const std::vector<shape::FacetFailure>& failures, double spin) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n  <PolyData>\n";
  out << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfPolys=\"{}\">\n",
                     mesh.vertices.size(), mesh.facets.size());
  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (const Vec3& v : mesh.vertices) out << fmt::format("{:.10g} {:.10g} {:.10g}\n", v.x, v.y, v.z);
  out << "        </DataArray>\n      </Points>\n      <Polys>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& f : mesh.facets) out << fmt::format("{} {} {}\n", f[0], f[1], f[2]);
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n";
  for (std::size_t k = 1; k <= mesh.facets.size(); ++k) out << 3 * k << "\n";
  out << "        </DataArray>\n      </Polys>\n      <CellData Scalars=\"failure_spin_rad_s\">\n";
  auto cells = [&](const char* name, auto value) {
    out << fmt::format("        <DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n",
                       name);
    for (std::size_t f = 0; f < mesh.facets.size(); ++f) {
      const double v = value(f);
      out << fmt::format("{:.8g}\n", std::isfinite(v) ? v : -1.0);  // -1: does not fail
    }
    out << "        </DataArray>\n";
  };
  cells("slope_deg", [&](std::size_t f) { return radians_to_degrees(model.load(f, spin).slope); });
  cells("effective_acceleration_m_s2",
        [&](std::size_t f) { return norm(model.load(f, spin).acceleration); });
  cells("geopotential_m2_s2", [&](std::size_t f) { return model.load(f, spin).geopotential; });
  cells("failure_spin_rad_s", [&](std::size_t f) { return failures[f].spin; });
  cells("failure_period_h", [&](std::size_t f) { return period_h(failures[f].spin); });
  cells("failure_mode", [&](std::size_t f) { return mode_code(failures[f].mode); });
  out << "      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out.str();
}

void run_failure(const ShapeOptions& o) {
  require_positive("--density", o.density, "kg/m^3");
  require_non_negative("--bond", o.bond);
  require_open_interval("--friction-angle", o.friction_angle_deg, 0.0, 90.0, "deg");
  require_positive("--max-spin", o.max_spin);
  const double spin = given_spin(o);
  if (!o.vtk.empty()) io::check_output_file(o.vtk, "--vtk");  // before the work, not after it
  const LoadedShape s = load_shape(o);
  const auto t0 = std::chrono::steady_clock::now();
  const shape::SurfaceModel model(s.mesh, o.density);
  const double theta = degrees_to_radians(o.friction_angle_deg);
  std::vector<shape::FacetFailure> failures(model.facets());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t f = 0; f < model.facets(); ++f)
    failures[f] = model.failure(f, o.bond, theta, o.max_spin * model.spin_unit());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> spins;
  if (spin > 0.0) spins.push_back(spin);
  const shape::BodyFailure body = shape::body_failure(model, failures, spins);
  if (!o.vtk.empty()) io::write_file_atomically(o.vtk, failure_vtp(s.mesh, model, failures, spin));
  auto facet_record = [&](std::size_t f) {
    const Vec3& c = model.centroid(f);
    return Record{{"facet", f + 1},
                  {"latitude_deg", radians_to_degrees(model.latitude(f))},
                  {"longitude_deg", radians_to_degrees(std::atan2(c.y, c.x))},
                  {"area_m2", model.area(f)},
                  {"failure_spin_rad_s", failures[f].spin},
                  {"failure_spin", failures[f].spin / model.spin_unit()},
                  {"failure_period_h", period_h(failures[f].spin)},
                  {"mode", theory::to_string(failures[f].mode)},
                  {"escapes", failures[f].escapes}};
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
  Record first = facet_record(body.first_facet);
  Record r{{"model", o.model},
           {"facets", model.facets()},
           {"density_kg_m3", o.density},
           {"bond", o.bond},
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
  Record spun = facet_record(body.first_spun_facet);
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
      "Shape models: mass properties, and the regolith's failure facet by facet (docs/shapes.md)");
  shape->require_subcommand(1);
  {
    auto o = std::make_shared<ShapeOptions>();
    auto* c = shape->add_subcommand("info", "Facets, volume, centre of mass, principal moments, "
                                            "and with --density the mass and spin unit");
    add_model_options(*c, *o);
    c->add_option("--density", o->density, "Bulk density [kg/m^3]");
    c->callback([o] { run_info(*o); });
  }
  {
    auto o = std::make_shared<ShapeOptions>();
    auto* c = shape->add_subcommand(
        "failure",
        "Each facet's failure spin and mode (the paper's criteria on the facet's slope), the "
        "first facet to fail, and at --period/--spin the failed area");
    add_model_options(*c, *o);
    c->add_option("--density", o->density, "Bulk density [kg/m^3]")->required();
    auto* period = c->add_option("--period", o->period_h, "Rotation period [h]");
    auto* spin = c->add_option("--spin", o->spin_rad_s, "Spin rate [rad/s]");
    period->excludes(spin);
    spin->excludes(period);
    c->add_option("--bond", o->bond, "Bond number B >= 0 (cohesion B g_ref per unit grain mass)")
        ->capture_default_str();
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
