#include "reproduce_command.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <toml++/toml.h>

#include "core/input_error.hpp"
#include "io/input_file.hpp"
#include "io/output_folder.hpp"
#include "figures_command.hpp"
#include "lune/lune_config.hpp"
#include "lune_cases.hpp"
#include "mpi_farm.hpp"
#include "run_record.hpp"
#include "threads_option.hpp"

namespace regolith::app {

namespace {

namespace fs = std::filesystem;

struct ReproduceOptions {
  std::string out;
  std::string config;  // base config; empty: the reduced-scale lune below
  std::vector<double> bonds{0.0, 5e-4, 0.7, 2.0};
  std::vector<double> hold_spins;  // fractions of Omega_c; empty: the spin-up
  double duration = 300.0;
  bool duration_given = false;
  std::string scale = "reduced";
  bool beyond = false;
  double beyond_step = 0.02;
  double beyond_end = 1.5;
  std::size_t seeds = 1;
  std::size_t jobs = 1;
  bool quiet = false;
};

// The reduced scale that fits a sitting on two cores: 500 grains on a 0.3 m core (the layer is
// about four grains thick, as the paper's), every other setting the paper's.
constexpr const char* reduced_lune =
    "[body]\ncore_radius = 0.3\nregolith_thickness = 0.1\n[grains]\ncount = 500\n";
// The paper's lune (examples/lune/paper_lune.toml): 5000 grains of 2-3 cm on the 1.7 m body.
constexpr const char* paper_lune =
    "[body]\ncore_radius = 1.6870424\nregolith_thickness = 0.12\ngrain_density = 3200.0\n"
    "filling_fraction = 0.55\n[grains]\ncount = 5000\ndiameter_min = 0.02\n"
    "diameter_max = 0.03\n[settle]\nflatten_stages = 2\n";
// Each scale's default duration [s]: at the paper's scale the cohesionless spin-up reaches
// Omega_c after 100 s and then holds 3000 s (the minimum; the paper held up to 30000 s).
constexpr double reduced_duration = 300.0;
constexpr double paper_duration = 3100.0;

// What the cases share beyond the base config: the protocol past Omega_c.
struct ProtocolChoice {
  bool beyond = false;
  double beyond_step = 0.02;
  double beyond_end = 1.5;
};

std::string read_text(const fs::path& path) {
  std::string text;
  lune::read_config_file(path, &text);  // refuses a non-regular, unparsable or empty file
  return text;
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
                        double bond, double hold, double duration, const ProtocolChoice& p) {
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
    if (p.beyond) {
      // Past Omega_c in finer steps, at each case's own interval, holding from the onset on.
      run.insert_or_assign("spin_up_beyond_step", p.beyond_step);
      run.insert_or_assign("spin_up_beyond_end", p.beyond_end);
      run.insert_or_assign("stop_on_onset", true);
    }
  }
  run.insert_or_assign("duration", duration);
  return text_of(root);
}

std::string seed_suffix(std::size_t k) { return k == 0 ? "" : fmt::format("_seed{}", k + 1); }

// Every bed and case of the command, in the order they run: beds first (one per seed, frictionless
// and cohesionless, so every case of a seed shares it), then every case of every seed; a hold
// list replaces the spin-up by one hold per spin.
struct Plan {
  std::vector<LuneCase> beds, cases;
};

// The base config's text: --config's (read and checked before any folder is touched) or the
// scale's.
std::string base_text(const ReproduceOptions& o) {
  if (!o.config.empty()) return read_text(o.config);
  return o.scale == "paper" ? std::string(paper_lune) : std::string(reduced_lune);
}

Plan plan_cases(const ReproduceOptions& o, const fs::path& out, const std::string& base) {
  const bool paper = o.scale == "paper";
  const std::string source =
      !o.config.empty() ? o.config : fmt::format("reproduce base ({} scale)", o.scale);
  const double duration =
      o.duration_given ? o.duration : (paper ? paper_duration : reduced_duration);
  const ProtocolChoice protocol{o.beyond, o.beyond_step, o.beyond_end};
  const fs::path base_dir =
      o.config.empty() ? fs::current_path() : fs::absolute(o.config).parent_path();
  Plan plan;
  std::vector<double> holds = o.hold_spins;
  if (holds.empty()) holds.push_back(0.0);
  for (std::size_t k = 0; k < o.seeds; ++k) {
    const std::string text = seeded(base, source, k);
    const fs::path bed = out / ("settled" + seed_suffix(k));
    plan.beds.push_back({bed.filename().string(), bed, text, source, base_dir, false});
    for (double bond : o.bonds) {
      for (double hold : holds) {
        std::string name = fmt::format("B_{:g}", bond);
        if (hold > 0.0) name += fmt::format("_hold{:g}", hold);
        name += seed_suffix(k);
        plan.cases.push_back({name, out / name,
                              case_config(text, source, bed, bond, hold, duration, protocol),
                              fmt::format("reproduce case {}", name), base_dir, true});
      }
    }
  }
  return plan;
}

// The folder (checked first, by check_new) is this command's own: a second call continues it;
// locked while the command runs.
void check_folder(const ReproduceOptions& o) {
  io::OutputFolder::check_new(o.out, "reproduce", false, "--out", true);
}

io::OutputFolder claim_folder(const ReproduceOptions& o) {
  io::OutputFolder folder = io::OutputFolder::claim(o.out, "reproduce", false, "--out", true);
  for (const char* name :
       {"settled*/*", "B_*/*", "logs/*", "cases/*", "report.md", "*.png", "run.json"}) {
    folder.record(name);
  }
  return folder;
}

std::vector<std::string> report_arguments(const fs::path& out, const Plan& plan) {
  std::vector<std::string> args{out.string()};
  for (const LuneCase& c : plan.cases) args.push_back(c.name);
  return args;
}

// Runs `work`, then ends the session's record as finished, or as stopped (exit status 3) or
// failed when `work` throws.
template <class Work>
void recorded(RunRecord& record, Work work) {
  try {
    work();
  } catch (const CLI::RuntimeError& e) {
    record.end(e.get_exit_code() == 3 ? "stopped" : "failed");
    throw;
  }
  record.end("finished");
}

void reproduce(const ReproduceOptions& o) {
  check_folder(o);
  const std::string base = base_text(o);
  io::OutputFolder folder = claim_folder(o);
  const fs::path out = folder.path();
  const Plan plan = plan_cases(o, out, base);
  BatchOptions batch;
  batch.jobs = o.jobs;
  batch.quiet = o.quiet;
  batch.work_dir = out;
  RunRecord record(out, "reproduce");
  record.set("jobs", o.jobs);
  recorded(record, [&] {
    run_lune_cases(plan.beds, batch);
    run_lune_cases(plan.cases, batch);
  });
  exec_python_module("regolith.reproduce", report_arguments(out, plan));
}

// The same over MPI ranks: rank 0 claims the folder and checks every config before any rank
// works; the ranks share the beds, then the cases; rank 0 writes the report.
void reproduce_over_ranks(const ReproduceOptions& o) {
  MpiWorld world;
  std::optional<io::OutputFolder> folder;
  fs::path out;
  Plan plan;
  world.on_rank0_or_stop([&] {
    check_folder(o);
    const std::string base = base_text(o);
    folder.emplace(claim_folder(o));
    out = folder->path();
    plan = plan_cases(o, out, base);
    check_case_configs(plan.beds);
    check_case_configs(plan.cases);
  });
  out = world.broadcast(out.string());
  if (world.rank() != 0) plan = plan_cases(o, out, base_text(o));
  BatchOptions batch;
  batch.quiet = o.quiet || world.rank() != 0;
  batch.work_dir = out;
  std::optional<RunRecord> record;
  if (world.rank() == 0) {
    record.emplace(out, "reproduce");
    record->set("mpi_ranks", world.size());
  }
  auto work = [&] {
    world.run_cases(plan.beds, batch);
    world.run_cases(plan.cases, batch);
  };
  if (record) recorded(*record, work);
  else work();
  world.finalize();
  if (world.rank() != 0) return;
  exec_python_module("regolith.reproduce", report_arguments(out, plan));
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
  CLI::Option* duration =
      cmd->add_option("--duration", o->duration,
                      "Simulated seconds of each run (default 300 at the reduced scale, 3100 at "
                      "the paper's)")
          ->check(CLI::PositiveNumber);
  cmd->add_option("--scale", o->scale,
                  "reduced (500 grains on a 0.3 m core, minutes) or paper (the paper's 5000-grain "
                  "lune on the 1.7 m body, hours); --config replaces either")
      ->check(CLI::IsMember({"reduced", "paper"}));
  cmd->add_flag("--beyond", o->beyond,
                "Raise the spin past Omega_c in finer steps until the bed fails, and hold from "
                "its onset on: each bed's own failure spin");
  cmd->add_option("--beyond-step", o->beyond_step,
                  "With --beyond: the raise per interval past Omega_c [Omega_c] (default 0.02)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--beyond-end", o->beyond_end,
                  "With --beyond: the highest spin [Omega_c] (default 1.5)")
      ->check(CLI::Range(1.0, 10.0));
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
  add_threads_option(*cmd);
  cmd->callback([o, duration] {
    o->duration_given = duration->count() > 0;
    if (!o->config.empty() && o->scale != "reduced") {
      throw InputError("give --config or --scale, not both (--config replaces the scale's lune)");
    }
    if (launched_by_mpi()) {
      reproduce_over_ranks(*o);
    } else {
      reproduce(*o);
    }
  });
}

}  // namespace regolith::app
