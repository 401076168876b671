#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/folder_lock.hpp"

// An output folder is one run's own. A command writes only into a folder it created, an empty
// one, or one whose manifest (regolith-output.json) says it holds an output of the same kind;
// it replaces an earlier output only when asked (--overwrite), and then only the files that
// output's manifest lists. A lock keeps a second writer out for as long as the run lasts.

namespace regolith::io {

inline constexpr const char* manifest_file_name = "regolith-output.json";

class OutputFolder {
 public:
  /// Checks `path` for a new output of `kind` (e.g. "run", "lune", "calibration", "reproduce")
  /// before any work: InputError (naming `option` and the path) for "", "/", ".", the current
  /// folder or one of its parents, anything that is not a folder (a file, a device, a FIFO), a
  /// folder holding files that are not a regolith output, an output of another kind, or this
  /// kind's earlier output unless `overwrite`. Returns the absolute path (a trailing slash
  /// dropped).
  /// An output of this kind that holds nothing but its bookkeeping (a run killed before it wrote
  /// anything) counts as empty. With `continuable`, this kind's earlier output is accepted
  /// without `overwrite` (a command whose second call continues the first, such as reproduce).
  static std::filesystem::path check_new(const std::filesystem::path& path, std::string_view kind,
                                         bool overwrite, std::string_view option = "--out",
                                         bool continuable = false);

  /// check_new, then creates the folder, takes its lock and, for a folder that had no manifest,
  /// writes one ({"kind", "complete": false, "files": []}). An earlier output stays until the
  /// caller removes it (remove_recorded_files) or replaces it.
  static OutputFolder claim(const std::filesystem::path& path, std::string_view kind,
                            bool overwrite, std::string_view option = "--out",
                            bool continuable = false);

  /// An existing output of `kind` to continue (a resume): takes its lock; InputError when the
  /// folder has no manifest of that kind.
  static OutputFolder reopen(const std::filesystem::path& path, std::string_view kind,
                             std::string_view option = "--resume");

  const std::filesystem::path& path() const { return path_; }
  nlohmann::json& manifest() { return manifest_; }
  const nlohmann::json& manifest() const { return manifest_; }
  /// Writes the manifest (atomically).
  void save() const;
  /// Adds a file name (relative, '*' matches within one path part) to the manifest's list of
  /// what this output writes; saves when the list grows.
  void record(const std::string& name);
  /// Whether the manifest's list covers `name` (a relative path).
  bool records(const std::string& name) const;
  /// Deletes the regular files that match the manifest's list, then the sub-folders the list
  /// names once they are empty; returns how many files went. Nothing else is touched.
  std::size_t remove_recorded_files();
  /// Marks the output complete: written last, after every other output.
  void complete();

 private:
  OutputFolder(std::filesystem::path path, FolderLock lock, nlohmann::json manifest)
      : path_(std::move(path)), lock_(std::move(lock)), manifest_(std::move(manifest)) {}

  std::filesystem::path path_;
  FolderLock lock_;
  nlohmann::json manifest_;
};

/// Whether `name` (a relative path) matches `pattern`, where '*' stands for any run of
/// characters other than '/'.
bool matches_recorded_name(std::string_view pattern, std::string_view name);

/// The manifest of `folder`, or null when it has none (InputError when it is unreadable).
nlohmann::json read_manifest(const std::filesystem::path& folder);

}  // namespace regolith::io
