#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "sim/simulation.hpp"

// Checkpoints: a Simulation's Snapshot, and named text attachments, in a binary file
// ("REGOCKPT", format version, payload size, FNV-1a 64 checksum, payload), written atomically. Doubles are stored as this machine
// holds them (IEEE 754, little endian on every supported platform), so a restored run continues
// bit for bit. A truncated, corrupted or foreign file is refused with a message naming it.

namespace regolith::io {

/// Named texts stored with a snapshot: what a protocol driver needs to continue (its stage, its
/// logs), numbers written with 17 significant digits so they read back exactly.
using Attachments = std::map<std::string, std::string>;

struct Checkpoint {
  sim::Snapshot snapshot;
  Attachments attachments;
};

void write_checkpoint(const std::filesystem::path& path, const sim::Snapshot& snapshot,
                      const Attachments& attachments = {});

/// Throws InputError naming the file and what is wrong with it.
Checkpoint read_checkpoint_file(const std::filesystem::path& path);

/// The snapshot alone.
sim::Snapshot read_checkpoint(const std::filesystem::path& path);

}  // namespace regolith::io
