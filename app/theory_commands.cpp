#include "theory_commands.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "command_output.hpp"
#include "core/angles.hpp"
#include "core/input_error.hpp"
#include "io/lcdb_catalog.hpp"
#include "io/shape_index.hpp"
#include "shape/polyhedron.hpp"
#include "shape/surface_failure.hpp"
#include "theory/asteroid_regolith.hpp"
#include "theory/bond_number.hpp"
#include "theory/failed_region.hpp"
#include "theory/failure_criteria.hpp"
#include "theory/first_failure.hpp"
#include "theory/fission_orbit.hpp"
#include "theory/phase_diagram.hpp"
#include "theory/spin_rate.hpp"

namespace regolith::app {

namespace {

using io::Record;

constexpr double default_friction_angle_deg = 35.0;
constexpr double default_filling_fraction = 0.55;

double friction_angle_rad(double degrees) {
  require_open_interval("--friction-angle", degrees, 0.0, 90.0, "deg");
  return degrees_to_radians(degrees);
}

double checked_bond(double bond) {
  require_non_negative("--bond", bond);
  return bond;
}

Record degrees_or_null(std::optional<double> radians) {
  return radians ? Record(radians_to_degrees(*radians)) : Record(nullptr);
}

Record interval_record(const theory::LatitudeInterval& interval) {
  return Record{{"mode", theory::to_string(interval.mode)},
                {"latitude_lo_deg", radians_to_degrees(interval.lo)},
                {"latitude_hi_deg", radians_to_degrees(interval.hi)}};
}

std::string intervals_text(const std::vector<theory::LatitudeInterval>& intervals) {
  std::vector<std::string> parts;
  for (const auto& interval : intervals) {
    parts.push_back(fmt::format("{}[{:.4g}..{:.4g}]", theory::to_string(interval.mode),
                                radians_to_degrees(interval.lo), radians_to_degrees(interval.hi)));
  }
  return parts.empty() ? "none" : fmt::format("{}", fmt::join(parts, ";"));
}

// Each subcommand keeps its options alive in a struct owned by the callback.
template <class Options>
CLI::App* add_command(CLI::App& parent, const std::string& name, const std::string& description,
                      std::shared_ptr<Options> options) {
  CLI::App* command = parent.add_subcommand(name, description);
  options->output.add_to(*command);
  return command;
}

struct FailureSpinOptions {
  double bond = 0.0;
  double friction_angle_deg = default_friction_angle_deg;
  std::string latitudes = "0:90:1";
  OutputOptions output;
};

void run_failure_spin(const FailureSpinOptions& o) {
  const double bond = checked_bond(o.bond);
  const double friction = friction_angle_rad(o.friction_angle_deg);
  Record rows = Record::array();
  for (double latitude_deg : parse_latitude_list(o.latitudes, "--latitudes")) {
    const auto failure = theory::failure_spin(degrees_to_radians(latitude_deg), bond, friction);
    rows.push_back({{"latitude_deg", latitude_deg},
                    {"spin", failure.spin},
                    {"mode", theory::to_string(failure.mode)}});
  }
  emit(rows, o.output);
}

struct FirstFailureOptions {
  double bond = 0.0;
  double friction_angle_deg = default_friction_angle_deg;
  OutputOptions output;
};

void run_first_failure(const FirstFailureOptions& o) {
  const double bond = checked_bond(o.bond);
  const auto first = theory::first_failure(bond, friction_angle_rad(o.friction_angle_deg));
  emit(Record{{"bond", bond},
              {"friction_angle_deg", o.friction_angle_deg},
              {"latitude_deg", radians_to_degrees(first.latitude_lo)},
              {"latitude_band_deg",
               {radians_to_degrees(first.latitude_lo), radians_to_degrees(first.latitude_hi)}},
              {"spin", first.spin},
              {"mode", theory::to_string(first.mode)}},
       o.output);
}

struct FailedRegionOptions {
  double bond = 0.0;
  double spin = 0.0;
  double friction_angle_deg = default_friction_angle_deg;
  OutputOptions output;
};

void run_failed_region(const FailedRegionOptions& o) {
  const double bond = checked_bond(o.bond);
  require_non_negative("--spin", o.spin);
  Record rows = Record::array();
  for (const auto& interval :
       theory::failed_region(o.spin, bond, friction_angle_rad(o.friction_angle_deg))) {
    rows.push_back(interval_record(interval));
  }
  if (rows.empty() && o.output.parsed_format() == io::OutputFormat::table) {
    emit_text(fmt::format("nothing has failed at spin {} (B = {})\n", format_number(o.spin),
                          format_number(bond)),
              o.output);
    return;
  }
  emit(rows, o.output);
}

struct OrbitOptions {
  double latitude_deg = 0.0;
  double spin = 0.0;
  OutputOptions output;
};

void run_orbit(const OrbitOptions& o) {
  require_closed_interval("--latitude", o.latitude_deg, -90.0, 90.0, "deg");
  require_non_negative("--spin", o.spin);
  const double latitude = degrees_to_radians(o.latitude_deg);
  const double x = std::pow(o.spin * std::cos(latitude), 2);
  if (x < 1.0) {
    throw InputError(fmt::format(
        "--spin {} at --latitude {}: (spin cos(latitude))^2 = {} < 1, so the grain is still "
        "pressed to the surface and does not enter orbit; it needs --spin >= {}",
        format_number(o.spin), format_number(o.latitude_deg), format_number(x),
        format_number(theory::transition_spin(latitude))));
  }
  const auto orbit = theory::fission_orbit(latitude, o.spin);
  emit(Record{{"e", orbit.eccentricity},
              {"a_over_r", orbit.semi_major_axis_over_radius},
              {"energy_over_mu_r", orbit.energy_over_mu_r},
              {"apoapsis_over_r", orbit.apoapsis_over_radius},
              {"inclination_deg", radians_to_degrees(orbit.inclination)},
              {"argument_of_periapsis_deg", radians_to_degrees(orbit.argument_of_periapsis)},
              {"bound", orbit.bound}},
       o.output);
}

struct EscapeLatitudeOptions {
  double bond = 0.0;
  OutputOptions output;
};

void run_escape_latitude(const EscapeLatitudeOptions& o) {
  const double bond = checked_bond(o.bond);
  emit(Record{{"bond", bond}, {"latitude_deg", degrees_or_null(theory::escape_latitude(bond))}},
       o.output);
}

struct BondOptions {
  std::optional<double> cohesion;
  std::optional<double> tensile_strength;
  double filling_fraction = default_filling_fraction;
  double friction_angle_deg = default_friction_angle_deg;
  double density = 0.0;
  double grain_size = 0.0;
  double body_radius = 0.0;
  bool paper_approximation = false;
  OutputOptions output;
};

theory::GravityModel gravity_model(bool paper_approximation) {
  return paper_approximation ? theory::GravityModel::paper_approximation
                             : theory::GravityModel::exact;
}

std::string_view gravity_name(theory::GravityModel model) {
  return model == theory::GravityModel::exact ? "exact" : "paper-approximation";
}

void run_bond(const BondOptions& o) {
  const double friction = friction_angle_rad(o.friction_angle_deg);
  require_open_interval("--filling-fraction", o.filling_fraction, 0.0, 1.0 + 1e-15);
  require_positive("--density", o.density, "kg/m^3");
  require_positive("--grain-size", o.grain_size, "m");
  require_positive("--body-radius", o.body_radius, "m");
  // Walk the chain both ways, so the user sees every strength whichever one was given.
  const double angle_factor = std::cos(pi / 4.0) / std::sqrt(3.0);
  double contact = 0.0;
  double aggregate = 0.0;
  double cohesion = 0.0;
  if (o.tensile_strength) {
    require_non_negative("--tensile-strength", *o.tensile_strength, "Pa");
    contact = *o.tensile_strength;
    aggregate = theory::aggregate_tensile_strength(contact, o.filling_fraction);
    cohesion = theory::cohesion_from_tensile_strength(aggregate, friction);
  } else {
    require_non_negative("--cohesion", *o.cohesion, "Pa");
    cohesion = *o.cohesion;
    aggregate = cohesion / std::tan(friction);
    contact = aggregate / (o.filling_fraction * angle_factor);
  }
  const auto model = gravity_model(o.paper_approximation);
  emit(
      Record{{"bond", theory::bond_number(cohesion, o.density, o.grain_size, o.body_radius, model)},
             {"contact_tensile_strength_pa", contact},
             {"aggregate_tensile_strength_pa", aggregate},
             {"cohesion_pa", cohesion},
             {"surface_gravity_m_s2", theory::surface_gravity(o.density, o.body_radius, model)},
             {"grain_size_at_unit_bond_m", cohesion > 0.0
                                               ? Record(theory::grain_size_at_unit_bond(
                                                     cohesion, o.density, o.body_radius, model))
                                               : Record(nullptr)},
             {"gravity", gravity_name(model)}},
      o.output);
}

struct SpinOptions {
  std::optional<double> period_h;
  std::optional<double> spin;
  double density = 0.0;
  OutputOptions output;
};

void run_spin(const SpinOptions& o) {
  require_positive("--density", o.density, "kg/m^3");
  double period_s = 0.0;
  if (o.period_h) {
    require_positive("--period", *o.period_h, "h");
    period_s = *o.period_h * seconds_per_hour;
  } else {
    require_positive("--spin", *o.spin);
    period_s = theory::period_from_spin(*o.spin, o.density);
  }
  const double omega = 2.0 * pi / period_s;
  emit(Record{{"period_h", period_s / seconds_per_hour},
              {"omega_rad_s", omega},
              {"spin", theory::spin_from_period(period_s, o.density)},
              {"surface_orbit_rate_rad_s", theory::surface_orbit_rate(o.density)},
              {"density_kg_m3", o.density}},
       o.output);
}

struct PhaseDiagramOptions {
  double friction_angle_deg = default_friction_angle_deg;
  double bond_min = 1e-3;
  double bond_max = 1e2;
  int points = 51;
  OutputOptions output;
};

void run_phase_diagram(const PhaseDiagramOptions& o) {
  const double friction = friction_angle_rad(o.friction_angle_deg);
  require_positive("--bond-min", o.bond_min);
  require_positive("--bond-max", o.bond_max);
  if (!(o.bond_max > o.bond_min)) {
    throw InputError(fmt::format("--bond-max = {}: must exceed --bond-min = {}",
                                 format_number(o.bond_max), format_number(o.bond_min)));
  }
  require_closed_interval("--points", o.points, 2, 100000);
  Record rows = Record::array();
  for (int i = 0; i < o.points; ++i) {
    const double bond =
        o.bond_min * std::pow(o.bond_max / o.bond_min, static_cast<double>(i) / (o.points - 1));
    const auto first = theory::first_failure(bond, friction);
    rows.push_back(
        {{"bond", bond},
         {"complex_latitude_deg", radians_to_degrees(theory::complex_line_latitude(bond))},
         {"escape_latitude_deg", degrees_or_null(theory::escape_latitude(bond))},
         {"first_failure_latitude_deg", radians_to_degrees(first.latitude_lo)},
         {"first_failure_latitude_hi_deg", radians_to_degrees(first.latitude_hi)},
         {"first_failure_spin", first.spin},
         {"first_failure_mode", theory::to_string(first.mode)}});
  }
  emit(rows, o.output);
}

struct SurveyOptions {
  std::string catalog;
  double grain_size = 0.0;
  double cohesion = 0.0;
  double density = 0.0;
  double friction_angle_deg = default_friction_angle_deg;
  std::string min_quality = "2-";
  bool include_period_limits = false;
  bool exclude_wide_field_surveys = false;
  bool paper_approximation = false;
  std::string shapes;
  OutputOptions output;
};

// The shape theory's verdict for a catalog body with a model (docs/shapes.md), beside the
// sphere's: the same cohesion, grain size, density and friction angle, at the body's period.
Record shape_columns(const io::IndexedShape& model, const theory::RegolithMaterial& material,
                     double period_s) {
  const shape::Polyhedron read = shape::read_obj(model.file, model.unit);
  const shape::Polyhedron mesh = shape::in_principal_frame(read, shape::mass_properties(read));
  const shape::SurfaceModel surface(mesh, material.density);
  const double bond =
      shape::bond_number(surface, material.cohesion, material.density, material.grain_size);
  const double spin = 2.0 * pi / period_s;
  const auto failures = shape::facet_failures(surface, bond, material.friction_angle,
                                              3.0 * surface.spin_unit());
  const shape::BodyFailure body = shape::body_failure(surface, failures, {spin});
  const bool fails = std::isfinite(body.first_spun.spin);
  const double first_period_h =
      fails && body.first_spun.spin > 0.0 ? 2.0 * pi / body.first_spun.spin / seconds_per_hour
                                          : std::numeric_limits<double>::infinity();
  return Record{
      {"shape_model", model.file.filename().string()},
      {"shape_bond", bond},
      {"shape_failed_at_rest_area_fraction", body.failed_at_rest_area_fraction},
      {"shape_first_failure_period_h", first_period_h},
      {"shape_first_failure_mode", theory::to_string(body.first_spun.mode)},
      {"shape_first_failure_latitude_deg",
       fails ? Record(radians_to_degrees(surface.latitude(body.first_spun_facet))) : Record()},
      {"shape_failed_area_fraction", body.failed_area_fraction.front()}};
}

Record no_shape_columns() {
  return Record{{"shape_model", nullptr},
                {"shape_bond", nullptr},
                {"shape_failed_at_rest_area_fraction", nullptr},
                {"shape_first_failure_period_h", nullptr},
                {"shape_first_failure_mode", nullptr},
                {"shape_first_failure_latitude_deg", nullptr},
                {"shape_failed_area_fraction", nullptr}};
}

void run_survey(const SurveyOptions& o) {
  theory::RegolithMaterial material{o.cohesion, o.density, o.grain_size,
                                    friction_angle_rad(o.friction_angle_deg),
                                    gravity_model(o.paper_approximation)};
  require_non_negative("--cohesion", o.cohesion, "Pa");
  require_positive("--density", o.density, "kg/m^3");
  require_positive("--grain-size", o.grain_size, "m");
  if (o.catalog.empty())
    throw InputError("no --catalog given and no shipped catalog found (REGOLITH_DATA unset or "
                     "not a folder, and no ../share/regolith/data beside the binary)");
  io::CatalogFilter filter;
  filter.min_quality = io::QualityCode::parse(o.min_quality, "--min-quality");
  filter.include_period_limits = o.include_period_limits;
  filter.include_wide_field_surveys = !o.exclude_wide_field_surveys;
  const auto format = o.output.parsed_format();
  const auto selection = io::read_lcdb_catalog(o.catalog, filter);
  std::map<std::string, io::IndexedShape> shapes;
  if (!o.shapes.empty()) shapes = io::read_shape_index(o.shapes);
  std::size_t with_shape = 0;

  Record asteroids = Record::array();
  std::map<std::string, std::size_t> counts{
      {"intact", 0}, {"landslide", 0}, {"fission", 0}, {"escape", 0}};
  for (const auto& entry : selection.entries) {
    const auto a = theory::assess_asteroid(entry.diameter_km * 1e3,
                                           entry.period_h * seconds_per_hour, material);
    const auto kind = theory::to_string(theory::outcome(a));
    ++counts[std::string(kind)];
    Record failed = Record::array();
    for (const auto& interval : a.failed) failed.push_back(interval_record(interval));
    asteroids.push_back(
        {{"number", entry.number},
         {"name", entry.name},
         {"designation", entry.designation},
         {"diameter_km", entry.diameter_km},
         {"period_h", entry.period_h},
         {"quality", entry.quality},
         {"spin", a.spin},
         {"bond", a.bond},
         {"first_failure_spin", a.first_failure.spin},
         {"first_failure_mode", theory::to_string(a.first_failure.mode)},
         {"prediction", kind},
         {"failed_latitudes_deg",
          format == io::OutputFormat::json ? failed : Record(intervals_text(a.failed))},
         {"retained_cap_latitude_deg", radians_to_degrees(a.retained_cap_latitude)},
         {"equatorial_ejecta_escape", a.equatorial_ejecta_escape}});
    if (o.shapes.empty()) continue;
    const auto model = entry.number.empty() ? shapes.end() : shapes.find(entry.number);
    const Record extra = model == shapes.end()
                             ? no_shape_columns()
                             : shape_columns(model->second, material,
                                             entry.period_h * seconds_per_hour);
    with_shape += model != shapes.end();
    asteroids.back().update(extra);
  }

  Record summary{{"rows", selection.rows},
                 {"assessed", selection.entries.size()},
                 {"skipped_no_diameter", selection.skipped_no_diameter},
                 {"skipped_no_period", selection.skipped_no_period},
                 {"skipped_quality", selection.skipped_quality},
                 {"skipped_period_limit", selection.skipped_period_limit},
                 {"skipped_wide_field_survey", selection.skipped_survey},
                 {"intact", counts["intact"]},
                 {"landslide", counts["landslide"]},
                 {"fission", counts["fission"]},
                 {"escape", counts["escape"]}};
  if (!o.shapes.empty()) summary["with_shape_model"] = with_shape;
  Record parameters{{"catalog", o.catalog},
                    {"grain_size_m", o.grain_size},
                    {"cohesion_pa", o.cohesion},
                    {"density_kg_m3", o.density},
                    {"friction_angle_deg", o.friction_angle_deg},
                    {"min_quality", o.min_quality},
                    {"gravity", gravity_name(material.gravity)}};
  switch (format) {
    case io::OutputFormat::json:
      emit(Record{{"parameters", parameters}, {"summary", summary}, {"asteroids", asteroids}},
           o.output);
      break;
    case io::OutputFormat::csv:
      std::cerr << "survey summary:\n" << io::render(summary, io::OutputFormat::table);
      emit(asteroids, o.output);
      break;
    case io::OutputFormat::table:
      emit_text(io::render(parameters, format) + "\n" + io::render(summary, format) + "\n" +
                    io::render(asteroids, format),
                o.output);
      break;
  }
}

}  // namespace

std::vector<double> parse_latitude_list(const std::string& text, const std::string& option) {
  auto number = [&](const std::string& part) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size()) {
      throw InputError(fmt::format("{} = '{}': '{}' is not a number; use start:stop:step or a,b,c",
                                   option, text, part));
    }
    return value;
  };
  std::vector<double> values;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t colon; (colon = text.find(':', start)) != std::string::npos;
         start = colon + 1) {
      parts.push_back(text.substr(start, colon - start));
    }
    parts.push_back(text.substr(start));
    if (parts.size() != 3) {
      throw InputError(fmt::format("{} = '{}': expected start:stop:step", option, text));
    }
    const double first = number(parts[0]);
    const double last = number(parts[1]);
    const double step = number(parts[2]);
    if (!(step > 0.0) || last < first) {
      throw InputError(fmt::format("{} = '{}': needs step > 0 and stop >= start", option, text));
    }
    const auto count = static_cast<long>(std::floor((last - first) / step + 1e-9)) + 1;
    if (count > 1000000) {
      throw InputError(fmt::format("{} = '{}': more than 1e6 latitudes", option, text));
    }
    for (long i = 0; i < count; ++i) values.push_back(first + static_cast<double>(i) * step);
  } else {
    std::size_t start = 0;
    for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos;
         start = comma + 1) {
      values.push_back(number(text.substr(start, comma - start)));
    }
    values.push_back(number(text.substr(start)));
  }
  for (double v : values) require_closed_interval(option, v, -90.0, 90.0, "deg");
  return values;
}

