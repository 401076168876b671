#include "lune/repose_angle.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "core/random.hpp"
#include "dynamics/stokes_drag.hpp"
#include "lune/calibration_bed.hpp"
#include "sim/simulation.hpp"
#include "sim/time_step.hpp"

namespace regolith::lune {

double fit_heap_angle(const std::vector<std::pair<double, double>>& profile, double& error) {
  if (profile.empty()) throw std::invalid_argument("fit_heap_angle: empty profile");
  double lo = profile.front().second, hi = lo;
  for (const auto& [x, h] : profile) lo = std::min(lo, h), hi = std::max(hi, h);
  std::vector<std::pair<double, double>> slope;
  for (const auto& p : profile) {
    if (p.second >= lo + 0.2 * (hi - lo) && p.second <= lo + 0.8 * (hi - lo)) slope.push_back(p);
  }
  const auto n = static_cast<double>(slope.size());
  if (slope.size() < 3) {
    throw std::invalid_argument(
        fmt::format("the heap has {} profile points between 20 and 80 % of its height; a slope "
                    "needs at least 3 (a longer box or smaller grains)",
                    slope.size()));
  }
  double mx = 0.0, mh = 0.0;
  for (const auto& [x, h] : slope) mx += x / n, mh += h / n;
  double sxx = 0.0, sxh = 0.0;
  for (const auto& [x, h] : slope) sxx += (x - mx) * (x - mx), sxh += (x - mx) * (h - mh);
  const double s = sxh / sxx;
  double residuals = 0.0;
  for (const auto& [x, h] : slope) residuals += std::pow(h - mh - s * (x - mx), 2);
  const double slope_error = slope.size() > 2 ? std::sqrt(residuals / (n - 2.0) / sxx) : 0.0;
  error = slope_error / (1.0 + s * s);  // d atan(s) = ds / (1 + s^2)
  return std::atan(-s);
}

namespace {

struct Heap {
  double angle;
  double error;
  std::size_t grains;
  std::vector<std::pair<double, double>> profile;
};

Heap collapse(const LuneConfig& c, const contact::ContactParameters& contact,
              const ReposeSettings& s, std::uint64_t seed,
              const std::function<void(const std::string&)>& progress) {
  const double d_max = c.grains.diameter_max;
  const double d = c.grains.mean_diameter();
  RandomStream random(seed);
  state::ParticleState grains;
  std::uint64_t id = 0;
  add_rough_floor(grains, c, s.box_length, s.box_width, random, id);
  // The column behind the gate.
  const std::size_t free = add_loose_lattice(grains, c, s.column_width, s.box_width,
                                             s.column_height, s.gravity, random, id);
  const double mass = c.body.grain_density * c.grains.mean_volume();
  const double threshold =
      c.settle.kinetic_energy_threshold * static_cast<double>(free) * mass * s.gravity * d;
  auto build = [&](bool gate, const state::ParticleState& g, double dt) {
    sim::SimulationSetup setup = calibration_setup(g, contact, dt);
    setup.options.periodic = {false, true, false};
    setup.options.box_lo = {-1.0, 0.0, -1.0};
    setup.options.box_hi = {s.box_length + 1.0, s.box_width, 10.0 * s.column_height};
    setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
    setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{1, 0, 0}));
    setup.walls.push_back(
        std::make_unique<dynamics::PlaneWall>(Vec3{s.box_length, 0, 0}, Vec3{-1, 0, 0}));
    if (gate) {
      setup.walls.push_back(
          std::make_unique<dynamics::PlaneWall>(Vec3{s.column_width, 0, 0}, Vec3{-1, 0, 0}));
      setup.fields.push_back(
          std::make_unique<dynamics::StokesDrag>(2.0 * std::sqrt(d / s.gravity)));
    }
    setup.fields.push_back(std::make_unique<dynamics::UniformGravity>(Vec3{0, 0, -s.gravity}));
    return std::make_unique<sim::Simulation>(std::move(setup));
  };
  const double dt =
      sim::choose_time_step(grains, contact, {}, std::sqrt(2.0 * s.gravity * s.column_height))
          .time_step;
  auto settle = [&](sim::Simulation& sim, double min_time, const char* what) {
    run_until_still(sim, threshold, min_time, s.max_time, what, progress);
  };
  auto column = build(true, grains, dt);
  settle(*column, 0.2, "column settled behind the gate");
  const sim::Snapshot settled = column->snapshot();
  auto heap = build(false, settled.grains, dt);
  heap->continue_from(settled);
  settle(*heap, 0.5, "gate removed, heap at rest");

