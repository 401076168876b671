#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "io/output_folder.hpp"
#include "lune/bed_measures.hpp"
#include "lune/lune_config.hpp"
#include "lune/lune_run.hpp"
#include "lune/scenario.hpp"
#include "lune/sphere_scenario.hpp"
#include "scenario/shell_gravity.hpp"
#include "sphere/shell_packing.hpp"

namespace regolith::testing {
namespace {

namespace fs = std::filesystem;
using lune::SphereScenario;

// The full sphere as a scenario of the one driver (lune/sphere_scenario.hpp): its packing, its
// surface coordinates, its stages' fields against the theory, its bed's tags and measures, and
// a run of it through the driver that stops, resumes and ends where an unbroken run ends.

// A shell of 1.8-2.2 cm grains, 4.5 cm thick, on a core of `core_radius` [m].
std::string sphere_config(double core_radius) {
  return "scenario = \"sphere\"\n[body]\ncore_radius = " + std::to_string(core_radius) +
         "\nregolith_thickness = 0.045\n[grains]\ndiameter_min = 0.018\ndiameter_max = 0.022\n";
}
const std::string small_sphere = sphere_config(0.1);

lune::LuneConfig config_of(const std::string& text) {
  return lune::parse_lune_config(text, "test.toml", ".");
}

Vec3 at_latitude(double radius, double latitude, double longitude) {
  return radius * Vec3{std::cos(latitude) * std::cos(longitude),
                       std::cos(latitude) * std::sin(longitude), std::sin(latitude)};
}

TEST(ShellPacking, TheLeastSpacingIsTheBruteForceOne) {
  for (const std::size_t count : {2u, 17u, 400u}) {
    const auto points = sphere::fibonacci_sphere(count, 0.3);
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t j = i + 1; j < points.size(); ++j) {
        least = std::min(least, norm(points[j] - points[i]));
      }
    }
    EXPECT_EQ(sphere::least_spacing(points, 0.3), least) << count;
  }
}

sphere::ShellPackingSpec packing_spec(std::size_t count, double diameter_min, double diameter_max,
                                      double spacing) {
  sphere::ShellPackingSpec spec;
  spec.core_radius = 0.15;
  spec.count = count;
  spec.diameter_min = diameter_min;
  spec.diameter_max = diameter_max;
  spec.spacing = spacing;
  spec.density = 3200.0;
  return spec;
}

TEST(ShellPacking, GrainsStartApartAboveTheCoreAndFillFromTheEquator) {
  const sphere::ShellPackingSpec spec = packing_spec(1500, 0.018, 0.022, 2.1 * 0.022);
  const sphere::ShellPacking packing = sphere::shell_packing(spec);
  const state::ParticleState& g = packing.grains;
  ASSERT_EQ(g.owned, spec.count);
  double least = std::numeric_limits<double>::infinity(), top = 0.0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    EXPECT_EQ(g.id[i], i);
    EXPECT_GE(g.radius[i], 0.5 * spec.diameter_min);
    EXPECT_LE(g.radius[i], 0.5 * spec.diameter_max);
    // Half a spacing above the core: no grain touches it at the start.
    EXPECT_GT(norm(g.position[i]) - g.radius[i], spec.core_radius);
    top = std::max(top, norm(g.position[i]) - spec.core_radius + g.radius[i]);
    for (std::size_t j = i + 1; j < g.owned; ++j) {
      least = std::min(least, norm(g.position[j] - g.position[i]));
    }
  }
  // Within a sphere the lattice keeps the spacing; between spheres the layer distance
  // spacing sqrt(2/3) is the least a pair can be apart (1e-12: the rounding of the radii).
  EXPECT_GE(least, spec.spacing * std::sqrt(2.0 / 3.0) * (1.0 - 1e-12));
  EXPECT_GT(least, spec.diameter_max);
  EXPECT_DOUBLE_EQ(packing.top, top);
  // The last sphere is partial and filled from the equator out: its highest |z| is below its
  // radius (some polar sites are left empty).
  double outermost = 0.0;
  for (std::size_t i = 0; i < g.owned; ++i) outermost = std::max(outermost, norm(g.position[i]));
  double polar = 0.0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (norm(g.position[i]) > outermost - 1e-9) polar = std::max(polar, std::abs(g.position[i].z));
  }
  EXPECT_LT(polar, 0.99 * outermost);
}

TEST(ShellPacking, RefusesGrainsThatCannotBePacked) {
  sphere::ShellPackingSpec spec = packing_spec(10, 0.02, 0.03, 0.025);  // spacing below d_max
  EXPECT_THROW(sphere::shell_packing(spec), InputError);
  spec.spacing = 0.2;
  spec.diameter_max = 0.2;
  EXPECT_THROW(sphere::shell_packing(spec), InputError);
}

