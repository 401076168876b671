#pragma once

#include <algorithm>
#include <cstdint>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "lune/lune_config.hpp"
#include "lune/onset_criterion.hpp"
#include "lune/scenario.hpp"
#include "lune/speed_profile.hpp"
#include "sim/simulation.hpp"

// What the run watches for as the spin rises (the paper's diagnostics):
//   - failure onset: after the noise window (the first spin-up interval, or the first tenth of a
//     hold, whose largest bin speed is reported as the pre-spin noise), the first speed profile
//     at which a latitude bin shows sustained motion (onset_criterion.hpp: its free grains' mean
//     displacement past run.onset_displacement mean diameters and still growing over
//     run.onset_rising_intervals profiles); the onset's bin is the one that has moved farthest;
//   - lofted grains and where they come down (their first contact again), per hemisphere;
//   - lofted grains: a free grain with no contact (grain or wall) that has risen half its radius
//     above its height at the run's start while moving up, clear of the side walls; each is
//     recorded once, with its orbit from its state (two-body elements about the body's centre, mu =
//     g(R2) R2^2, the inertial velocity v + omega x r) beside the theory's fission orbit for its
//     latitude and spin;
//   - the mode at onset: fission if a grain was lofted before the onset or within one profile
//     interval after it, landslide otherwise;
//   - what stayed: the 3-deg latitude bins in which no free grain has moved a tenth of a mean
//     diameter from its start (the intact caps).

namespace regolith::lune {

class FailureWatch {
 public:
  /// Both are kept by reference: they must outlive the watch.
  FailureWatch(const LuneConfig& config, const Scenario& scenario);

  /// Records the grains' start positions (the run's settled state).
  void start(const state::ParticleState& grains);

  /// A speed profile: 60 mean horizontal speeds [m/s], bin b covering -90 + 3b .. -87 + 3b deg.
  /// Returns true when it marks the onset.
  bool observe_profile(double time, double run_time, double spin,
                       const std::vector<double>& bin_speeds, const state::ParticleState& grains);

  /// Looks for newly lofted grains; returns how many it recorded.
  std::size_t check_lofting(const sim::Simulation& sim, double run_time, double omega, double spin);

  const std::string& lofted_rows() const { return lofted_rows_; }
  /// step, time_s, run_time_s, id, latitude_deg of each lofted grain's first contact after.
  const std::string& landed_rows() const { return landed_rows_; }
  static const char* lofted_header();
  nlohmann::json summary(const state::ParticleState& now, double interval) const;
  const nlohmann::json& onset() const { return onset_; }
  /// The grain's position at the run's start (nullptr for an unknown id).
  const Vec3* start_position(std::uint64_t id) const {
    const auto it = start_.find(id);
    return it == start_.end() ? nullptr : &it->second;
  }

  /// The watch's state as text, for checkpoints, and back.
  std::string save() const;
  void load(const std::string& text);

 private:
  /// The largest displacement [m] of a free grain from its start, in each latitude bin (by its
  /// start); -1 for a bin without free grains.
  std::vector<double> bin_displacements(const state::ParticleState& grains) const;
  /// The mean displacement [m] of the free grains from their start in each bin (by start); -1
  /// for a bin without free grains.
  std::vector<double> bin_mean_displacements(const state::ParticleState& grains) const;

  const LuneConfig* c_;
  const Scenario* scene_;  // the surface coordinates
  std::unordered_map<std::uint64_t, Vec3> start_;
  OnsetCriterion criterion_;
  double noise_ = -1.0;
  nlohmann::json onset_;         // null until found
  nlohmann::json first_lofted_;  // null until found
  std::set<std::uint64_t> lofted_;
  std::size_t bound_ = 0;
  std::size_t escaping_ = 0;
  std::string lofted_rows_;
  std::set<std::uint64_t> in_flight_;  // lofted, not yet down (ordered: saved the same way)
  std::size_t lofted_north_ = 0, lofted_south_ = 0, landed_north_ = 0, landed_south_ = 0;
  std::string landed_rows_;
};

}  // namespace regolith::lune