void add_theory_commands(CLI::App& app, const std::string& default_catalog) {
  CLI::App* theory = app.add_subcommand(
      "theory",
      "The analytic failure theory (Sanchez & Scheeres): spins are the non-dimensional "
      "Omega = omega / sqrt(mu / R^3), angles in degrees");
  theory->require_subcommand(1);

  {
    auto o = std::make_shared<FailureSpinOptions>();
    auto* c = add_command(*theory, "failure-spin",
                          "Failure spin and mode at each latitude for a Bond number", o);
    c->add_option("--bond", o->bond, "Bond number B >= 0")->required();
    c->add_option("--friction-angle", o->friction_angle_deg, "Angle of friction [deg], in (0, 90)")
        ->capture_default_str();
    c->add_option("--latitudes", o->latitudes, "Latitudes [deg]: start:stop:step or a,b,c")
        ->capture_default_str();
    c->callback([o] { run_failure_spin(*o); });
  }
  {
    auto o = std::make_shared<FirstFailureOptions>();
    auto* c =
        add_command(*theory, "first-failure", "Where and at which spin the surface fails first", o);
    c->add_option("--bond", o->bond, "Bond number B >= 0")->required();
    c->add_option("--friction-angle", o->friction_angle_deg, "Angle of friction [deg], in (0, 90)")
        ->capture_default_str();
    c->callback([o] { run_first_failure(*o); });
  }
  {
    auto o = std::make_shared<FailedRegionOptions>();
    auto* c = add_command(*theory, "failed-region",
                          "Latitude intervals that have failed at a spin, with their modes", o);
    c->add_option("--bond", o->bond, "Bond number B >= 0")->required();
    c->add_option("--spin", o->spin, "Non-dimensional spin Omega >= 0")->required();
    c->add_option("--friction-angle", o->friction_angle_deg, "Angle of friction [deg], in (0, 90)")
        ->capture_default_str();
    c->callback([o] { run_failed_region(*o); });
  }
  {
    auto o = std::make_shared<OrbitOptions>();
    auto* c = add_command(*theory, "orbit",
                          "Orbit of a grain released at a latitude with the surface speed", o);
    c->add_option("--latitude", o->latitude_deg, "Latitude [deg], in [-90, 90]")->required();
    c->add_option("--spin", o->spin, "Non-dimensional spin Omega")->required();
    c->callback([o] { run_orbit(*o); });
  }
  {
    auto o = std::make_shared<EscapeLatitudeOptions>();
    auto* c = add_command(*theory, "escape-latitude",
                          "Highest latitude whose fission ejecta escape (null for B < 1)", o);
    c->add_option("--bond", o->bond, "Bond number B >= 0")->required();
    c->callback([o] { run_escape_latitude(*o); });
  }
  {
    auto o = std::make_shared<BondOptions>();
    auto* c =
        add_command(*theory, "bond", "Bond number of a grain from the regolith's strength", o);
    auto* cohesion = c->add_option("--cohesion", o->cohesion, "Cohesion sigma_c [Pa]");
    auto* tensile = c->add_option("--tensile-strength", o->tensile_strength,
                                  "Grain-grain contact tensile strength sigma_yy [Pa]");
    cohesion->excludes(tensile);
    tensile->excludes(cohesion);
    c->add_option("--filling-fraction", o->filling_fraction, "Bulk filling fraction phi, in (0, 1]")
        ->capture_default_str();
    c->add_option("--friction-angle", o->friction_angle_deg, "Angle of friction [deg], in (0, 90)")
        ->capture_default_str();
    c->add_option("--density", o->density, "Grain and body density [kg/m^3]")->required();
    c->add_option("--grain-size", o->grain_size, "Grain size d [m]")->required();
    c->add_option("--body-radius", o->body_radius, "Body radius R [m]")->required();
    c->add_flag("--paper-approximation", o->paper_approximation,
                "Surface gravity 4 G rho R (the paper's rounding) instead of (4/3) pi G rho R");
    c->callback([o, cohesion, tensile] {
      if (cohesion->count() == 0 && tensile->count() == 0) {
        throw InputError("bond: give one of --cohesion PA or --tensile-strength PA");
      }
      run_bond(*o);
    });
  }
  {
    auto o = std::make_shared<SpinOptions>();
    auto* c = add_command(*theory, "spin",
                          "Convert a rotation period to the non-dimensional spin, or back", o);
    auto* period = c->add_option("--period", o->period_h, "Rotation period [h]");
    auto* spin = c->add_option("--spin", o->spin, "Non-dimensional spin Omega");
    period->excludes(spin);
    spin->excludes(period);
    c->add_option("--density", o->density, "Bulk density [kg/m^3]")->required();
    c->callback([o, period, spin] {
      if (period->count() == 0 && spin->count() == 0) {
        throw InputError("spin: give one of --period H or --spin OMEGA");
      }
      run_spin(*o);
    });
  }
  {
    auto o = std::make_shared<PhaseDiagramOptions>();
    auto* c = add_command(*theory, "phase-diagram",
                          "Phase-diagram lines over log-spaced Bond numbers", o);
    c->add_option("--friction-angle", o->friction_angle_deg, "Angle of friction [deg], in (0, 90)")
        ->capture_default_str();
    c->add_option("--bond-min", o->bond_min, "Smallest Bond number")->capture_default_str();
    c->add_option("--bond-max", o->bond_max, "Largest Bond number")->capture_default_str();
    c->add_option("--points", o->points, "Number of Bond numbers")->capture_default_str();
    c->callback([o] { run_phase_diagram(*o); });
  }
  {
    auto o = std::make_shared<SurveyOptions>();
    o->catalog = default_catalog;
    auto* c = add_command(*theory, "survey",
                          "Apply the theory to every asteroid of a spin catalog (LCDB layout)", o);
    c->add_option("--catalog", o->catalog, "Catalog CSV (LCDB columns)")->capture_default_str();
    c->add_option("--grain-size", o->grain_size, "Grain size d [m]")->required();
    c->add_option("--cohesion", o->cohesion, "Cohesion sigma_c [Pa]")->required();
    c->add_option("--density", o->density, "Grain and bulk density [kg/m^3]")->required();
    c->add_option("--friction-angle", o->friction_angle_deg, "Angle of friction [deg], in (0, 90)")
        ->capture_default_str();
    c->add_option("--min-quality", o->min_quality,
                  "Lowest LCDB period quality U kept (1- 1 1+ 2- 2 2+ 3- 3)")
        ->capture_default_str();
    c->add_flag("--include-period-limits", o->include_period_limits,
                "Keep periods that are only bounds (LCDB period flag > < or U)");
    c->add_flag("--exclude-wide-field-surveys", o->exclude_wide_field_surveys,
                "Drop survey-only periods (SWF, DWF), which the LCDB asks to use with caution");
    c->add_flag("--paper-approximation", o->paper_approximation,
                "Surface gravity 4 G rho R (the paper's rounding)");
    c->add_option("--shapes", o->shapes,
                  "Folder of shape models with an index.csv (e.g. data/shapes): bodies with a "
                  "model also get the shape theory's failure (shape_* columns, docs/shapes.md)");
    c->callback([o] { run_survey(*o); });
  }
}

}  // namespace regolith::app
