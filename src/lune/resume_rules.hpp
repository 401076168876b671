#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"

// What a resume of a run may find changed in its config.resolved.toml since the checkpoint it
// continues from: how long the run goes and how often it writes, never its physics.

namespace regolith::lune {

/// The keys a resume with accept_config_change may find edited.
const std::vector<std::string>& resumable_config_changes();

/// The edits of `resolved_now` (the folder's config.resolved.toml, `config_file`) since the
/// config `checkpoint` carries, as "key before -> after"; InputError naming the checkpoint
/// (`where`), the file and the keys when one of them may not change, or when any changed and
/// `accept` is false.
std::vector<std::string> accepted_config_changes(const io::Checkpoint& checkpoint,
                                                 const std::string& where,
                                                 const std::string& resolved_now,
                                                 const std::filesystem::path& config_file,
                                                 bool accept);

}  // namespace regolith::lune
