#include "lune_commands.hpp"

#include <csignal>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "lune/lune_run.hpp"

namespace regolith::app {

namespace {

std::atomic<bool> stop_requested{false};

extern "C" void request_stop(int) { stop_requested.store(true); }

struct LuneOptions {
  std::string config;
  std::string out;
  std::string resume;
  bool quiet = false;
  double progress_interval = 0.0;
  double stop_at_time = -1.0;
};

// An interrupted run (Ctrl-C, a batch system's SIGTERM) writes a checkpoint and stops cleanly.
class StopOnSignals {
 public:
  StopOnSignals() {
    previous_int_ = std::signal(SIGINT, request_stop);
    previous_term_ = std::signal(SIGTERM, request_stop);
  }
  ~StopOnSignals() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

void run_lune(const LuneOptions& o, bool with_run) {
  lune::DriverOptions options;
  options.with_run = with_run;
  options.quiet = o.quiet;
  options.progress_interval = o.progress_interval;
  if (o.stop_at_time >= 0.0) options.stop_at_time = o.stop_at_time;
  options.stop_requested = &stop_requested;
  StopOnSignals signals;
  lune::DriverResult result;
  if (!o.resume.empty()) {
    if (!o.config.empty() || !o.out.empty()) {
      throw InputError(
          "--resume DIR takes no CONFIG nor --out: the run's settings are in "
          "DIR/config.resolved.toml");
    }
    result = lune::resume_lune_run(o.resume, options);
  } else {
    if (o.config.empty() || o.out.empty()) {
      throw InputError("give CONFIG and --out DIR (or --resume DIR)");
    }
    lune::LuneConfig config = lune::load_lune_config(o.config);  // before DIR is touched
    result = lune::start_lune_run(config, o.out, options);
  }
  // A stopped run is not an error, but scripts must be able to tell it from a finished one.
  if (result == lune::DriverResult::stopped) throw CLI::RuntimeError(3);
}

void add_lune_command(CLI::App& app, const char* name, const char* description, bool with_run) {
  auto o = std::make_shared<LuneOptions>();
  CLI::App* cmd = app.add_subcommand(name, description);
  cmd->add_option("config", o->config, "Lune config (TOML); see examples/lune/ and docs/lune.md")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder (must not hold a run yet)");
  cmd->add_option("--resume", o->resume, "Continue the interrupted run in this folder")
      ->check(CLI::ExistingDirectory);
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
  add_lune_command(app, "settle",
                   "Settle a regolith bed on a lune of the body as the paper does (HCP lattice, "
                   "closing walls, staged gravity cuts with drag and lid) and save it for reuse",
                   false);
  add_lune_command(app, "simulate",
                   "Run a lune: settle (or start from run.settled) and hold at the configured spin "
                   "with shell gravity and rotating-frame forces; checkpoints, --resume",
                   true);
}

}  // namespace regolith::app
