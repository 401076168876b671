#include "lune_commands.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <ranges>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/output_folder.hpp"
#include "lune/lune_run.hpp"
#include "lune/repose_angle.hpp"
#include "lune/shear_strength.hpp"
#include "lune/tensile_strength.hpp"
#include "run_record.hpp"
#include "stop_on_signals.hpp"
#include "threads_option.hpp"
#include "theory/bond_number.hpp"

namespace regolith::app {

namespace {

struct LuneOptions {
  std::string config;
  std::string out;
  std::string resume;
  bool quiet = false;
  double progress_interval = 0.0;
  double stop_at_time = -1.0;
  bool overwrite = false;
  bool accept_config_change = false;
};

void run_lune(const LuneOptions& o, bool with_run) {
  lune::DriverOptions options;
  options.with_run = with_run;
  options.quiet = o.quiet;
  options.progress_interval = o.progress_interval;
  if (o.stop_at_time >= 0.0) options.stop_at_time = o.stop_at_time;
  options.stop_requested = &stop_requested();
  options.overwrite = o.overwrite;
  options.accept_config_change = o.accept_config_change;
  std::optional<RunRecord> record;
  std::filesystem::path folder;
  options.on_folder_ready = [&](const std::filesystem::path& dir) {
    folder = dir;
    record.emplace(dir, with_run ? "simulate" : "settle");
  };
  StopOnSignals signals;
  lune::DriverResult result;
  if (!o.resume.empty()) {
    if (!o.config.empty() || !o.out.empty() || o.overwrite) {
      throw InputError(
          "--resume DIR takes no CONFIG, --out nor --overwrite: the run's settings are in "
          "DIR/config.resolved.toml");
    }
    result = lune::resume_lune_run(o.resume, options);
  } else {
    if (o.config.empty() || o.out.empty()) {
      throw InputError("give CONFIG and --out DIR (or --resume DIR)");
    }
    if (o.accept_config_change) {
      throw InputError("--accept-config-change goes with --resume DIR only");
    }
    lune::LuneConfig config = lune::load_lune_config(o.config);  // before DIR is touched
    lune::check_new_output(o.out, o.overwrite, config.scenario);  // before any work
    result = lune::start_lune_run(config, o.out, options);
  }
  if (record) {
    record->set("time_steps", lune_time_steps(folder));
    record->end(result == lune::DriverResult::stopped ? "stopped" : "finished");
  }
  // A stopped run is not an error, but scripts must be able to tell it from a finished one.
  if (result == lune::DriverResult::stopped) throw CLI::RuntimeError(3);
}

struct CalibrateOptions {
  std::string config;
  std::string out;
  std::size_t seeds = 3;
  double gravity = 9.81;
  bool quiet = false;
  bool overwrite = false;
  bool shear = false;
};

void run_calibrate(const CalibrateOptions& o) {
  const lune::LuneConfig config = lune::load_lune_config(o.config);
  std::optional<io::OutputFolder> folder;  // claimed (and locked) before the measurement
  std::optional<RunRecord> record;
  if (!o.out.empty()) {
    folder.emplace(io::OutputFolder::claim(o.out, "calibration", o.overwrite));
    folder->record("run.json");
    record.emplace(folder->path(), "calibrate");
  }
  lune::ReposeSettings settings;
  settings.seeds = o.seeds;
  settings.gravity = o.gravity;
  auto progress = [&](const std::string& line) {
    if (!o.quiet) fmt::print(stderr, "{}\n", line);
  };
  progress(fmt::format(
      "calibrate: angle of repose of a column collapse, {} seed(s), g = {} m/s^2, the run's "
      "contact law without cohesion (mu = {}, mu_r = {}) and grains ({}..{} m)",
      o.seeds, o.gravity, config.run.contact.friction, config.run.contact.rolling_friction,
      config.grains.diameter_min, config.grains.diameter_max));
  const lune::ReposeResult result =
      lune::measure_repose_angle(config, config.run.contact, settings, progress);
  const double deg = 180.0 / 3.141592653589793;
  fmt::print(
      "angle of repose: {:.2f} +- {:.2f} deg (seeds: {:.2f} deg)\n", result.angle * deg,
      result.uncertainty * deg,
      fmt::join(result.angles | std::views::transform([&](double a) { return a * deg; }), ", "));
  fmt::print("use it with run.calibration = \"{}\" (or run.friction_angle_deg = {:.2f})\n",
             o.out.empty() ? "DIR" : o.out, result.angle * deg);
  nlohmann::json tension;
  if (config.run.contact.tensile_strength > 0.0) {
    lune::TensileSettings t;
    t.seeds = o.seeds;
    t.gravity = o.gravity;
    progress(fmt::format(
        "calibrate: bulk tensile strength by direct tension, {} seed(s), the run's cohesion "
        "sigma_yy = {:.4g} Pa (B = {:.4g}) at the test's gravity",
        o.seeds, config.run.contact.tensile_strength, config.run.bond));
    const lune::TensileResult r =
        lune::measure_tensile_strength(config, config.run.contact, t, progress);
    const double cohesion = theory::cohesion_from_tensile_strength(r.strength, result.angle);
    const double theory_cohesion =
        theory::cohesion_from_tensile_strength(r.theory_strength, result.angle);
    fmt::print(
        "tensile strength: {:.4g} +- {:.2g} Pa = {:.3f} sigma_yy (packing {:.3f}, {:.2f} contacts "
        "per grain); the theory's sigma_yy phi cos(45 deg) / sqrt(3) = {:.3f} sigma_yy, Rumpf's "
        "phi k F_c / (pi d^2) = {:.3f} sigma_yy\n",
        r.strength, r.uncertainty, r.ratio, r.packing, r.coordination,
        r.theory_strength / r.contact_strength, r.rumpf_strength / r.contact_strength);
    fmt::print("bulk cohesion c = sigma_t tan(theta) = {:.4g} Pa (the theory assumes {:.4g} Pa)\n",
               cohesion, theory_cohesion);
    tension = {{"method",
                "direct tension of a packed periodic bed between a floor and a plate of fixed "
                "grains, gravity off, the plate pulled up quasi-statically"},
               {"contact_tensile_strength_pa", r.contact_strength},
               {"tensile_strength_pa", r.strength},
               {"uncertainty_pa", r.uncertainty},
               {"over_contact_strength", r.ratio},
               {"per_seed_pa", r.strengths},
               {"packing", r.packing},
               {"contacts_per_grain", r.coordination},
               {"theory_tensile_strength_pa", r.theory_strength},
               {"rumpf_tensile_strength_pa", r.rumpf_strength},
               {"cohesion_pa", cohesion},
               {"theory_cohesion_pa", theory_cohesion}};
  }
  nlohmann::json shear;
  if (o.shear) {
    lune::ShearSettings s;
    s.seeds = o.seeds;
    s.gravity = o.gravity;
    progress(fmt::format(
        "calibrate: shear strength by simple shear under {} normal stresses, the run's contact law "
        "(limit_force = {}) with its Bond number at the test's gravity",
        s.normal_stresses.size(),
        config.run.contact.limit_force == contact::LimitForce::hertz ? "hertz" : "total"));
    const lune::ShearResult r = lune::measure_shear_strength(config, config.run.contact, s, progress);
    const double deg = 180.0 / 3.141592653589793;
    fmt::print(
        "shear strength (peak): c = {:.4g} +- {:.2g} Pa{}, theta = {:.2f} +- {:.2f} deg; steady: "
        "c = {:.4g} Pa, theta = {:.2f} deg (normal stresses {:.4g}..{:.4g} Pa)\n",
        r.peak_cohesion, r.peak_cohesion_error,
        r.test_tensile_strength > 0.0
            ? fmt::format(" = {:.3f} sigma_yy of the test", r.peak_cohesion_ratio)
            : std::string(),
        r.peak_angle * deg, r.peak_angle_error * deg, r.steady_cohesion, r.steady_angle * deg,
        r.points.front().normal, r.points.back().normal);
    shear = {{"method",
              "simple shear of a packed periodic bed between a floor and a plate of fixed grains, "
              "gravity off, the plate pressed at sigma_n by a servo and dragged quasi-statically"},
             {"test_tensile_strength_pa", r.test_tensile_strength},
             {"layer_weight_pa", r.layer_weight},
             {"peak_cohesion_pa", r.peak_cohesion},
             {"peak_cohesion_error_pa", r.peak_cohesion_error},
             {"peak_cohesion_over_sigma_yy", r.peak_cohesion_ratio},
             {"peak_friction_angle_deg", r.peak_angle * deg},
             {"peak_friction_angle_error_deg", r.peak_angle_error * deg},
             {"steady_cohesion_pa", r.steady_cohesion},
             // The test runs at its own gravity with sigma_yy scaled to keep B: stresses scale
             // with gravity, so these are the run's.
             {"peak_cohesion_at_run_gravity_pa",
              r.peak_cohesion * config.body.surface_gravity() / o.gravity},
             {"steady_cohesion_at_run_gravity_pa",
              r.steady_cohesion * config.body.surface_gravity() / o.gravity},
             {"steady_friction_angle_deg", r.steady_angle * deg}};
    for (const auto& p : r.points) {
      shear["points"].push_back(
          {{"normal_pa", p.normal}, {"peak_pa", p.peak}, {"steady_pa", p.steady}});
    }
  }
  if (!folder) return;
  nlohmann::json j = {{"method",
                       "column collapse (dam break), heap slope fitted between 20 and 80 % "
                       "of its height"},
                      {"angle_deg", result.angle * deg},
                      {"uncertainty_deg", result.uncertainty * deg},
                      {"seeds", result.angles.size()},
                      {"gravity_m_s2", o.gravity},
                      {"tangential_stiffness_n_m", result.tangential_stiffness},
                      {"rolling_stiffness_n_m_rad", result.rolling_stiffness},
                      {"config", o.config}};
  if (!tension.is_null()) j["tension"] = tension;
  if (!shear.is_null()) j["shear"] = shear;
  for (std::size_t k = 0; k < result.angles.size(); ++k) {
    j["per_seed"].push_back({{"angle_deg", result.angles[k] * deg},
                             {"fit_error_deg", result.fit_errors[k] * deg},
                             {"grains", result.grains[k]}});
  }
  std::string profile = "x_m,heap_top_m\n";
  for (const auto& [x, h] : result.profile) profile += fmt::format("{:.6g},{:.6g}\n", x, h);
  folder->record("repose_profile.csv");
  io::write_file_atomically(folder->path() / "repose_profile.csv", profile);
  folder->record("calibration.json");
  io::write_file_atomically(folder->path() / "calibration.json", j.dump(2) + "\n");
  record->end("finished");
  folder->complete();
}

void add_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Measure the bulk angle of friction of the config's grains and run contact law (angle of "
      "repose of a column collapse), for the critical spin Omega_c, and with cohesion (run.bond) "
      "the bulk tensile strength and cohesion (direct tension)");
  cmd->add_option("config", o->config, "Lune config (TOML): its [grains] and [run.contact]")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Folder for calibration.json and repose_profile.csv");
  cmd->add_option("--seeds", o->seeds, "Heaps to average (default 3)")->check(CLI::Range(1, 100));
  cmd->add_option("--gravity", o->gravity, "Gravity of the test [m/s^2] (default 9.81)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  cmd->add_flag("--overwrite", o->overwrite,
                "Replace an earlier calibration in --out (only the files it wrote)");
  cmd->add_flag("--shear", o->shear,
                "Also measure the bulk cohesion and friction angle together by simple shear at "
                "several normal stresses (tau = c + sigma tan theta)");
  add_threads_option(*cmd);
  cmd->callback([o] { run_calibrate(*o); });
}

