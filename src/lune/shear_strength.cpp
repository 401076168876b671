#include "lune/shear_strength.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>

#include <fmt/format.h>

#include "contact/cohesion.hpp"
#include "contact/hertz.hpp"
#include "dynamics/stokes_drag.hpp"
#include "lune/calibration_bed.hpp"
#include "lune/repose_angle.hpp"
#include "sim/time_step.hpp"

namespace regolith::lune {

std::array<double, 4> fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k] / n, my += y[k] / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  const double b = sxy / sxx, a = my - b * mx;
  if (x.size() < 3) return {a, b, 0.0, 0.0};
  double rss = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) rss += std::pow(y[k] - a - b * x[k], 2);
  const double s2 = rss / (n - 2.0);
  return {a, b, std::sqrt(s2 * (1.0 / n + mx * mx / sxx)), std::sqrt(s2 / sxx)};
}

namespace {

// A packed, unloaded bed with its plate chosen, ready to be sheared at any sigma_n.
struct PreparedBed {
  sim::Snapshot start;
  std::vector<std::size_t> plate;  // indices of the plate's grains in start.grains
  double plate_mass = 0.0;
  double width = 0.0;
  double height = 0.0;  // [m] floor to plate bottom
  double dt = 0.0;
};

PreparedBed prepare(const LuneConfig& c, const contact::ContactParameters& packing,
                    const contact::ContactParameters& cohesive, const ShearSettings& s,
                    std::uint64_t seed, const std::function<void(const std::string&)>& progress) {
  const double d = c.grains.mean_diameter(), d_max = c.grains.diameter_max;
  const double pitch = lattice_pitch(c);
  PreparedBed bed;
  bed.width = std::max(3.0, std::round(s.box_width / pitch)) * pitch;
  RandomStream random(seed);
  state::ParticleState grains;
  std::uint64_t id = 0;
  add_rough_floor(grains, c, bed.width, bed.width, random, id);
  const std::size_t free =
      add_loose_lattice(grains, c, bed.width, bed.width, s.bed_height, s.gravity, random, id);
  auto box = [&](sim::SimulationSetup& setup) {
    setup.options.periodic = {true, true, false};
    setup.options.box_lo = {0.0, 0.0, 0.0};
    setup.options.box_hi = {bed.width, bed.width, 0.0};
    setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  };
  bed.dt = sim::choose_time_step(grains, packing, {}, std::sqrt(2.0 * s.gravity * s.bed_height))
               .time_step;
  const double mass = c.body.grain_density * c.grains.mean_volume();
  const double threshold =
      c.settle.kinetic_energy_threshold * static_cast<double>(free) * mass * s.gravity * d;
  const double drag = 2.0 * std::sqrt(d / s.gravity);
  sim::SimulationSetup pack = calibration_setup(grains, packing, bed.dt);
  box(pack);
  pack.fields.push_back(std::make_unique<dynamics::UniformGravity>(Vec3{0, 0, -s.gravity}));
  pack.fields.push_back(std::make_unique<dynamics::StokesDrag>(drag));
  auto packer = std::make_unique<sim::Simulation>(std::move(pack));
  run_until_still(*packer, threshold, 0.2, s.max_time, "bed packed under gravity", progress);

  // Cohesive now, gravity fading out with drag: the bed unloads and rests at its cohesive
  // overlaps (as in the tension test).
  const double fade = 20.0 * std::sqrt(d / s.gravity);
  sim::SimulationSetup unload = calibration_setup(packer->state(), cohesive, bed.dt);
  box(unload);
  unload.fields.push_back(std::make_unique<FadingGravity>(s.gravity, packer->time(), fade));
  unload.fields.push_back(std::make_unique<dynamics::StokesDrag>(drag));
  auto unloader = std::make_unique<sim::Simulation>(std::move(unload));
  unloader->continue_from(packer->snapshot());
  run_until_still(*unloader, 1e-2 * threshold, 1.5 * fade, 3.0 * fade, "bed unloaded", progress);

  bed.start = unloader->snapshot();
  state::ParticleState& g = bed.start.grains;
  g.clear_ghosts();
  double top = 0.0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (!g.fixed[i]) top = std::max(top, g.position[i].z + g.radius[i]);
  }
  double plate_bottom = top;
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (g.fixed[i] || g.position[i].z + g.radius[i] < top - d_max) continue;
    plate_bottom = std::min(plate_bottom, g.position[i].z - g.radius[i]);
    g.set_fixed(i, true);
    g.velocity[i] = {};
    g.angular_velocity[i] = {};
    bed.plate.push_back(i);
    bed.plate_mass += g.mass[i];
  }
  bed.height = plate_bottom;
  return bed;
}

