#include "reproduce_command.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/input_error.hpp"
#include "io/input_file.hpp"
#include "io/output_folder.hpp"
#include "figures_command.hpp"
#include "lune/lune_config.hpp"
#include "lune_cases.hpp"

namespace regolith::app {

namespace {

namespace fs = std::filesystem;

struct ReproduceOptions {
  std::string out;
  std::string config;  // base config; empty: the reduced-scale lune below
  std::vector<double> bonds{0.0, 5e-4, 0.7, 2.0};
  std::vector<double> hold_spins;  // fractions of Omega_c; empty: the spin-up
  double duration = 300.0;
  std::size_t seeds = 1;
  std::size_t jobs = 1;
  bool quiet = false;
};

// The reduced scale that fits a sitting on two cores: 500 grains on a 0.3 m core (the layer is
// about four grains thick, as the paper's), every other setting the paper's.
constexpr const char* reduced_lune =
    "[body]\ncore_radius = 0.3\nregolith_thickness = 0.1\n[grains]\ncount = 500\n";

std::string read_text(const fs::path& path) {
  return io::read_input_file(path, "--config", std::size_t{1} << 24);
}

toml::table parse_base(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: {}", source, e.source().begin.line, e.description()));
  }
}

toml::table& table_in(toml::table& root, const char* key, const std::string& source) {
  if (!root.contains(key)) root.insert(key, toml::table{});
  toml::table* t = root[key].as_table();
  if (!t) throw InputError(fmt::format("{}: {} must be a table", source, key));
  return *t;
}

std::string text_of(const toml::table& root) {
  std::ostringstream text;
  text << root << '\n';
  return text.str();
}

// Seed k (from 0) of an ensemble: the base's grains.seed (1 unless given) plus k, so its own
// grain sizes and settling velocities; seed 0 is the base itself.
std::string seeded(const std::string& base, const std::string& source, std::size_t k) {
  toml::table root = parse_base(base, source);
  toml::table& grains = table_in(root, "grains", source);
  const std::int64_t first = grains["seed"].value_or<std::int64_t>(1);
  grains.insert_or_assign("seed", first + static_cast<std::int64_t>(k));
  return text_of(root);
}

// A case's config: the (seeded) base with its [run] keys set, replacing any the base gives. A
// hold spin > 0 holds that fraction of Omega_c; 0 runs the paper's spin-up.
std::string case_config(const std::string& base, const std::string& source, const fs::path& bed,
                        double bond, double hold, double duration) {
  toml::table root = parse_base(base, source);
  toml::table& run = table_in(root, "run", source);
  for (const char* key : {"spin", "spin_over_critical", "bond", "settled", "enabled", "spin_up"})
    run.erase(key);
  if (toml::table* contact = run["contact"].as_table()) contact->erase("tensile_strength");
  run.insert_or_assign("settled", bed.string());
  run.insert_or_assign("bond", bond);
  if (hold > 0.0) {
    run.insert_or_assign("spin_up", false);
    run.insert_or_assign("spin_over_critical", hold);
  } else {
    run.insert_or_assign("spin_up", true);
    // The paper's spin-up is far faster than any real one; its frame has no Euler force, whose
    // ramps would here exceed gravity a hundredfold (the run warns when it is on).
    run.insert_or_assign("euler", false);
  }
  run.insert_or_assign("duration", duration);
  return text_of(root);
}

std::string seed_suffix(std::size_t k) { return k == 0 ? "" : fmt::format("_seed{}", k + 1); }

void reproduce(const ReproduceOptions& o) {
  // The folder is checked first; it is this command's own (a second call continues it), locked
  // while the command runs.
  io::OutputFolder::check_new(o.out, "reproduce", false, "--out", true);
  const std::string base = o.config.empty() ? std::string(reduced_lune) : read_text(o.config);
  const std::string source = o.config.empty() ? "reproduce base" : o.config;
  const fs::path base_dir =
      o.config.empty() ? fs::current_path() : fs::absolute(o.config).parent_path();
  io::OutputFolder folder = io::OutputFolder::claim(o.out, "reproduce", false, "--out", true);
  for (const char* name : {"settled*/*", "B_*/*", "logs/*", "cases/*", "report.md", "*.png"}) {
    folder.record(name);
  }
  const fs::path out = folder.path();
  // One settled bed per seed (frictionless and cohesionless, so every case of a seed shares it),
  // then every case of every seed; a hold list replaces the spin-up by one hold per spin.
  std::vector<LuneCase> beds, cases;
  std::vector<double> holds = o.hold_spins;
  if (holds.empty()) holds.push_back(0.0);
  for (std::size_t k = 0; k < o.seeds; ++k) {
    const std::string text = seeded(base, source, k);
    const fs::path bed = out / ("settled" + seed_suffix(k));
    beds.push_back({bed.filename().string(), bed, text, source, base_dir, false});
    for (double bond : o.bonds) {
      for (double hold : holds) {
        std::string name = fmt::format("B_{:g}", bond);
        if (hold > 0.0) name += fmt::format("_hold{:g}", hold);
        name += seed_suffix(k);
        cases.push_back({name, out / name, case_config(text, source, bed, bond, hold, o.duration),
                         fmt::format("reproduce case {}", name), base_dir, true});
      }
    }
  }
  BatchOptions batch;
  batch.jobs = o.jobs;
  batch.quiet = o.quiet;
  batch.work_dir = out;
  run_lune_cases(beds, batch);
  run_lune_cases(cases, batch);
  std::vector<std::string> args{out.string()};
  for (const LuneCase& c : cases) args.push_back(c.name);
  exec_python_module("regolith.reproduce", args);
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "Run the paper's four Bond-number regimes on one settled lune with its spin-up, and write "
      "report.md (onset latitude, spin and mode against the theory) with figures");
  cmd->add_option("--out", o->out, "Output folder (a second call resumes or skips finished cases)")
      ->required();
  cmd->add_option("--config", o->config,
                  "Base lune config (default: 500 grains on a 0.3 m core; "
                  "examples/lune/paper_lune.toml for the paper's scale)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--bonds", o->bonds, "Bond numbers of the cases (default 0 5e-4 0.7 2)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", o->duration, "Simulated seconds of each run (default 300)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--hold-spins", o->hold_spins,
                  "Instead of the spin-up, hold each case at each of these spins [Omega_c] "
                  "(e.g. 0.95 1 1.05), each from the same settled bed")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seeds", o->seeds,
                  "Seeds per case (the paper averaged six): each settles its own bed; the report "
                  "gives their mean and spread (default 1)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--jobs", o->jobs,
                  "Runs at once, as child processes logging to OUT/logs (default 1: in this "
                  "process, one after another)")
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { reproduce(*o); });
}

}  // namespace regolith::app
