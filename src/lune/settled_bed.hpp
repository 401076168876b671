#pragma once

#include "lune/lune_config.hpp"
#include "sim/simulation.hpp"

// A bed settled by an earlier `regolith settle` (run.settled): read from its settled.ckpt and
// checked to be of the same body, lune and grain count as the config that would run on it.

namespace regolith::lune {

/// The settled bed `config.run.settled` names (relative to the config's folder); InputError if
/// it is unreadable, not a settled bed, or settled for another body, lune or grain count.
sim::Snapshot load_settled_bed(const LuneConfig& config);

}  // namespace regolith::lune