// Drags the plate along x at `speed` while a servo holds the bed's push on it at sigma_n: the
// plate is a rigid body of its grains' mass under the load sigma_n A, damped so that it follows
// the bed's dilation without ringing.
ShearPoint shear(const PreparedBed& bed, const contact::ContactParameters& cohesive,
                 double sigma_n, double speed, double distance, double smoothing) {
  sim::SimulationSetup setup = calibration_setup(bed.start.grains, cohesive, bed.dt);
  setup.options.periodic = {true, true, false};
  setup.options.box_lo = {0.0, 0.0, 0.0};
  setup.options.box_hi = {bed.width, bed.width, 0.0};
  setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  sim::Simulation sim(std::move(setup));
  sim.continue_from(bed.start);
  const double area = bed.width * bed.width;
  const double load = sigma_n * area;
  // The plate is a weighted lid: a rigid body of its grains' mass M under the load, moving in z
  // with the bed's push on it, integrated with the run's step (stable: M is the mass of all the
  // grains it rests on at most as stiffly). Damped at the stiffest bed the load can make (every
  // plate grain on one Hertz contact carrying its share); a softer bed is damped more.
  const double share = load / static_cast<double>(bed.plate.size());
  const double r_eff = 0.25 * (bed.start.grains.radius[bed.plate.front()] * 2.0);
  const double e_star = contact::effective_modulus(cohesive.youngs_modulus, cohesive.poisson_ratio,
                                                   cohesive.youngs_modulus, cohesive.poisson_ratio);
  const double overlap = std::pow(share / (4.0 / 3.0 * e_star * std::sqrt(r_eff)), 2.0 / 3.0);
  const double stiffness = static_cast<double>(bed.plate.size()) * 1.5 * share / overlap;
  const double damping = 2.0 * std::sqrt(stiffness * bed.plate_mass);  // [kg/s]
  double vz = 0.0;
  auto lid = [&](double fz) {
    vz += bed.dt * (fz - load - damping * vz) / bed.plate_mass;
    return vz;
  };
  auto plate_forces = [&](double& fz, double& fx) {
    fz = fx = 0.0;
    const auto& g = sim.state();
    for (std::size_t i : bed.plate) {
      fz += g.force[i].z;
      fx += g.force[i].x;
    }
  };
  // The grains keep their indices (calibration_setup leaves reorder_interval at 0, no
  // re-ordering), so bed.plate stays valid.
  auto move_plate = [&](double vx, double up) {
    auto& g = sim.mutable_state();
    for (std::size_t i : bed.plate) g.velocity[i] = {vx, 0.0, up};
  };
  double fz = 0.0, fx = 0.0;
  // First the load alone, until the plate has come to rest under it.
  for (std::size_t k = 0; k < 20000; ++k) {
    plate_forces(fz, fx);
    move_plate(0.0, lid(fz));
    sim.step();
    if (k > 2000 && std::abs(fz - load) < 0.01 * load && std::abs(vz) < 1e-3 * speed) break;
  }
  double moved = 0.0, peak = 0.0;
  std::vector<double> taus;
  // The peak of tau averaged over a quarter of a largest diameter of drag: the plate's grains
  // knock over single bed grains in spikes a step long, which are not the bed's strength.
  const auto window = static_cast<std::size_t>(
      std::max(1.0, std::ceil(smoothing / (speed * bed.dt))));
  std::deque<double> recent;
  double recent_sum = 0.0;
  while (moved < distance) {
    plate_forces(fz, fx);
    move_plate(speed, lid(fz));
    sim.step();
    moved += speed * bed.dt;
    const double tau = -fx / area;  // the bed holds the plate back
    recent.push_back(tau);
    recent_sum += tau;
    if (recent.size() > window) {
      recent_sum -= recent.front();
      recent.pop_front();
    }
    if (recent.size() == window) peak = std::max(peak, recent_sum / static_cast<double>(window));
    if (moved > distance / 3.0) taus.push_back(tau);
  }
  double steady = 0.0;
  for (double t : taus) steady += t / static_cast<double>(taus.size());
  return {sigma_n, peak, steady};
}

}  // namespace

