#pragma once

#include <filesystem>
#include <string>
#include <vector>

// A lune run's output folder: the names it writes (an --overwrite removes those and nothing
// else), whether it holds a checkpoint, and the checks before a new run claims it.

namespace regolith::lune {

/// The names (and patterns) a lune run writes, as its manifest lists them.
const std::vector<std::string>& lune_output_names();

/// Whether `out/checkpoints` holds a checkpoint.
bool has_checkpoint(const std::filesystem::path& out);

/// Whether `out` holds a lune output that stopped before its first checkpoint (nothing to keep:
/// a new run may start there without overwrite).
bool restartable_output(const std::filesystem::path& out);

/// Checks `out` for a new lune run before any work (io::OutputFolder::check_new's rules).
void check_new_output(const std::filesystem::path& out, bool overwrite);

}  // namespace regolith::lune