  // The heap's top in bins of one largest diameter along x (the floor where no grain is free).
  const state::ParticleState& g = heap->state();
  const auto bins = static_cast<std::size_t>(s.box_length / d_max);
  std::vector<double> top(bins, 0.0);
  for (std::size_t i = 0; i < g.owned; ++i) {
    const auto b = static_cast<std::size_t>(
        std::clamp(g.position[i].x / d_max, 0.0, static_cast<double>(bins) - 1.0));
    top[b] = std::max(top[b], g.position[i].z + g.radius[i]);
  }
  Heap out;
  for (std::size_t b = 0; b < bins; ++b)
    out.profile.push_back({(static_cast<double>(b) + 0.5) * d_max, top[b]});
  // The wall at x = 0 props the heap's first bins; fit from the crest on.
  const auto crest =
      std::max_element(out.profile.begin(), out.profile.end(),
                       [](const auto& p, const auto& q) { return p.second < q.second; });
  const std::vector<std::pair<double, double>> slope(crest, out.profile.end());
  out.angle = fit_heap_angle(slope, out.error);
  out.grains = free;
  return out;
}

}  // namespace

contact::ContactParameters rigid_limit_springs(const LuneConfig& c,
                                               const contact::ContactParameters& run,
                                               const ReposeSettings& s) {
  const double d = c.grains.mean_diameter();
  const double load = c.body.grain_density * c.grains.mean_volume() * s.gravity *
                      std::max(1.0, s.column_height / d);
  contact::ContactParameters p = run;
  // The friction angle is a cohesionless property; at 9.81 m/s^2 the run's sigma_yy would in any
  // case act at 1e-7 of its Bond number.
  p.tensile_strength = 0.0;
  p.tangential_stiffness = std::max(p.tangential_stiffness, p.friction * load / (0.01 * d));
  p.rolling_stiffness = std::max(p.rolling_stiffness, p.rolling_friction * 0.25 * d * load / 0.01);
  return p;
}

ReposeResult measure_repose_angle(const LuneConfig& config,
                                  const contact::ContactParameters& run_contact,
                                  const ReposeSettings& settings,
                                  const std::function<void(const std::string&)>& progress) {
  const contact::ContactParameters contact = rigid_limit_springs(config, run_contact, settings);
  if (progress) {
    progress(fmt::format("springs for the test's load: k_t = {:.4g} N/m, k_r = {:.4g} N m/rad",
                         contact.tangential_stiffness, contact.rolling_stiffness));
  }
  ReposeResult result;
  result.tangential_stiffness = contact.tangential_stiffness;
  result.rolling_stiffness = contact.rolling_stiffness;
  for (std::size_t k = 0; k < settings.seeds; ++k) {
    if (progress) progress(fmt::format("seed {} of {}", k + 1, settings.seeds));
    const Heap heap = collapse(config, contact, settings, config.grains.seed + 7919 * k, progress);
    result.angles.push_back(heap.angle);
    result.fit_errors.push_back(heap.error);
    result.grains.push_back(heap.grains);
    result.profile = heap.profile;
    if (progress) {
      progress(fmt::format("  angle {:.2f} +- {:.2f} deg (fit)",
                           heap.angle * 180.0 / 3.141592653589793,
                           heap.error * 180.0 / 3.141592653589793));
    }
  }
  const auto n = static_cast<double>(result.angles.size());
  result.angle = std::accumulate(result.angles.begin(), result.angles.end(), 0.0) / n;
  if (result.angles.size() > 1) {
    double var = 0.0;
    for (double a : result.angles) var += (a - result.angle) * (a - result.angle);
    result.uncertainty = std::sqrt(var / (n - 1.0) / n);
  } else {
    result.uncertainty = result.fit_errors.front();
  }
  return result;
}

}  // namespace regolith::lune