TEST(SphereConfig, TheCountFillsTheShellAndWrongKeysAreRefused) {
  const lune::LuneConfig c = config_of(small_sphere);
  EXPECT_EQ(c.scenario, "sphere");
  // phi (4 pi / 3) (R2^3 - R1^3) / <V>, <V> = pi/6 <d^3> for d uniform in [d_min, d_max].
  const double mean_cube = (std::pow(0.022, 4) - std::pow(0.018, 4)) / (4.0 * 0.004);
  const double expected =
      0.55 * 4.0 / 3.0 * pi * (std::pow(0.145, 3) - std::pow(0.1, 3)) / (pi / 6.0 * mean_cube);
  EXPECT_NEAR(static_cast<double>(c.grains.count), expected, 0.5);
  EXPECT_EQ(c.width_angle, 0.0);
  // The resolved config reads back to the same run.
  const lune::LuneConfig again = config_of(lune::resolved_toml(c));
  EXPECT_EQ(again.scenario, "sphere");
  EXPECT_EQ(again.grains.count, c.grains.count);
  EXPECT_EQ(lune::resolved_toml(again), lune::resolved_toml(c));

  try {
    config_of("scenario = \"cube\"\n");
    ADD_FAILURE() << "an unknown scenario was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lune, sphere"), std::string::npos) << e.what();
  }
  try {
    config_of("scenario = \"sphere\"\n[body]\ncore_radius = 1e5\nregolith_thickness = 100.0\n");
    ADD_FAILURE() << "a shell of 1e17 grains was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grains.count"), std::string::npos) << e.what();
  }
  try {
    config_of(small_sphere + "[lune]\nwidth_angle_deg = 10.0\n");
    ADD_FAILURE() << "a lune width on a sphere was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lune.width_angle_deg"), std::string::npos) << e.what();
  }
}

TEST(SphereScenarioCoordinates, LatitudeHeightAndSpeedsOfAPoint) {
  const lune::LuneConfig c = config_of(small_sphere);
  const SphereScenario s(c);
  // Tolerances: a few roundings (2.2e-16 relative each) of values of order 1 rad, 0.4 m/s,
  // 0.1 m (1e-16) and 2.3e-4 m/s (1e-18).
  for (const double lat_deg : {-75.0, -20.0, 0.0, 33.0, 89.0}) {
    for (const double lon : {0.3, 2.5, -1.9}) {
      const double lat = lat_deg * pi / 180.0;
      const Vec3 x = at_latitude(0.117, lat, lon);
      EXPECT_NEAR(s.latitude(x), lat, 1e-15);
      EXPECT_NEAR(s.height(x), 0.017, 1e-16);
      const Vec3 up = (1.0 / 0.117) * x;
      const Vec3 east{-std::sin(lon), std::cos(lon), 0.0};
      const Vec3 v = 0.3 * up + 0.4 * east;
      EXPECT_NEAR(s.upward_speed(x, v), 0.3, 1e-15);
      EXPECT_NEAR(s.horizontal_speed(x, v), 0.4, 1e-15);
      EXPECT_EQ(s.side_clearance(x), std::numeric_limits<double>::infinity());
      // A grain at rest in the spinning frame moves east at omega r cos(lat) in inertial space.
      const lune::OrbitState o = s.orbit_state(x, {}, 2e-3);
      EXPECT_NEAR(o.radius, 0.117, 1e-16);
      EXPECT_NEAR(o.latitude, lat, 1e-15);
      EXPECT_NEAR(dot(o.velocity, east), 2e-3 * 0.117 * std::cos(lat), 1e-18);
      EXPECT_NEAR(norm(o.velocity), 2e-3 * 0.117 * std::cos(lat), 1e-18);
    }
  }
}

