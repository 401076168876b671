#include "lune/tensile_strength.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include <fmt/format.h>

#include "contact/cohesion.hpp"
#include "contact/hertz.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "dynamics/stokes_drag.hpp"
#include "lune/calibration_bed.hpp"
#include "lune/repose_angle.hpp"
#include "sim/run_loop.hpp"
#include "sim/time_step.hpp"
#include "theory/bond_number.hpp"

namespace regolith::lune {

namespace {

// Volume [m^3] of the part of a sphere (centre height zc, radius r) between heights a < b.
double slab_volume(double zc, double r, double a, double b) {
  const double lo = std::clamp(a - zc, -r, r), hi = std::clamp(b - zc, -r, r);
  auto primitive = [r](double h) { return r * r * h - h * h * h / 3.0; };
  return pi * (primitive(hi) - primitive(lo));
}

struct Pull {
  double ratio;  // sigma_t / sigma_yy of the test
  double packing;
  double coordination;
};

Pull pull_apart(const LuneConfig& c, const contact::ContactParameters& packing_contact,
                double test_strength, const TensileSettings& s, std::uint64_t seed,
                const std::function<void(const std::string&)>& progress) {
  const double d = c.grains.mean_diameter(), d_max = c.grains.diameter_max;
  const double pitch = lattice_pitch(c);
  const double width = std::max(3.0, std::round(s.box_width / pitch)) * pitch;
  RandomStream random(seed);
  state::ParticleState grains;
  std::uint64_t id = 0;
  add_rough_floor(grains, c, width, width, random, id);
  const std::size_t free =
      add_loose_lattice(grains, c, width, width, s.bed_height, s.gravity, random, id);

  // gravity: 1 full, -1 fading from the start time over 20 sqrt(d/g) (both with drag), 0 none.
  const double fade_time = 20.0 * std::sqrt(d / s.gravity);
  auto build = [&](const state::ParticleState& g, const contact::ContactParameters& contact,
                   double dt, int gravity, double start_time) {
    sim::SimulationSetup setup = calibration_setup(g, contact, dt);
    setup.options.periodic = {true, true, false};
    setup.options.box_lo = {0.0, 0.0, 0.0};
    setup.options.box_hi = {width, width, 0.0};
    setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
    if (gravity > 0) {
      setup.fields.push_back(std::make_unique<dynamics::UniformGravity>(Vec3{0, 0, -s.gravity}));
    } else if (gravity < 0) {
      setup.fields.push_back(std::make_unique<FadingGravity>(s.gravity, start_time, fade_time));
    }
    // Drag takes the energy of packing and unloading out. Not in the pull: dragged along behind
    // the plate, the bed added 5 % to the peak at the default speed.
    if (gravity != 0) {
      setup.fields.push_back(
          std::make_unique<dynamics::StokesDrag>(2.0 * std::sqrt(d / s.gravity)));
    }
    return std::make_unique<sim::Simulation>(std::move(setup));
  };
  const double mass = c.body.grain_density * c.grains.mean_volume();
  const double threshold =
      c.settle.kinetic_energy_threshold * static_cast<double>(free) * mass * s.gravity * d;
  const double dt =
      sim::choose_time_step(grains, packing_contact, {}, std::sqrt(2.0 * s.gravity * s.bed_height))
          .time_step;
  auto packer = build(grains, packing_contact, dt, 1, 0.0);
  run_until_still(*packer, threshold, 0.2, s.max_time, "bed packed under gravity", progress);

  contact::ContactParameters cohesive = packing_contact;
  cohesive.tensile_strength = test_strength;
  // The overlap at which a mean pair's Hertz push balances its cohesive pull: contacts of the
  // unloaded bed sit there, and a pulled one breaks about this much further.
  const double r = 0.5 * d;
  const double pull_force = contact::cohesive_force(r, r, test_strength);
  const double e_star = contact::effective_modulus(cohesive.youngs_modulus, cohesive.poisson_ratio,
                                                   cohesive.youngs_modulus, cohesive.poisson_ratio);
  const double overlap =
      std::pow(pull_force / contact::hertz_stiffness(e_star, 0.5 * r), 2.0 / 3.0);
  const double speed = s.pull_per_step * overlap / dt;
  // Without gravity, and now cohesive, the bed springs back from its weight and settles at the
  // cohesive overlaps, its top free.
  auto puller = build(packer->state(), cohesive, dt, -1, packer->time());
  puller->continue_from(packer->snapshot());  // the contacts keep their springs
  run_until_still(*puller, 1e-2 * threshold, 1.5 * fade_time, 3.0 * fade_time,
                  "cohesive bed unloaded, gravity faded out", progress);

  // The plate: the free grains within one largest diameter of the top, fixed and pulled up.
  sim::Snapshot start = puller->snapshot();
  state::ParticleState& bed = start.grains;
  bed.clear_ghosts();
  double top = 0.0;
  for (std::size_t i = 0; i < bed.owned; ++i) {
    if (!bed.fixed[i]) top = std::max(top, bed.position[i].z + bed.radius[i]);
  }
  double plate_bottom = top;
  for (std::size_t i = 0; i < bed.owned; ++i) {
    if (bed.fixed[i] || bed.position[i].z + bed.radius[i] < top - d_max) continue;
    plate_bottom = std::min(plate_bottom, bed.position[i].z - bed.radius[i]);
    bed.set_fixed(i, true);
    bed.velocity[i] = {0.0, 0.0, speed};
  }
  auto pulling = build(bed, cohesive, dt, 0, 0.0);
  pulling->continue_from(start);

  // Coordination and packing of the bulk (neither floor nor plate) before the pull.
  const auto& list = pulling->neighbors();
  const auto& st = pulling->state();
  std::vector<std::size_t> touching(st.owned, 0);
  for (std::size_t i = 0; i < list.grains(); ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      if (norm(st.position[j] - st.position[i]) >= st.radius[i] + st.radius[j]) continue;
      ++touching[i];
      ++touching[j < st.owned ? j : st.ghost_owner[j - st.owned]];
    }
  }
  const double band_lo = 2.0 * d_max, band_hi = plate_bottom - d_max;
  double solid = 0.0, contacts = 0.0, bulk = 0.0;
  for (std::size_t i = 0; i < st.owned; ++i) {
    solid += slab_volume(st.position[i].z, st.radius[i], band_lo, band_hi);
    if (st.fixed[i]) continue;
    contacts += static_cast<double>(touching[i]);
    bulk += 1.0;
  }
  const double packing = solid / (width * width * (band_hi - band_lo));

