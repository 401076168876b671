#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "lune/bed_measures.hpp"
#include "state/particle_state.hpp"

// Pieces of what a run writes once, whole (summary.json, stages.csv), and the row a lost grain
// appends to lost_grains.csv.

namespace regolith::lune {

/// A bed's measures as summary.json gives them (with their units in the names).
nlohmann::json bed_json(const BedMeasures& measures);

/// stages.csv from the finished stages' records (DriverState::stages_done).
std::string stages_csv(const nlohmann::json& stages_done);

/// The row of lost_grains.csv (lost_header) for grain `i` of `gone`, lost at `step`, `time` [s]
/// from `latitude_deg`.
std::string lost_grain_row(std::uint64_t step, double time, const state::ParticleState& gone,
                           std::size_t i, double latitude_deg);

}  // namespace regolith::lune
