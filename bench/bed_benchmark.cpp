// Benchmark of the DEM engine on a settled granular bed (the workload of bench/README.md):
// grains with diameters uniform in [2, 3] cm, density 3200 kg/m^3, poured onto the floor of a
// 5.3 m x 0.3 m box (plane walls) and settled, then timed for a number of steps with the full
// contact model. Prints grain-steps per second (median of the repeats, with the spread) and the
// memory the engine added per grain. Writes the settled bed as CSV for bench/compare_lammps.py.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "dynamics/external_field.hpp"
#include "dynamics/wall.hpp"
#include "io/run_output.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace regolith;

constexpr double box_x = 5.3;       // [m]
constexpr double box_y = 0.3;       // [m]
constexpr double time_step = 5e-5;  // [s]
constexpr double skin = 0.002;      // [m], as LAMMPS' 'neighbor 0.002 bin'

contact::ContactParameters bed_contact() {
  contact::ContactParameters p;
  p.youngs_modulus = 1e7;
  p.poisson_ratio = 0.25;
  p.normal_damping = 0.5;        // [kg/s]
  p.tangential_stiffness = 5e3;  // [N/m]
  p.friction = 0.5;
  p.rolling_stiffness = 0.195;  // [N m/rad] = LAMMPS k_roll 5e3 N/m times R*^2 of 2.5 cm grains
  p.rolling_friction = 0.1;
  p.no_attraction = false;  // as LAMMPS
  p.slip_lever = contact::SlipLever::radius;
  return p;
}

std::vector<std::unique_ptr<dynamics::Wall>> walls(double length = box_x) {
  std::vector<std::unique_ptr<dynamics::Wall>> w;
  w.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{1, 0, 0}));
  w.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{length, 0, 0}, Vec3{-1, 0, 0}));
  w.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 1, 0}));
  w.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, box_y, 0}, Vec3{0, -1, 0}));
  w.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  return w;
}

std::unique_ptr<sim::Simulation> make(sim::ParticleState grains, double length = box_x,
                                      bool time_phases = false) {
  sim::SimulationSetup setup;
  setup.grains = std::move(grains);
  setup.contact = bed_contact();
  setup.wall.youngs_modulus = 1e7;
  setup.wall.poisson_ratio = 0.25;
  setup.wall.normal_damping = 0.5;
  setup.walls = walls(length);
  setup.fields.push_back(std::make_unique<dynamics::UniformGravity>(Vec3{0, 0, -9.81}));
  setup.options.time_step = time_step;
  setup.options.skin = skin;
  setup.options.time_phases = time_phases;
  return std::make_unique<sim::Simulation>(std::move(setup));
}

sim::ParticleState poured(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> diameter(0.02, 0.03), jitter(-0.1, 0.1);
  const double spacing = 0.0315;
  const auto nx = static_cast<std::size_t>(box_x / spacing);
  const auto ny = static_cast<std::size_t>(box_y / spacing);
  sim::ParticleState s;
  for (std::size_t k = 0; s.owned < n; ++k) {
    for (std::size_t j = 0; j < ny && s.owned < n; ++j) {
      for (std::size_t i = 0; i < nx && s.owned < n; ++i) {
        const Vec3 x{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing};
        s.add_grain(s.owned, x, {jitter(rng), jitter(rng), jitter(rng)}, {}, 0.5 * diameter(rng),
                    3200.0, false);
      }
    }
  }
  return s;
}

sim::ParticleState settled_bed(std::size_t n, const std::filesystem::path& cache) {
  auto sim = make(poured(n, 12345));
  std::fprintf(stderr, "settling %zu grains for 1 s of simulated time...\n", n);
  while (sim->time() < 1.0) sim->run(1000);
  sim::ParticleState s = sim->state();
  for (auto& v : s.velocity) v = {};
  for (auto& w : s.angular_velocity) w = {};
  io::write_grain_csv(cache, s);
  return s;
}

// A bed of about `n` grains from the settled 5000-grain one: a slice of it (fewer grains) or
// copies of it side by side along x (more), in a box of the matching length.
std::pair<sim::ParticleState, double> resized_bed(const sim::ParticleState& bed, std::size_t n) {
  sim::ParticleState s;
  const double per_metre = static_cast<double>(bed.owned) / box_x;
  if (n <= bed.owned) {
    const double length = static_cast<double>(n) / per_metre;
    for (std::size_t i = 0; i < bed.owned; ++i) {
      if (bed.position[i].x + bed.radius[i] < length) {
        s.add_grain(s.owned, bed.position[i], {}, {}, bed.radius[i], 3200.0, false);
      }
    }
    return {std::move(s), length};
  }
  const std::size_t copies = (n + bed.owned - 1) / bed.owned;
  for (std::size_t c = 0; c < copies; ++c) {
    for (std::size_t i = 0; i < bed.owned; ++i) {
      const Vec3 x = bed.position[i] + Vec3{static_cast<double>(c) * box_x, 0.0, 0.0};
      s.add_grain(s.owned, x, {}, {}, bed.radius[i], 3200.0, false);
    }
  }
  return {std::move(s), static_cast<double>(copies) * box_x};
}