  // The pull: the plate moves up at `speed`; the bed's pull on it is the sum of the z forces on
  // its grains, downward.
  double peak = 0.0, at_peak = 0.0, moved = 0.0;
  sim::RunLoop loop(*pulling);
  loop.check_every(
      20,
      [&] {
        moved += 20.0 * speed * dt;
        double f = 0.0;
        const auto& g = pulling->state();
        for (std::size_t i = 0; i < g.owned; ++i) {
          if (g.fixed[i] && g.position[i].z > 2.0 * d_max) f -= g.force[i].z;
        }
        if (f > peak) peak = f, at_peak = moved;
        if (peak > 0.0 && moved > 2.0 * at_peak && f < 0.2 * peak) return sim::LoopEnd::finished;
        if (moved <= 500.0 * overlap) return sim::LoopEnd::running;
        if (progress) progress("  pull: stopped at 500 cohesive overlaps without a break");
        return sim::LoopEnd::finished;
      },
      sim::RunLoop::Count::since_start);
  loop.run();
  if (progress) {
    progress(fmt::format(
        "  pulled {:.3g} m ({:.1f} cohesive overlaps; peak at {:.1f}): peak {:.4g} N on {:.4g} "
        "m^2",
        moved, moved / overlap, at_peak / overlap, peak, width * width));
  }
  return {peak / (width * width) / test_strength, packing, contacts / bulk};
}

}  // namespace

TensileResult measure_tensile_strength(const LuneConfig& config,
                                       const contact::ContactParameters& run,
                                       const TensileSettings& settings,
                                       const std::function<void(const std::string&)>& progress) {
  if (!(run.tensile_strength > 0.0)) {
    throw InputError(
        "the tensile test needs cohesion: give run.bond or run.contact.tensile_strength");
  }
  ReposeSettings load;
  load.gravity = settings.gravity;
  load.column_height = settings.bed_height;
  const contact::ContactParameters packing = rigid_limit_springs(config, run, load);
  // The run's Bond number at the test's gravity.
  const double test_strength =
      run.tensile_strength * settings.gravity / config.body.surface_gravity();
  TensileResult result;
  result.contact_strength = run.tensile_strength;
  std::vector<double> ratios, packings, coordinations;
  for (std::size_t k = 0; k < settings.seeds; ++k) {
    if (progress) progress(fmt::format("tension seed {} of {}", k + 1, settings.seeds));
    const Pull p = pull_apart(config, packing, test_strength, settings,
                              config.grains.seed + 104729 * k, progress);
    ratios.push_back(p.ratio);
    packings.push_back(p.packing);
    coordinations.push_back(p.coordination);
    result.strengths.push_back(p.ratio * run.tensile_strength);
  }
  const auto n = static_cast<double>(ratios.size());
  auto mean = [n](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / n;
  };
  result.ratio = mean(ratios);
  result.strength = result.ratio * run.tensile_strength;
  result.packing = mean(packings);
  result.coordination = mean(coordinations);
  if (ratios.size() > 1) {
    double var = 0.0;
    for (double s : result.strengths) var += (s - result.strength) * (s - result.strength);
    result.uncertainty = std::sqrt(var / (n - 1.0) / n);
  }
  const double d = config.grains.mean_diameter();
  result.theory_strength = theory::aggregate_tensile_strength(run.tensile_strength, result.packing);
  const double pull_force = contact::cohesive_force(0.5 * d, 0.5 * d, run.tensile_strength);
  result.rumpf_strength = result.packing * result.coordination * pull_force / (pi * d * d);
  return result;
}

}  // namespace regolith::lune
