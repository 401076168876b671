// The time step against the outcome it gives (issue 30): collisions of the paper lune's grains
// at the body's escape speed, with the lune's contact law, stepped at t_c / N for N = 8 ... 128,
// each outcome compared with the finest step of the study (N = 128) and with a reference at
// N = 2048, from which the order of convergence is measured.
//
// A collision is what sets the lune's step (the Hertz contact time at the escape speed is its
// shortest period, docs/lune.md), and its outcomes (restitution, peak overlap, the rebound's
// spin) are what a bed's dynamics is built from. The hold of a whole bed is chaotic: two steps
// give different trajectories after some seconds however fine they are, so its outcomes are
// compared as statistics (bench/paper_lune_benchmark.py --steps-per-contact).
//
// Usage: regolith_time_step_study [--config examples/lune/paper_lune.toml]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "io/atomic_file.hpp"
#include "lune/lune_config.hpp"
#include "sim/simulation.hpp"
#include "sim/time_step.hpp"

namespace {

using namespace regolith;

struct Outcome {
  double restitution = 0.0;  // normal relative speed after / before (0: the pair stuck)
  double peak_overlap = 0.0; // [m]
  double spin = 0.0;         // [rad/s] the first grain's spin after an oblique impact
};

// Two of the smallest grains (the shortest contact) meeting at `speed` [m/s], the second
// offset sideways by `offset` radii (0: head-on), stepped at `dt` until they part or for
// 30 contact times; each grain's spin is read at the end.
Outcome collide(const contact::ContactParameters& law, double radius, double density,
                double speed, double offset, double dt, double contact_time) {
  sim::SimulationSetup setup;
  const double gap = 1e-3 * radius;
  const double y = offset * radius;
  const double x = std::sqrt(4.0 * radius * radius - y * y) + gap;
  setup.grains.add_grain(0, {0, 0, 0}, {0.5 * speed, 0, 0}, {}, radius, density, false);
  setup.grains.add_grain(1, {x, y, 0}, {-0.5 * speed, 0, 0}, {}, radius, density, false);
  setup.contact = law;
  setup.options.time_step = dt;
  setup.options.threads = 1;
  sim::Simulation sim(std::move(setup));
  Outcome out;
  bool touched = false;
  const auto steps = static_cast<std::size_t>(30.0 * contact_time / dt) + 1;
  for (std::size_t k = 0; k < steps; ++k) {
    sim.step();
    const auto& s = sim.state();
    const Vec3 d = s.position[1] - s.position[0];
    const double overlap = 2.0 * radius - norm(d);
    out.peak_overlap = std::max(out.peak_overlap, overlap);
    if (overlap > 0.0) touched = true;
    if (touched && overlap < 0.0) break;  // parted
  }
  const auto& s = sim.state();
  const Vec3 n = (1.0 / norm(s.position[1] - s.position[0])) * (s.position[1] - s.position[0]);
  const Vec3 n0 = (1.0 / norm(Vec3{x, y, 0})) * Vec3{x, y, 0};
  const double before = -speed * n0.x;  // closing speed along the line of centres at contact
  const double after = dot(s.velocity[1] - s.velocity[0], n);
  out.restitution = std::max(0.0, after) / -before;
  out.spin = s.angular_velocity[0].z;
  return out;
}

struct Case {
  std::string name;
  double offset;  // sideways, in radii
  bool cohesive;
};

double relative(double a, double b) { return b != 0.0 ? std::abs(a - b) / std::abs(b) : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Collision outcomes against the time step at the lune's escape speed"};
  std::string config_path = "examples/lune/paper_lune.toml";
  double bond = 2.0;
  std::string csv_path;
  app.add_option("--config", config_path, "Lune config whose grains, body and run contact law "
                                          "are studied")
      ->capture_default_str();
  app.add_option("--bond", bond, "Bond number of the cohesive cases")->capture_default_str();
  app.add_option("--csv", csv_path, "Also write every outcome here (case, N, dt_s, restitution, "
                                    "peak_overlap_m, spin_rad_s), the reference rows with N 2048");
  CLI11_PARSE(app, argc, argv);
  try {
    std::string text;
    lune::read_config_file(config_path, &text);
    const lune::LuneConfig dry = lune::parse_lune_config(
        text, config_path, std::filesystem::path(config_path).parent_path());
    // The same config with the run's Bond number set (the lune's own conversion to sigma_yy).
    std::string with_bond = text;
    const auto run_table = with_bond.find("\n[run]");
    const std::string bond_line = fmt::format("\nbond = {}", bond);
    if (run_table == std::string::npos)
      with_bond += "\n[run]" + bond_line + "\n";
    else
      with_bond.insert(run_table + 6, bond_line);
    const lune::LuneConfig wet = lune::parse_lune_config(
        with_bond, config_path, std::filesystem::path(config_path).parent_path());

    const double radius = 0.5 * dry.grains.diameter_min;
    const double density = dry.body.grain_density;
    const double speed = dry.run.max_impact_speed;
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const std::vector<Case> cases{{"head-on, B = 0", 0.0, false},
                                  {"oblique (offset 1 r), B = 0", 1.0, false},
                                  {fmt::format("head-on, B = {:g}", bond), 0.0, true},
                                  {fmt::format("oblique (offset 1 r), B = {:g}", bond), 1.0, true}};
    const std::vector<double> ns{8, 12, 16, 24, 32, 48, 64, 96, 128};
    const double n_reference = 2048;
    fmt::print(
        "time-step study: {} ({} grains of {} m radius, {} kg/m^3, meeting at the escape speed "
        "{:.4g} m/s; the run's contact law)\n",
        config_path, 2, radius, density, speed);
    std::string csv = "case,steps_per_period,dt_s,restitution,peak_overlap_m,spin_rad_s\n";
    double worst_largest_ok = 0.0;  // over the cases: the N from which all are within 1 %
    for (const Case& c : cases) {
      const contact::ContactParameters& law = c.cohesive ? wet.run.contact : dry.run.contact;
      state::ParticleState probe;
      probe.add_grain(0, {}, {}, {}, radius, density, false);
      probe.add_grain(1, {1, 0, 0}, {}, {}, radius, density, false);
      contact::WallParameters wall;
      wall.youngs_modulus = law.youngs_modulus;
      wall.poisson_ratio = law.poisson_ratio;
      const auto unit = sim::choose_time_step(probe, law, wall, speed, 1.0);
      const double period = unit.time_step;  // the shortest period (1 step per period)
      const Outcome ref = collide(law, radius, density, speed, c.offset,
                                  period / n_reference, period);
      std::vector<Outcome> outcomes;
      for (const double n : ns)
        outcomes.push_back(collide(law, radius, density, speed, c.offset, period / n, period));
      const Outcome& finest = outcomes.back();
      for (std::size_t k = 0; k <= ns.size(); ++k) {
        const double n = k < ns.size() ? ns[k] : n_reference;
        const Outcome& o = k < ns.size() ? outcomes[k] : ref;
        csv += fmt::format("\"{}\",{:g},{:.9g},{:.12g},{:.12g},{:.12g}\n", c.name, n, period / n,
                           o.restitution, o.peak_overlap, o.spin);
      }
      fmt::print(
          "{}: shortest period {:.4g} s ({}); reference N = {:g}: restitution {:.6f}, peak "
          "overlap {:.6g} m{}\n",
          c.name, period, unit.reason.substr(unit.reason.find("of the") + 7), n_reference,
          ref.restitution, ref.peak_overlap,
          c.offset > 0 ? fmt::format(", spin {:.6g} rad/s", ref.spin) : std::string());
      fmt::print("  {:>5} {:>11} {:>10} {:>10} {:>12} {:>10} {:>10}{}\n", "N", "dt [s]",
                 "e", "de/128", "overlap [m]", "dxi/128", "dxi/ref",
                 c.offset > 0 ? "   spin/128" : "");
      // The coarsest N from which every finer one is also within 1 % of N = 128.
      double largest_ok = ns.back();
      for (std::size_t k = ns.size(); k-- > 0;) {
        const Outcome& o = outcomes[k];
        const double worst = std::max({relative(o.restitution, finest.restitution),
                                       relative(o.peak_overlap, finest.peak_overlap),
                                       c.offset > 0 ? relative(o.spin, finest.spin) : 0.0});
        if (worst >= 0.01) break;
        largest_ok = ns[k];
      }
      for (std::size_t k = 0; k < ns.size(); ++k) {
        const Outcome& o = outcomes[k];
        fmt::print("  {:>5g} {:>11.4g} {:>10.6f} {:>9.3f}% {:>12.6g} {:>9.3f}% {:>9.3f}%{}\n",
                   ns[k], period / ns[k], o.restitution,
                   100.0 * relative(o.restitution, finest.restitution), o.peak_overlap,
                   100.0 * relative(o.peak_overlap, finest.peak_overlap),
                   100.0 * relative(o.peak_overlap, ref.peak_overlap),
                   c.offset > 0 ? fmt::format(" {:>9.3f}%", 100.0 * relative(o.spin, finest.spin))
                                : std::string());
      }
      // Order of convergence from the errors against the reference at N = 32, 64, 128.
      auto order = [&](auto error) {
        const double e32 = error(outcomes[4]), e64 = error(outcomes[6]), e128 = error(outcomes[8]);
        if (!(e32 > 0 && e64 > 0 && e128 > 0)) return std::string("-");
        return fmt::format("{:.2f}, {:.2f}", std::log2(e32 / e64), std::log2(e64 / e128));
      };
      fmt::print(
          "  order (log2 of the error's ratio, 32 -> 64, 64 -> 128; against N = {:g}): "
          "restitution {}, peak overlap {}{}; within 1 % of N = 128 from N = {:g}\n",
          n_reference, order([&](const Outcome& o) { return std::abs(o.restitution - ref.restitution); }),
          order([&](const Outcome& o) { return std::abs(o.peak_overlap - ref.peak_overlap); }),
          c.offset > 0 ? ", spin " + order([&](const Outcome& o) { return std::abs(o.spin - ref.spin); })
                       : std::string(),
          largest_ok);
      worst_largest_ok = std::max(worst_largest_ok, largest_ok);
    }
    fmt::print(
        "every case within 1 % of N = 128 (restitution, peak overlap, spin) from N = {:g} steps "
        "per shortest period\n",
        worst_largest_ok);
    if (!csv_path.empty()) io::write_file_atomically(csv_path, csv);
  } catch (const std::exception& e) {
    fmt::print(stderr, "regolith_time_step_study: {}\n", e.what());
    return 1;
  }
  return 0;
}
