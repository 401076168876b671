#pragma once

#include <cstdint>
#include <vector>

#include "state/particle_state.hpp"

// An order of the grains in which grains close in space are close in memory: the owned grains
// sorted along a Morton (Z-order) curve through cubic cells of side `cell`, ties (grains of one
// cell) by id. A contiguous run of this order is a compact patch of the bed, so a block of rows
// finds its neighbours in cache, and a thread's contiguous share of the grains touches few of
// another thread's. The order depends only on the positions and ids, never on the order before.

namespace regolith::sim {

/// The Morton key of integer cell coordinates (each below 2^21): their bits interleaved.
std::uint64_t morton_key(std::uint32_t cx, std::uint32_t cy, std::uint32_t cz);

/// order[k]: the index of the owned grain that goes to place k. `cell` [m] > 0.
std::vector<std::uint32_t> morton_order(const state::ParticleState& state, double cell);

}  // namespace regolith::sim
