#pragma once

#include <filesystem>

#include "sim/simulation.hpp"

// Checkpoints: a Simulation's Snapshot in a binary file ("REGOCKPT", format version, payload
// size, FNV-1a 64 checksum, payload), written atomically. Doubles are stored as this machine
// holds them (IEEE 754, little endian on every supported platform), so a restored run continues
// bit for bit. A truncated, corrupted or foreign file is refused with a message naming it.

namespace regolith::io {

void write_checkpoint(const std::filesystem::path& path, const sim::Snapshot& snapshot);

/// Throws InputError naming the file and what is wrong with it.
sim::Snapshot read_checkpoint(const std::filesystem::path& path);

}  // namespace regolith::io