// The run stage's fields on a free grain: the theory's radial -g(r) + omega^2 r cos^2 and
// tangential omega^2 r cos sin toward the equator; a settling stage's: g toward the centre.
TEST(SphereScenarioStages, AFreeGrainFeelsTheTheorysAccelerationAndTheLidHoldsTheShell) {
  const lune::LuneConfig c = config_of(small_sphere);
  const SphereScenario s(c);
  const double omega = 1.2 * c.body.spin_unit();
  const scenario::SpinSchedule spin = scenario::SpinSchedule::constant(omega);
  lune::StageSpec run;
  run.kind = lune::StageSpec::Kind::run;
  lune::StageSetting at;
  at.spin = &spin;
  sim::SimulationSetup setup;
  s.add_walls_and_fields(run, at, setup);
  ASSERT_EQ(setup.walls.size(), 1u);  // the core; no lid, no side walls
  for (const double lat_deg : {-60.0, -10.0, 0.0, 27.5, 80.0}) {
    const double lat = lat_deg * pi / 180.0, r = 0.11, lon = 0.7;
    state::ParticleState g;
    g.add_grain(0, at_latitude(r, lat, lon), {}, {}, 0.01, 3200.0, false);
    std::vector<Vec3> force(1);
    for (const auto& field : setup.fields) field->add_forces(g, 0.0, {0, 1}, force);
    const Vec3 a = (1.0 / g.mass[0]) * force[0];
    const Vec3 up = at_latitude(1.0, lat, lon);
    const Vec3 north{-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat)};
    const double gr = scenario::shell_gravity(c.body.shell(), r);
    // Rounding of a few operations on numbers of order g: 1e-14 of g.
    EXPECT_NEAR(dot(a, up), -gr + omega * omega * r * std::cos(lat) * std::cos(lat), 1e-14 * gr)
        << lat_deg;
    EXPECT_NEAR(dot(a, north), -omega * omega * r * std::cos(lat) * std::sin(lat), 1e-14 * gr)
        << lat_deg;
  }

  lune::StageSpec settle;
  settle.gravity = 0.0981;
  lune::StageSetting lidded;
  lidded.lid = 0.05;
  sim::SimulationSetup settling;
  s.add_walls_and_fields(settle, lidded, settling);
  ASSERT_EQ(settling.walls.size(), 2u);
  ASSERT_EQ(settling.fields.size(), 1u);  // no drag asked for, no spin
  state::ParticleState g;
  const Vec3 x = at_latitude(0.12, 0.4, -2.0);
  g.add_grain(0, x, {}, {}, 0.01, 3200.0, false);
  std::vector<Vec3> force(1);
  settling.fields[0]->add_forces(g, 0.0, {0, 1}, force);
  const Vec3 expected = (-0.0981 * g.mass[0] / 0.12) * x;
  // The same products in another order: a few roundings, 1e-15 of the force; the walls'
  // distances are differences of lengths of order 0.1 m (1e-15 m).
  EXPECT_NEAR(norm(force[0] - expected), 0.0, 1e-15 * norm(expected));
  Vec3 normal;
  // The lid: a sphere 0.05 m above the core, the grains inside it.
  EXPECT_NEAR(settling.walls[1]->signed_distance(x, normal), 0.15 - 0.12, 1e-15);
  EXPECT_NEAR(dot(normal, (1.0 / 0.12) * x), -1.0, 1e-15);
  EXPECT_NEAR(settling.walls[0]->signed_distance(x, normal), 0.02, 1e-15);
}

