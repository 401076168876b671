#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "lune/lune_config.hpp"
#include "lune/lune_folder.hpp"
#include "lune/resume_rules.hpp"
#include "lune/stage_plan.hpp"

// The protocol of a run as a list of stages (the paper's settling, then the run at spin), and
// the one driver that carries the grains of any scenario (config.scenario: the lune, the full
// sphere; scenario.hpp) through them: it writes the outputs, checkpoints, reports progress and
// resumes an interrupted run bit for bit.
//
// Output folder:
//   regolith-output.json  the manifest: its kind (the scenario's name), run id, the files it writes
//   config.resolved.toml  every setting, defaults included (a resume reads this one)
//   energy.csv            the ledger every output.energy_every steps, with step and stage
//   events.jsonl          stage starts and ends, warnings, grains lost, checkpoints, resumes
//   lost_grains.csv       grains that left through the top, with their state and time
//   speed_profile.csv     the 60 latitude bins' mean horizontal speeds, every profile_interval
//   snapshots.csv         time and file of every snapshot (the logs above and this one are
//                         appended; a checkpoint records their lengths)
//   snapshots/*.vtp, grains.pvd   grain snapshots (stage ends; the run's snapshot_interval)
//   stages.csv            one row per finished stage: gravity, time step, steps, times, reason
//   settled.ckpt, settled_grains.csv   the settled bed, reusable by run.settled
//   final_grains.csv      the grains at the end of the run
//   summary.json          the bed's measures and the timings
//   checkpoints/          the newest output.keep_checkpoints checkpoints

namespace regolith::lune {

/// What a running lune reports to DriverOptions::on_progress.
struct LuneProgress {
  std::string stage;             ///< the stage's name (settle_..., run)
  std::size_t stage_index = 0;   ///< from 0
  std::size_t stages = 0;
  double time_s = 0.0;           ///< simulated time since the run began
  double stage_time_s = 0.0;     ///< since the stage began
  double stage_max_s = 0.0;      ///< the stage's length (at most, for a settling stage)
  double spin_over_critical = 0.0;
  std::size_t lost = 0;          ///< grains removed so far
  double steps_per_s = 0.0;
  double eta_s = 0.0;            ///< wall clock left in the stage (at most, for settling)
};

struct DriverOptions {
  bool with_run = true;  ///< false: `regolith settle` (stop after the settling)
  bool quiet = false;
  double progress_interval = 0.0;  ///< [s] wall clock; 0: 2 s on a terminal, 30 s otherwise
  double stop_at_time = std::numeric_limits<double>::infinity();  ///< [s] simulated: checkpoint
                                                                  ///< and stop there
  const std::atomic<bool>* stop_requested = nullptr;              ///< set by a signal handler
  bool overwrite = false;  ///< a new run may replace this kind's earlier output in the folder
  /// A resume may continue with a config.resolved.toml whose keys of resumable_config_changes
  /// were edited since the checkpoint (recorded in events.jsonl); any other edit is refused.
  bool accept_config_change = false;
  /// Called with the run's folder once it is claimed (a start) or its checkpoint accepted (a
  /// resume), before the first step: where the caller writes what it keeps there (run.json).
  std::function<void(const std::filesystem::path&)> on_folder_ready;
  /// Called every progress_interval of wall clock (2 s when 0), quiet or not; returning false
  /// checkpoints and stops the run (DriverResult::stopped), as a signal does.
  std::function<bool(const LuneProgress&)> on_progress;
};

enum class DriverResult { finished, stopped };

/// Starts a new run of `config` in `out`: a new or empty folder, or (with options.overwrite) one
/// holding an earlier output of the same scenario, whose files are removed first.
DriverResult start_lune_run(const LuneConfig& config, const std::filesystem::path& out,
                            const DriverOptions& options);

/// Continues the run in `out` from its newest readable checkpoint (older ones are tried when the
/// newest is refused, each refusal reported); InputError when there is none.
DriverResult resume_lune_run(const std::filesystem::path& out, const DriverOptions& options);

}  // namespace regolith::lune
