#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/append_file.hpp"
#include "io/checkpoint.hpp"

// What the lune driver (lune_run.cpp) carries through a checkpoint besides the grains, and the
// run's append-only logs whose lengths a checkpoint records.

namespace regolith::lune {

// Stored as one JSON attachment ("driver"); nlohmann writes doubles so that they read back
// exactly.
struct DriverState {
  std::size_t stage = 0;
  bool started = false;  // false: the stage has not begun (grains are the last end)
  bool with_run = true;
  double stage_start_time = 0.0;
  std::uint64_t stage_start_step = 0;
  double time_step = 0.0;
  double lid = 0.0;  // [m] lid height; 0: none
  double start_half_width = 0.0;
  double mechanical_before = 0.0;  // the previous stage's energy at its end (for the ledger)
  double next_snapshot_time = 0.0;
  double next_checkpoint_time = 0.0;
  std::size_t snapshot_index = 0;
  std::size_t lost = 0;
  double lost_mass_north = 0.0;  // [kg] by the latitude where they left
  double lost_mass_south = 0.0;
  // The append-only logs' lengths [bytes] at this checkpoint: a resume cuts them back to these.
  std::uint64_t energy_bytes = 0;
  std::uint64_t events_bytes = 0;
  std::uint64_t lost_bytes = 0;
  std::uint64_t snapshots_bytes = 0;
  std::uint64_t profile_bytes = 0;
  double frozen_at = -1.0;  // run time at which the spin-up stopped raising; < 0: not
  double next_profile_time = 0.0;
  std::string watch;  // the failure watch's state (run stage)
  nlohmann::json stages_done = nlohmann::json::array();
  nlohmann::json settled;      // the settled bed's measures, once settled
  double wall_seconds = 0.0;   // of the earlier sessions of this run
  bool settled_start = false;  // the run began from run.settled's bed
  // The run's identity: a resume accepts only checkpoints of this run and of this config.
  std::string run_id;
  std::string config_hash;
  std::string bed_hash;
  // The health check's reference for the current stage (its start's total energy and scale).
  double health_total = 0.0;
  double health_scale = 0.0;

  NLOHMANN_DEFINE_TYPE_INTRUSIVE(DriverState, stage, started, with_run, stage_start_time,
                                 stage_start_step, time_step, lid, start_half_width,
                                 mechanical_before, next_snapshot_time, next_checkpoint_time,
                                 snapshot_index, lost, lost_mass_north, lost_mass_south,
                                 energy_bytes, events_bytes, lost_bytes, snapshots_bytes,
                                 profile_bytes, frozen_at, next_profile_time, watch, stages_done,
                                 settled, wall_seconds, settled_start, run_id, config_hash,
                                 bed_hash, health_total, health_scale)

  /// The state a checkpoint attached ("driver"); InputError naming `where` if unreadable.
  static DriverState from(const io::Attachments& a, const std::string& where);
};

/// The header of lost_grains.csv.
extern const char* const lost_header;

// The run's logs, appended row by row (O(1) per row however long the run): energy.csv,
// events.jsonl, lost_grains.csv, snapshots.csv (the snapshots' times, from which grains.pvd is
// written) and speed_profile.csv. A checkpoint records their lengths; a resume cuts them back.
struct RunLogs {
  std::optional<io::AppendFile> energy, events, lost, snapshots, profile;

  static std::string energy_header();
  static constexpr const char* profile_header =
      "step,time_s,run_time_s,spin,spin_over_critical,latitude_lo_deg,latitude_hi_deg,grains,"
      "mean_horizontal_speed_m_s\n";

  /// A new run: every log starts with its header.
  void create(const std::filesystem::path& out);
  /// A resume: every log cut back to the length its checkpoint recorded.
  void reopen(const std::filesystem::path& out, const DriverState& d);
  /// On the disk before a checkpoint records their lengths.
  void sync_into(DriverState& d);
};

}  // namespace regolith::lune
