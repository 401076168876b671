#include "lune/lune_folder.hpp"

#include <algorithm>
#include <system_error>

#include <nlohmann/json.hpp>

#include "io/output_folder.hpp"
#include "lune/scenario.hpp"

namespace regolith::lune {

namespace fs = std::filesystem;

namespace {

// The checkpoints the driver writes (the manifest's "checkpoints/checkpoint_*.ckpt"): any other
// file in the folder is a user's, never read nor removed.
bool is_checkpoint(const fs::directory_entry& entry) {
  return io::matches_recorded_name("checkpoint_*.ckpt", entry.path().filename().string());
}

}  // namespace

bool has_checkpoint(const fs::path& out) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(out / "checkpoints", error)) {
    if (is_checkpoint(entry)) return true;
  }
  return false;
}

std::vector<fs::path> checkpoints_newest_first(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (is_checkpoint(entry)) found.push_back(entry.path());
  }
  std::sort(found.rbegin(), found.rend());
  return found;
}

void keep_newest_checkpoints(const fs::path& dir, std::size_t keep) {
  const std::vector<fs::path> all = checkpoints_newest_first(dir);
  for (std::size_t k = keep; k < all.size(); ++k) fs::remove(all[k]);
}

// The names a run of the driver writes (the manifest's list): an --overwrite removes these and
// nothing else.
const std::vector<std::string>& lune_output_names() {
  static const std::vector<std::string> names{"config.resolved.toml",
                                              "energy.csv",
                                              "events.jsonl",
                                              "lost_grains.csv",
                                              "lofted_grains.csv",
                                              "landed_grains.csv",
                                              "speed_profile.csv",
                                              "grains.pvd",
                                              "stages.csv",
                                              "summary.json",
                                              "settled.ckpt",
                                              "*_grains.csv",
                                              "snapshots.csv",
                                              "run.json",
                                              "snapshots/grains_*.vtp",
                                              "checkpoints/checkpoint_*.ckpt"};
  return names;
}

bool restartable_output(const fs::path& out, std::string_view kind) {
  std::error_code error;
  if (!fs::is_directory(out, error)) return false;
  const nlohmann::json manifest = io::read_manifest(out);
  return manifest.is_object() && manifest.value("kind", "") == kind &&
         !manifest.value("complete", false) && !has_checkpoint(out);
}

void check_new_output(const fs::path& out, bool overwrite, std::string_view kind) {
  io::OutputFolder::check_new(out, kind, overwrite || restartable_output(out, kind));
}

std::string run_kind(const fs::path& out) {
  try {
    const nlohmann::json manifest = io::read_manifest(out);
    const std::string kind = manifest.is_object() ? manifest.value("kind", "") : "";
    const auto& names = scenario_names();
    if (std::find(names.begin(), names.end(), kind) != names.end()) return kind;
  } catch (const std::exception&) {
    // Unreadable: the reopening names the fault.
  }
  return "lune";
}

}  // namespace regolith::lune
