#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

// The output folder of a run of the driver (lune_run.hpp), whatever its scenario: the names it
// writes (an --overwrite removes those and nothing else), whether it holds a checkpoint, and the
// checks before a new run claims it. The folder's kind (its manifest's) is the scenario's name.

namespace regolith::lune {

/// The names (and patterns) a run of the driver writes (any scenario), as its manifest lists them.
const std::vector<std::string>& lune_output_names();

/// Whether `out/checkpoints` holds a checkpoint of the driver's.
bool has_checkpoint(const std::filesystem::path& out);

/// The driver's checkpoints (checkpoint_<step>.ckpt) in the folder `dir`, newest first (their
/// names count the steps); none when it does not exist. Other files there are left alone.
std::vector<std::filesystem::path> checkpoints_newest_first(const std::filesystem::path& dir);

/// Removes all but the newest `keep` checkpoints in `dir` (called once a new one is written).
void keep_newest_checkpoints(const std::filesystem::path& dir, std::size_t keep);

/// Whether `out` holds an output of `kind` that stopped before its first checkpoint (nothing to
/// keep: a new run may start there without overwrite).
bool restartable_output(const std::filesystem::path& out, std::string_view kind);

/// Checks `out` for a new run of scenario `kind` before any work (io::OutputFolder::check_new's
/// rules).
void check_new_output(const std::filesystem::path& out, bool overwrite, std::string_view kind);

/// The kind of run `out` holds: its manifest's when that names a scenario, "lune" otherwise
/// (whose reopening then says what is wrong).
std::string run_kind(const std::filesystem::path& out);

}  // namespace regolith::lune
