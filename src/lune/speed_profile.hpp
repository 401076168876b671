#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "lune/scenario.hpp"
#include "state/particle_state.hpp"

// The paper's speed profile: the free grains' mean horizontal speed in 60 latitude bins of 3 deg,
// read through the scenario's surface coordinates (speed_profile.csv, and the failure watch's
// input).

namespace regolith::lune {

/// The paper's 60 latitude bins of 3 deg: bin b covers -90 + 3b .. -87 + 3b deg.
inline constexpr std::size_t latitude_bins = 60;
inline std::size_t latitude_bin(double latitude_deg) {
  return static_cast<std::size_t>(std::clamp((latitude_deg + 90.0) / 3.0, 0.0, 59.0));
}

struct SpeedProfile {
  std::vector<double> mean;        ///< [m/s] per bin; 0 for a bin without free grains
  std::vector<std::size_t> count;  ///< free grains per bin
};

SpeedProfile speed_profile(const Scenario& scenario, const state::ParticleState& grains);

/// The profile's rows of speed_profile.csv (RunLogs::profile_header), at simulated time `time`
/// [s], `run_time` [s] into the run, at spin `spin` (Omega) of critical spin `critical`.
std::string speed_profile_rows(const SpeedProfile& profile, std::uint64_t step, double time,
                               double run_time, double spin, double critical);

}  // namespace regolith::lune
