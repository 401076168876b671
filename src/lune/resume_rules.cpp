#include "lune/resume_rules.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "lune/lune_config.hpp"

namespace regolith::lune {

namespace fs = std::filesystem;

const std::vector<std::string>& resumable_config_changes() {
  static const std::vector<std::string> keys{
      "run.duration", "output.snapshot_interval", "output.checkpoint_interval",
      "output.checkpoint_wall_interval", "output.keep_checkpoints"};
  return keys;
}

std::vector<std::string> accepted_config_changes(const io::Checkpoint& checkpoint,
                                                 const std::string& where,
                                                 const std::string& resolved_now,
                                                 const fs::path& config_file, bool accept) {
  const auto at_checkpoint = checkpoint.attachments.find("config");
  if (at_checkpoint == checkpoint.attachments.end()) {
    throw InputError(fmt::format("checkpoint {}: carries no config to compare with", where));
  }
  const auto& allowed = resumable_config_changes();
  std::vector<std::string> refused, accepted;
  for (const auto& change : changed_keys(at_checkpoint->second, resolved_now)) {
    const bool ok = std::find(allowed.begin(), allowed.end(), change.key) != allowed.end();
    (ok ? accepted : refused)
        .push_back(fmt::format("{} {} -> {}", change.key, change.before, change.after));
  }
  if (!refused.empty() || !accept) {
    throw InputError(fmt::format(
        "{}: edited since checkpoint {} ({}); {}", config_file.string(),
        fs::path(where).filename().string(), fmt::join(refused.empty() ? accepted : refused, "; "),
        refused.empty() ? "resume with --accept-config-change to continue with the edit"
                        : fmt::format("only {} may change in a resume; start a new run",
                                      fmt::join(allowed, ", "))));
  }
  return accepted;
}

}  // namespace regolith::lune
