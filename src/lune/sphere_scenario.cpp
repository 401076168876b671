#include "lune/sphere_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <fmt/format.h>

#include "core/angles.hpp"
#include "core/constants.hpp"
#include "dynamics/stokes_drag.hpp"
#include "sphere/body_spin.hpp"
#include "sphere/central_gravity.hpp"
#include "sphere/radial_shell_gravity.hpp"
#include "sphere/shell_packing.hpp"
#include "sphere/sphere_wall.hpp"

namespace regolith::lune {

namespace {

constexpr Vec3 centre{0.0, 0.0, 0.0};

Vec3 unit(const Vec3& x) {
  const double r = norm(x);
  return r > 0.0 ? (1.0 / r) * x : Vec3{0.0, 0.0, 1.0};
}

}  // namespace

double sphere_fill_volume(const BodyConfig& body) {
  const double r1 = body.core_radius, r2 = body.surface_radius();
  return body.filling_fraction * 4.0 / 3.0 * pi * (r2 * r2 * r2 - r1 * r1 * r1);
}

std::size_t sphere_fill_count(const BodyConfig& body, const GrainsConfig& grains) {
  return static_cast<std::size_t>(
      std::max(1.0, std::round(sphere_fill_volume(body) / grains.mean_volume())));
}

std::string SphereScenario::describe() const {
  return fmt::format(
      "sphere: {} grains, d = {}..{} m, core R1 = {:.4g} m, regolith {:.4g} m as a shell about "
      "the centre, spin axis z{}",
      c_.grains.count, c_.grains.diameter_min, c_.grains.diameter_max, c_.body.core_radius,
      c_.body.regolith_thickness,
      c_.grains.count == sphere_fill_count(c_.body, c_.grains) ? " (the count fills the layer)"
                                                               : "");
}

void SphereScenario::describe(nlohmann::json&) const {}

StartBed SphereScenario::initial_bed() const {
  sphere::ShellPackingSpec spec;
  spec.core_radius = c_.body.core_radius;
  spec.count = c_.grains.count;
  spec.diameter_min = c_.grains.diameter_min;
  spec.diameter_max = c_.grains.diameter_max;
  spec.spacing = c_.settle.lattice_spacing * c_.grains.diameter_max;
  spec.density = c_.body.grain_density;
  spec.seed = c_.grains.seed;
  sphere::ShellPacking packing = sphere::shell_packing(spec);
  StartBed bed;
  bed.grains = std::move(packing.grains);
  bed.lid = packing.top + c_.grains.diameter_max;
  return bed;
}

void SphereScenario::add_walls_and_fields(const StageSpec& st, const StageSetting& at,
                                          sim::SimulationSetup& setup) const {
  const double r1 = c_.body.core_radius;
  setup.walls.push_back(
      std::make_unique<sphere::SphereWall>(centre, r1, sphere::SphereSide::outside));
  if (at.lid > 0.0) {
    setup.walls.push_back(
        std::make_unique<sphere::SphereWall>(centre, r1 + at.lid, sphere::SphereSide::inside));
  }
  if (st.gravity > 0.0) {
    setup.fields.push_back(std::make_unique<sphere::CentralGravity>(st.gravity, centre, r1));
  } else {
    setup.fields.push_back(std::make_unique<sphere::RadialShellGravity>(c_.body.shell(), centre));
  }
  if (st.drag_time > 0.0)
    setup.fields.push_back(std::make_unique<dynamics::StokesDrag>(st.drag_time));
  if (at.spin) {
    sphere::BodySpinOptions frame;
    frame.centre = centre;
    frame.centrifugal = c_.run.centrifugal;
    frame.coriolis = c_.run.coriolis;
    frame.euler = c_.run.euler;
    setup.fields.push_back(
        std::make_unique<sphere::BodySpinField>(frame, *at.spin, c_.run.spin_up));
  }
}

double SphereScenario::latitude(const Vec3& x) const {
  return std::atan2(x.z, std::hypot(x.x, x.y));
}

double SphereScenario::upward_speed(const Vec3& x, const Vec3& v) const { return dot(v, unit(x)); }

double SphereScenario::horizontal_speed(const Vec3& x, const Vec3& v) const {
  const Vec3 up = unit(x);
  return norm(v - dot(v, up) * up);
}

double SphereScenario::side_clearance(const Vec3&) const {
  return std::numeric_limits<double>::infinity();
}

OrbitState SphereScenario::orbit_state(const Vec3& x, const Vec3& v, double omega) const {
  OrbitState s;
  s.position = x;
  s.radius = norm(x);
  s.latitude = latitude(x);
  s.velocity = v + cross(Vec3{0.0, 0.0, omega}, x);
  return s;
}

std::size_t SphereScenario::fix_floor(state::ParticleState& g, double tolerance) const {
  std::size_t fixed = 0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (height(g.position[i]) - g.radius[i] < tolerance) {
      g.set_fixed(i, true);
      g.tag[i] = floor_layer;
      ++fixed;
    }
  }
  return fixed;
}