struct Timing {
  double rate;           // grain-steps/s
  std::size_t rebuilds;  // neighbour-list builds during the timed steps
};

Timing time_rate(const sim::ParticleState& grains, double length, std::size_t steps) {
  auto sim = make(grains, length);
  sim->run(10);
  const std::size_t builds = sim->neighbors().builds();
  const auto t0 = std::chrono::steady_clock::now();
  sim->run(steps);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {static_cast<double>(grains.owned) * static_cast<double>(steps) / seconds,
          sim->neighbors().builds() - builds};
}

long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      long kb = 0;
      status >> kb;
      return kb;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"DEM engine benchmark on a settled bed"};
  std::size_t grains = 5000;
  std::size_t steps = 2000;
  int repeats = 3;
  std::string out = "bench-out";
  app.add_option("--grains", grains, "Number of grains")->capture_default_str();
  app.add_option("--steps", steps, "Timed steps per repeat")->capture_default_str();
  app.add_option("--repeats", repeats, "Repeats (the median is reported)")->capture_default_str();
  app.add_option("--out", out, "Folder for the settled bed (bed.csv)")->capture_default_str();
  bool scaling = false;
  app.add_flag("--scaling", scaling,
               "Also time beds of 1e3, 1e4 and 1e5 grains (slices and copies of the settled bed)");
  CLI11_PARSE(app, argc, argv);

  std::filesystem::create_directories(out);
  const auto bed_file = std::filesystem::path(out) / fmt::format("bed_{}.csv", grains);
  const long rss_before = peak_rss_kb();
  const sim::ParticleState bed = settled_bed(grains, bed_file);

  std::vector<double> rates;
  double contacts_per_grain = 0.0;
  long rss_after = 0;
  for (int r = 0; r < repeats; ++r) {
    auto sim = make(bed);
    sim->run(10);  // warm up the list and caches
    const auto t0 = std::chrono::steady_clock::now();
    sim->run(steps);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(static_cast<double>(grains) * static_cast<double>(steps) / seconds);
    contacts_per_grain =
        2.0 * static_cast<double>(sim->last_tally().contacts) / static_cast<double>(grains);
    rss_after = std::max(rss_after, peak_rss_kb());
  }
  std::sort(rates.begin(), rates.end());
  const double median = rates[rates.size() / 2];
  fmt::print(
      "workload: {} grains, d = 2-3 cm, settled bed in a {} x {} m box, dt = {} s, {} steps x {} "
      "repeats\n",
      grains, box_x, box_y, time_step, steps, repeats);
  fmt::print("contacts per grain: {:.2f}\n", contacts_per_grain);
  fmt::print("regolith grain-steps/s: median {:.4g} (min {:.4g}, max {:.4g})\n", median,
             rates.front(), rates.back());
  fmt::print("regolith peak memory added per grain: {:.0f} bytes (peak RSS {} kB)\n",
             1024.0 * static_cast<double>(rss_after - rss_before) / static_cast<double>(grains),
             rss_after);
  fmt::print("bed: {}\n", bed_file.string());
  {
    // Where a step's time goes: the same steps again with a clock read around each phase.
    auto timed = make(bed, box_x, true);
    timed->run(10);
    const sim::PhaseTimes before = timed->phase_times();
    const auto t0 = std::chrono::steady_clock::now();
    timed->run(steps);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const sim::PhaseTimes& after = timed->phase_times();
    const auto share = [wall](double a, double b) { return 100.0 * (a - b) / wall; };
    const double phases = after.total() - before.total();
    fmt::print(
        "step breakdown ({} steps, {:.3g} s): pair forces {:.1f} %, walls and fields {:.1f} %, "
        "neighbour list {:.1f} %, integration {:.1f} %, other {:.1f} % (no output in the loop)\n",
        steps, wall, share(after.pair_forces, before.pair_forces),
        share(after.walls_and_fields, before.walls_and_fields),
        share(after.neighbors, before.neighbors), share(after.integration, before.integration),
        100.0 * (wall - phases) / wall);
  }
  if (scaling) {
    fmt::print("scaling (grain-steps/s per core, median of {}; ratio to the {}-grain bed):\n",
               repeats, grains);
    for (std::size_t n : {std::size_t{1000}, grains, std::size_t{10000}, std::size_t{100000}}) {
      const auto [beds, length] = resized_bed(bed, n);
      const std::size_t scaled_steps = std::max<std::size_t>(50, 10000000 / beds.owned);
      std::vector<double> r;
      std::size_t rebuilds = 0;
      for (int k = 0; k < repeats; ++k) {
        const Timing t = time_rate(beds, length, scaled_steps);
        r.push_back(t.rate);
        rebuilds = t.rebuilds;
      }
      std::sort(r.begin(), r.end());
      fmt::print("  {:>7} grains: {:.4g} ({:.2f}), {} list rebuilds in {} steps\n", beds.owned,
                 r[r.size() / 2], r[r.size() / 2] / median, rebuilds, scaled_steps);
    }
  }
  return 0;
}
