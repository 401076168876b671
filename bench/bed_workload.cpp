#include "bed_workload.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <random>
#include <string>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "dynamics/external_field.hpp"
#include "dynamics/wall.hpp"
#include "io/csv_reader.hpp"
#include "io/run_output.hpp"

namespace regolith::bench {

contact::ContactParameters bed_contact() {
  contact::ContactParameters p;
  p.youngs_modulus = 1e7;
  p.poisson_ratio = 0.25;
  p.normal_damping = 0.5;        // [kg/s]
  p.tangential_stiffness = 5e3;  // [N/m]
  p.friction = 0.5;
  p.rolling_stiffness = 0.195;  // [N m/rad] = LAMMPS' k_roll 5e3 N/m x R*^2, R* = 6.25 mm
  p.rolling_friction = 0.1;
  p.no_attraction = false;  // as LAMMPS
  p.slip_lever = contact::SlipLever::radius;
  return p;
}

std::unique_ptr<sim::Simulation> make_bed_simulation(state::ParticleState grains, const BedBox& box,
                                                     bool time_phases, int threads,
                                                     std::size_t reorder_interval) {
  sim::SimulationSetup setup;
  setup.grains = std::move(grains);
  setup.contact = bed_contact();
  setup.wall.youngs_modulus = 1e7;
  setup.wall.poisson_ratio = 0.25;
  setup.wall.normal_damping = 0.5;
  setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  setup.fields.push_back(std::make_unique<dynamics::UniformGravity>(Vec3{0, 0, -9.81}));
  setup.options.time_step = time_step;
  setup.options.skin = skin;
  setup.options.time_phases = time_phases;
  setup.options.threads = threads;
  setup.options.reorder_interval = reorder_interval;
  setup.options.periodic = {true, true, false};
  setup.options.box_lo = {0.0, 0.0, 0.0};
  setup.options.box_hi = {box.length, box.width, 0.0};
  return std::make_unique<sim::Simulation>(std::move(setup));
}

state::ParticleState poured_grains(std::size_t n, const BedBox& box, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> diameter(0.02, 0.03), jitter(-0.1, 0.1);
  const double spacing = 0.0315;  // [m] > the largest diameter: no initial overlap
  const auto nx = static_cast<std::size_t>(box.length / spacing);
  const auto ny = static_cast<std::size_t>(box.width / spacing);
  state::ParticleState s;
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

state::ParticleState settled_bed(std::size_t n, const BedBox& box,
                                 const std::filesystem::path& csv) {
  auto sim = make_bed_simulation(poured_grains(n, box, 12345), box);
  std::fprintf(stderr, "settling %zu grains in a %g x %g m periodic box for 1 s...\n", n,
               box.length, box.width);
  while (sim->time() < 1.0) sim->run(1000);
  state::ParticleState settled = sim->state();
  settled.clear_ghosts();
  // Grains in order along the bed, numbered anew in that order (the CSV lists grains by id), so
  // the file and the bed read back from it are sorted along x.
  std::vector<std::size_t> order(settled.owned);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return settled.position[a].x < settled.position[b].x;
  });
  state::ParticleState s;
  for (const std::size_t i : order) {
    s.add_grain(s.owned, settled.position[i], {}, {}, settled.radius[i], 3200.0, false);
  }
  io::write_grain_csv(csv, s, std::nullopt);  // a bed, not a moment of a run
  return s;
}

state::ParticleState read_bed(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError(fmt::format("{}: cannot open the bed", csv.string()));
  io::CsvReader reader(in, csv.string());
  reader.read_header();
  const char* names[] = {"id", "x_m", "y_m", "z_m", "radius_m"};
  std::size_t col[5];
  for (std::size_t k = 0; k < 5; ++k) {
    const auto c = reader.column(names[k]);
    if (!c) throw InputError(fmt::format("{}: the bed has no '{}' column", csv.string(), names[k]));
    col[k] = *c;
  }
  state::ParticleState s;
  while (auto row = reader.next()) {
    double value[5];
    for (std::size_t k = 0; k < 5; ++k) {
      const std::string& text = (*row)[col[k]];
      const std::optional<double> number = io::parse_finite_number(text);
      if (!number) {
        throw InputError(fmt::format("{}:{}: {} = '{}' is not a number", csv.string(),
                                     reader.line_number(), names[k], text));
      }
      value[k] = *number;
    }
    // The density as settled_bed gave it, not its CSV echo (mass over volume, rounded).
    s.add_grain(static_cast<std::uint64_t>(value[0]), {value[1], value[2], value[3]}, {}, {},
                value[4], 3200.0, false);
  }
  return s;
}

std::pair<state::ParticleState, BedBox> repeated_bed(const state::ParticleState& bed,
                                                     const BedBox& box, std::size_t copies) {
  state::ParticleState s;
  for (std::size_t c = 0; c < copies; ++c) {
    const Vec3 shift{0.0, static_cast<double>(c) * box.width, 0.0};
    for (std::size_t i = 0; i < bed.owned; ++i) {
      s.add_grain(s.owned, bed.position[i] + shift, {}, {}, bed.radius[i], 3200.0, false);
    }
  }
  return {std::move(s), BedBox{box.length, static_cast<double>(copies) * box.width}};
}

state::ParticleState stirred_bed(state::ParticleState bed) {
  for (std::size_t i = 0; i < bed.owned; ++i)
    bed.velocity[i] = {0.5 + 0.01 * static_cast<double>(i % 7), 0.2, 0.0};
  return bed;
}

}  // namespace regolith::bench