void add_lune_command(CLI::App& app, const char* name, const char* description, bool with_run) {
  auto o = std::make_shared<LuneOptions>();
  CLI::App* cmd = app.add_subcommand(name, description);
  add_threads_option(*cmd);
  cmd->add_option("config", o->config,
                  "Run config (TOML); see examples/lune/, examples/sphere/ and docs/lune.md")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out,
                  "Output folder: new, empty, or an earlier output of this scenario (with "
                  "--overwrite)");
  cmd->add_option("--resume", o->resume, "Continue the interrupted run in this folder")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--overwrite", o->overwrite,
                "Replace the earlier output in --out (only the files it wrote)");
  cmd->add_flag("--accept-config-change", o->accept_config_change,
                fmt::format("With --resume: continue although config.resolved.toml was edited "
                            "since the checkpoint, if only {} changed (recorded in events.jsonl)",
                            fmt::join(lune::resumable_config_changes(), ", ")));
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  cmd->add_option("--progress-interval", o->progress_interval,
                  "Seconds (wall clock) between progress lines; default 2 on a terminal, 30 "
                  "otherwise")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--stop-at-time", o->stop_at_time,
                  "Checkpoint and stop once the simulated time reaches this [s] (exit status 3; "
                  "continue with --resume)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([o, with_run] { run_lune(*o, with_run); });
}

}  // namespace

void add_lune_commands(CLI::App& app) {
  add_lune_command(
      app, "settle",
      "Settle a regolith bed as the paper does (a lattice, staged gravity cuts with "
      "drag and lid; on a lune of the body, closing side walls; scenario = \"sphere\": "
      "a shell on the whole body) and save it for reuse",
      false);
  add_lune_command(app, "simulate",
                   "Run a lune (or, with scenario = \"sphere\", the whole body): settle (or start "
                   "from run.settled), then hold or spin up with shell gravity and rotating-frame "
                   "forces; checkpoints, --resume",
                   true);
  add_calibrate_command(app);
}

}  // namespace regolith::app