// A free grain is covered when another free grain lies farther out whose offset across the
// first one's radial line is below the sum of their radii. The candidates are found on the
// grains' projections onto the core's sphere, hashed in cells wider than any covering chord.
std::size_t SphereScenario::tag_uppermost(state::ParticleState& g) const {
  const double r1 = c_.body.core_radius;
  double r_max = 0.0;
  for (std::size_t i = 0; i < g.owned; ++i) r_max = std::max(r_max, g.radius[i]);
  // Offset s < 2 r_max at a distance >= r1 from the centre: an angle below asin(2 r_max / r1),
  // a chord on the core's sphere below r1 times that.
  const double cell = 1.0001 * r1 * std::asin(std::min(1.0, 2.0 * r_max / r1));
  auto key_of = [cell](const Vec3& p, int dx, int dy, int dz) {
    const auto k = [cell](double v, int d) {
      return static_cast<std::int64_t>(std::floor(v / cell)) + d;
    };
    return (k(p.x, dx) * 73856093) ^ (k(p.y, dy) * 19349663) ^ (k(p.z, dz) * 83492791);
  };
  std::vector<Vec3> projected(g.owned);
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < g.owned; ++i) {
    projected[i] = r1 * unit(g.position[i]);
    if (!g.fixed[i]) cells[key_of(projected[i], 0, 0, 0)].push_back(i);
  }
  // Whether free grain j lies farther out than grain i, within the sum of their radii of i's
  // radial line.
  const auto covers = [&g](std::size_t i, std::size_t j) {
    if (j == i || !(norm(g.position[j]) > norm(g.position[i]))) return false;
    const Vec3 up = unit(g.position[i]);
    const Vec3 across = g.position[j] - dot(g.position[j], up) * up;
    const double r = g.radius[i] + g.radius[j];
    return dot(g.position[j], up) > 0.0 && norm2(across) < r * r;
  };
  const auto covered = [&](std::size_t i) {
    for (int d = 0; d < 27; ++d) {  // the cell and its 26 neighbours
      const auto it = cells.find(key_of(projected[i], d % 3 - 1, d / 3 % 3 - 1, d / 9 - 1));
      if (it == cells.end()) continue;
      for (const std::size_t j : it->second) {
        if (covers(i, j)) return true;
      }
    }
    return false;
  };
  std::size_t tagged = 0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (g.fixed[i] || covered(i)) continue;
    g.tag[i] = uppermost_layer;
    ++tagged;
  }
  return tagged;
}

// The spherical shell between r1 + lo and r1 + hi, |latitude| < max_latitude.
double SphereScenario::band_volume(double lo, double hi, double max_latitude) const {
  const double a = c_.body.core_radius + lo, b = c_.body.core_radius + hi;
  return 2.0 * pi * 2.0 * std::sin(max_latitude) * (b * b * b - a * a * a) / 3.0;
}

}  // namespace regolith::lune