TEST(SphereScenarioBed, FloorTopAndMeasuresOfAKnownShell) {
  const lune::LuneConfig c = config_of(small_sphere);
  const SphereScenario s(c);
  const double r = 0.01, r1 = c.body.core_radius;
  state::ParticleState g;
  const Vec3 here = at_latitude(1.0, 0.2, 0.1);
  g.add_grain(0, (r1 + r) * here, {}, {}, r, 3200.0, false);      // on the core
  g.add_grain(1, (r1 + 3 * r) * here, {}, {}, r, 3200.0, false);  // above it
  g.add_grain(2, (r1 + 5 * r) * at_latitude(1.0, 0.2 + 0.5 * r / (r1 + 5 * r), 0.1), {}, {}, r,
              3200.0, false);  // covers 1: offset r/2
  g.add_grain(3, (r1 + 3 * r) * at_latitude(1.0, -0.9, 2.0), {}, {}, r, 3200.0, false);  // alone
  EXPECT_EQ(s.fix_floor(g, 0.1 * 0.018), 1u);
  EXPECT_TRUE(g.fixed[0]);
  EXPECT_EQ(g.tag[0], lune::floor_layer);
  EXPECT_EQ(s.tag_uppermost(g), 2u);
  EXPECT_NE(g.tag[1], lune::uppermost_layer);
  EXPECT_EQ(g.tag[2], lune::uppermost_layer);
  EXPECT_EQ(g.tag[3], lune::uppermost_layer);

  // One Fibonacci sphere of equal grains at height h: the top is h + r in every bin.
  state::ParticleState shell;
  const double h = 0.012;
  const auto sites = sphere::fibonacci_sphere(300, r1 + h);
  for (std::size_t i = 0; i < sites.size(); ++i)
    shell.add_grain(i, sites[i], {}, {}, r, 3200.0, false);
  const lune::BedMeasures m = lune::measure_bed(s, shell, 2.0 * r);
  // Every top is |x| - R1 + r of points at R1 + h: a few roundings of lengths of 0.1 m.
  EXPECT_NEAR(m.thickness, h + r, 1e-15);
  EXPECT_NEAR(m.surface_range, 0.0, 1e-15);
  EXPECT_EQ(m.outside, 0u);
  EXPECT_EQ(m.max_wall_overlap, 0.0);  // r < h: no grain reaches into the core
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Settle once, then run the spin-up twice from the settled bed: once straight through, once
// stopped half way (a checkpoint) and resumed. The driver's resume is exact for any scenario:
// the final grains agree to the bit.
TEST(SphereRun, SettlesSpinsUpAndResumesBitForBit) {
  const fs::path dir =
      fs::temp_directory_path() / ("regolith_sphere_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // A small shell (some 500 grains) for the driver's runs.
  const std::string base = sphere_config(0.06) + R"(
[settle]
gravity_stages = [0.0981]
flatten_stages = 0
min_stage_time = 2.0
# A quicker settling than the default's (frictionless grains on a sphere take long to come to
# rest): what is tested is the driver, not the bed's quality.
kinetic_energy_threshold = 1e-4
drag_time = 0.5
[output]
snapshot_interval = 2.0
checkpoint_interval = 2.0
profile_interval = 0.5
)";
  lune::DriverOptions options;
  options.quiet = true;
  options.with_run = false;
  ASSERT_EQ(lune::start_lune_run(config_of(base), dir / "bed", options),
            lune::DriverResult::finished);
  EXPECT_EQ(io::read_manifest(dir / "bed").value("kind", ""), "sphere");
  const auto settled = nlohmann::json::parse(read_text(dir / "bed" / "summary.json"));
  EXPECT_EQ(settled.at("scenario"), "sphere");
  EXPECT_EQ(settled.at("settled").at("grains_outside"), 0);
  // The layer comes out near the thickness its grains were counted for: counted at a filling of
  // 0.55, a settled frictionless packing fills 0.58-0.69 with a rough top one grain deep
  // (2 cm of 4.5): within 30 %.
  const double thickness = settled.at("settled").at("thickness_m").get<double>();
  EXPECT_GT(thickness, 0.7 * 0.045);
  EXPECT_LT(thickness, 1.3 * 0.045);

  const std::string spin = base + "[run]\nsettled = \"" + (dir / "bed").string() + R"("
bond = 0.5
spin_up = true
spin_up_start = 1.0
spin_up_step = 0.5
spin_up_end = 3.0
spin_up_interval = 1.0
spin_up_ramp = 0.5
duration = 3.7
contact.youngs_modulus = 1e5
)";
  lune::DriverOptions run;
  run.quiet = true;
  ASSERT_EQ(lune::start_lune_run(config_of(spin), dir / "whole", run),
            lune::DriverResult::finished);
  run.stop_at_time = 2.3;
  ASSERT_EQ(lune::start_lune_run(config_of(spin), dir / "broken", run),
            lune::DriverResult::stopped);
  run.stop_at_time = std::numeric_limits<double>::infinity();
  ASSERT_EQ(lune::resume_lune_run(dir / "broken", run), lune::DriverResult::finished);
  EXPECT_EQ(read_text(dir / "whole" / "final_grains.csv"),
            read_text(dir / "broken" / "final_grains.csv"));
  EXPECT_EQ(read_text(dir / "whole" / "lost_grains.csv"),
            read_text(dir / "broken" / "lost_grains.csv"));
  EXPECT_EQ(read_text(dir / "whole" / "speed_profile.csv"),
            read_text(dir / "broken" / "speed_profile.csv"));
  const auto summary = nlohmann::json::parse(read_text(dir / "whole" / "summary.json"));
  EXPECT_EQ(summary.at("scenario"), "sphere");
  // The protocol's level at the end, 2.5 Omega_c (raised at 1, 2 and 3 s), in the ledger's last
  // row (its fourth column, written with 6 digits).
  std::istringstream rows(read_text(dir / "whole" / "energy.csv"));
  std::string row, last;
  while (std::getline(rows, row)) {
    if (!row.empty()) last = row;
  }
  std::istringstream cells(last);
  std::string cell;
  for (int k = 0; k < 4; ++k) std::getline(cells, cell, ',');
  EXPECT_NEAR(std::stod(cell), 2.5, 1e-5) << last;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regolith::testing
