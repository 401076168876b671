#include "lune/lune_folder.hpp"

#include <system_error>

#include <nlohmann/json.hpp>

#include "io/output_folder.hpp"

namespace regolith::lune {

namespace fs = std::filesystem;

bool has_checkpoint(const fs::path& out) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(out / "checkpoints", error)) {
    if (entry.path().extension() == ".ckpt") return true;
  }
  return false;
}

// The names a lune run writes (the manifest's list): an --overwrite removes these and nothing else.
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

bool restartable_output(const fs::path& out) {
  std::error_code error;
  if (!fs::is_directory(out, error)) return false;
  const nlohmann::json manifest = io::read_manifest(out);
  return manifest.is_object() && manifest.value("kind", "") == "lune" &&
         !manifest.value("complete", false) && !has_checkpoint(out);
}

void check_new_output(const fs::path& out, bool overwrite) {
  io::OutputFolder::check_new(out, "lune", overwrite || restartable_output(out));
}

}  // namespace regolith::lune