ShearResult measure_shear_strength(const LuneConfig& config,
                                   const contact::ContactParameters& run,
                                   const ShearSettings& settings,
                                   const std::function<void(const std::string&)>& progress) {
  const double d = config.grains.mean_diameter();
  ReposeSettings load;
  load.gravity = settings.gravity;
  load.column_height = settings.bed_height;
  const contact::ContactParameters packing = rigid_limit_springs(config, run, load);
  contact::ContactParameters cohesive = packing;
  // The run's Bond number at the test's gravity; the springs stiff enough for the test's loads.
  cohesive.tensile_strength =
      run.tensile_strength * settings.gravity / config.body.surface_gravity();
  ShearResult result;
  result.test_tensile_strength = cohesive.tensile_strength;
  result.layer_weight =
      config.body.grain_density * config.body.filling_fraction * settings.gravity * d;
  std::vector<double> sigma, peaks, steadies;
  for (std::size_t k = 0; k < settings.seeds; ++k) {
    if (progress) progress(fmt::format("shear seed {} of {}", k + 1, settings.seeds));
    const PreparedBed bed =
        prepare(config, packing, cohesive, settings, config.grains.seed + 6007 * k, progress);
    const double lowest =
        *std::min_element(settings.normal_stresses.begin(), settings.normal_stresses.end()) *
        result.layer_weight;
    // Shear rate from the inertial number at the lowest load: gamma_dot = I sqrt(sigma / rho) / d.
    const double rate =
        settings.inertial_number * std::sqrt(lowest / config.body.grain_density) / d;
    const double speed = rate * bed.height;
    for (double n : settings.normal_stresses) {
      const ShearPoint p = shear(bed, cohesive, n * result.layer_weight, speed,
                                 settings.shear_distance * config.grains.diameter_max,
                                 0.25 * config.grains.diameter_max);
      if (progress) {
        progress(fmt::format(
            "  sigma_n = {:.4g} Pa ({} layer weights): peak tau {:.4g} Pa (tau/sigma {:.3f}), "
            "steady {:.4g} Pa ({:.3f})",
            p.normal, n, p.peak, p.peak / p.normal, p.steady, p.steady / p.normal));
      }
      result.points.push_back(p);
      sigma.push_back(p.normal);
      peaks.push_back(p.peak);
      steadies.push_back(p.steady);
    }
  }
  const auto peak_fit = fit_line(sigma, peaks);
  const auto steady_fit = fit_line(sigma, steadies);
  result.peak_cohesion = peak_fit[0];
  result.peak_angle = std::atan(peak_fit[1]);
  result.peak_cohesion_error = peak_fit[2];
  result.peak_angle_error = peak_fit[3] / (1.0 + peak_fit[1] * peak_fit[1]);
  result.steady_cohesion = steady_fit[0];
  result.steady_angle = std::atan(steady_fit[1]);
  result.peak_cohesion_ratio =
      cohesive.tensile_strength > 0.0 ? result.peak_cohesion / cohesive.tensile_strength : 0.0;
  return result;
}

}  // namespace regolith::lune
