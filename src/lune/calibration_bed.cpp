#include "lune/calibration_bed.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "sim/run_loop.hpp"

namespace regolith::lune {

void add_rough_floor(state::ParticleState& grains, const LuneConfig& c, double length, double width,
                     RandomStream& random, std::uint64_t& next_id) {
  const double d_min = c.grains.diameter_min, d_max = c.grains.diameter_max;
  const auto across = std::max<std::size_t>(1, static_cast<std::size_t>(width / d_max));
  const double dy = width / static_cast<double>(across);
  const auto along = static_cast<std::size_t>(length / d_max);
  for (std::size_t i = 0; i < along; ++i) {
    for (std::size_t j = 0; j < across; ++j) {
      const double r = 0.5 * random.uniform(d_min, d_max);
      grains.add_grain(
          next_id++,
          {(static_cast<double>(i) + 0.5) * d_max, (static_cast<double>(j) + 0.5) * dy, r}, {}, {},
          r, c.body.grain_density, true);
    }
  }
}

std::size_t add_loose_lattice(state::ParticleState& grains, const LuneConfig& c, double length,
                              double width, double height, double gravity, RandomStream& random,
                              std::uint64_t& next_id) {
  const double d_min = c.grains.diameter_min, d_max = c.grains.diameter_max;
  const double a = lattice_pitch(c);
  const auto columns = static_cast<std::size_t>(length / a);
  const auto rows = std::max<std::size_t>(1, static_cast<std::size_t>(width / a));
  const double row_pitch = width / static_cast<double>(rows);
  std::size_t added = 0;
  for (double z = 1.5 * d_max + 0.5 * a; z < height; z += a) {
    for (std::size_t i = 0; i < columns; ++i) {
      for (std::size_t j = 0; j < rows; ++j) {
        const double r = 0.5 * random.uniform(d_min, d_max);
        const Vec3 v = 0.01 * std::sqrt(gravity * c.grains.mean_diameter()) * random.direction();
        grains.add_grain(
            next_id++,
            {(static_cast<double>(i) + 0.5) * a, (static_cast<double>(j) + 0.5) * row_pitch, z}, v,
            {}, r, c.body.grain_density, false);
        ++added;
      }
    }
  }
  return added;
}

sim::SimulationSetup calibration_setup(const state::ParticleState& grains,
                                       const contact::ContactParameters& contact, double dt) {
  sim::SimulationSetup setup;
  setup.grains = grains;
  setup.grains.clear_ghosts();
  setup.contact = contact;
  setup.wall.youngs_modulus = contact.youngs_modulus;
  setup.wall.poisson_ratio = contact.poisson_ratio;
  setup.wall.normal_stiffness = contact.normal_stiffness;
  setup.options.time_step = dt;
  return setup;
}

void run_until_still(sim::Simulation& sim, double threshold, double min_time, double max_time,
                     const char* what, const std::function<void(const std::string&)>& progress) {
  const double start = sim.time();
  sim::RunLoop loop(sim);
  loop.check_every(
      50,
      [&] {
        const double t = sim.time() - start;
        if (t >= min_time && sim.energy().kinetic() < threshold) return sim::LoopEnd::finished;
        if (t < max_time) return sim::LoopEnd::running;
        if (progress) progress(fmt::format("  {}: time cap {} s reached", what, max_time));
        return sim::LoopEnd::finished;
      },
      sim::RunLoop::Count::since_start);
  loop.run();
  if (progress) progress(fmt::format("  {}: {:.3g} s simulated", what, sim.time() - start));
}

}  // namespace regolith::lune
