#include "io/output_folder.hpp"

#include <algorithm>
#include <system_error>
#include <vector>

#include <sys/stat.h>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/input_file.hpp"

namespace regolith::io {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Files every output folder may hold besides its outputs: the manifest, the lock and the
// temporaries of an interrupted atomic write.
bool bookkeeping(const std::string& name) {
  return name == manifest_file_name || name == lock_file_name ||
         (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos);
}

bool is_ancestor_or_same(const fs::path& folder, const fs::path& of) {
  auto f = folder.begin();
  auto o = of.begin();
  for (; f != folder.end(); ++f, ++o) {
    if (f->empty()) continue;  // a trailing separator
    if (o == of.end() || *f != *o) return false;
  }
  return true;
}

std::string kind_of(const json& manifest) {
  return manifest.is_object() && manifest.contains("kind") && manifest["kind"].is_string()
             ? manifest["kind"].get<std::string>()
             : std::string();
}

}  // namespace

bool matches_recorded_name(std::string_view pattern, std::string_view name) {
  if (pattern.empty()) return name.empty();
  if (pattern.front() == '*') {
    for (std::size_t k = 0; k <= name.size(); ++k) {
      if (matches_recorded_name(pattern.substr(1), name.substr(k))) return true;
      if (k < name.size() && name[k] == '/') break;
    }
    return false;
  }
  return !name.empty() && pattern.front() == name.front() &&
         matches_recorded_name(pattern.substr(1), name.substr(1));
}

json read_manifest(const fs::path& folder) {
  const fs::path file = folder / manifest_file_name;
  std::error_code error;
  if (!fs::exists(fs::symlink_status(file, error))) return nullptr;
  const std::string text = read_input_file(file, "output manifest", 1 << 24);
  try {
    json manifest = json::parse(text);
    if (!manifest.is_object() || kind_of(manifest).empty()) throw std::runtime_error("no kind");
    return manifest;
  } catch (const std::exception& e) {
    throw InputError(fmt::format(
        "{}: not a readable regolith output manifest ({}); the folder is left as it is",
        file.string(), e.what()));
  }
}

fs::path OutputFolder::check_new(const fs::path& given, std::string_view kind, bool overwrite,
                                 std::string_view option, bool continuable) {
  if (given.empty()) throw InputError(fmt::format("{}: an empty path names no folder", option));
  const fs::path absolute = fs::absolute(given).lexically_normal();
  fs::path path = absolute;
  if (path.has_relative_path() && path.filename().empty()) path = path.parent_path();
  const fs::path here = fs::current_path();
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(path, error);
  if (path == path.root_path() || is_ancestor_or_same(error ? path : resolved, here)) {
    throw InputError(fmt::format(
        "{} {}: that is {}; name a folder of its own for the output", option, given.string(),
        path == path.root_path() ? "the root folder" : "the current folder or one of its parents"));
  }
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return path;  // a new folder
  if (!S_ISDIR(info.st_mode)) {
    throw InputError(fmt::format("{} {}: exists and is not a folder (a {}); it is left alone",
                                 option, given.string(), file_type_name(info.st_mode)));
  }
  const json manifest = read_manifest(path);
  std::vector<std::string> foreign;
  for (const auto& entry : fs::directory_iterator(path)) {
    const std::string name = entry.path().filename().string();
    if (!bookkeeping(name)) foreign.push_back(name);
  }
  if (manifest.is_null()) {
    if (foreign.empty()) return path;
    std::sort(foreign.begin(), foreign.end());
    throw InputError(fmt::format(
        "{} {}: the folder is not empty and is not a regolith output (it holds {}{}); choose "
        "a new or empty folder: regolith never writes among files it did not write",
        option, given.string(), foreign.front(),
        foreign.size() > 1 ? fmt::format(" and {} more", foreign.size() - 1) : ""));
  }
  if (kind_of(manifest) != kind) {
    throw InputError(fmt::format("{} {}: holds a regolith {} output, not a {} output; choose "
                                 "another folder",
                                 option, given.string(), kind_of(manifest), kind));
  }
  if (!overwrite && !continuable && !foreign.empty()) {
    throw InputError(fmt::format(
        "{} {}: already holds a {} output{}; add --overwrite to replace it (only the files it "
        "wrote) or choose another folder",
        option, given.string(), kind,
        manifest.value("complete", false) ? "" : " (unfinished: --resume continues it)"));
  }
  return path;
}

OutputFolder OutputFolder::claim(const fs::path& given, std::string_view kind, bool overwrite,
                                 std::string_view option, bool continuable) {
  const fs::path path = check_new(given, kind, overwrite, option, continuable);
  std::error_code error;
  fs::create_directories(path, error);
  if (error) {
    throw InputError(
        fmt::format("{} {}: cannot create the folder: {}", option, given.string(), error.message()));
  }
  FolderLock lock(path);
  json manifest = read_manifest(path);  // again, now that nobody else can write it
  const bool fresh = manifest.is_null();
  if (fresh) {
    manifest = {{"kind", std::string(kind)},
                {"complete", false},
                {"files", json::array({manifest_file_name, lock_file_name})}};
  }
  OutputFolder folder(path, std::move(lock), std::move(manifest));
  if (fresh) folder.save();
  return folder;
}

OutputFolder OutputFolder::reopen(const fs::path& given, std::string_view kind,
                                  std::string_view option) {
  const fs::path path = fs::absolute(given).lexically_normal();
  FolderLock lock(path);
  json manifest = read_manifest(path);
  if (manifest.is_null() || kind_of(manifest) != kind) {
    throw InputError(fmt::format("{} {}: not a regolith {} output (no {} of that kind)", option,
                                 given.string(), kind, manifest_file_name));
  }
  return OutputFolder(path, std::move(lock), std::move(manifest));
}

void OutputFolder::save() const {
  write_file_atomically(path_ / manifest_file_name, manifest_.dump(2) + "\n");
}

void OutputFolder::record(const std::string& name) {
  json& files = manifest_["files"];
  if (!files.is_array()) files = json::array();
  if (std::find(files.begin(), files.end(), name) != files.end()) return;
  files.push_back(name);
  save();
}

namespace {

std::vector<std::string> recorded_patterns(const json& manifest) {
  std::vector<std::string> patterns;
  for (const auto& f : manifest.value("files", json::array())) {
    if (f.is_string()) patterns.push_back(f.get<std::string>());
  }
  return patterns;
}

}  // namespace

bool OutputFolder::records(const std::string& name) const {
  const auto patterns = recorded_patterns(manifest_);
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return matches_recorded_name(p, name); });
}

std::size_t OutputFolder::remove_recorded_files() {
  const std::vector<std::string> patterns = recorded_patterns(manifest_);
  std::size_t removed = 0;
  std::vector<fs::path> folders;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(path_, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const std::string name = it->path().lexically_relative(path_).generic_string();
    if (name == manifest_file_name || name == lock_file_name) continue;
    const bool listed = std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
      return matches_recorded_name(p, name);
    });
    if (!listed) continue;
    if (it->is_symlink() || !it->is_regular_file()) continue;
    std::error_code ignored;
    if (fs::remove(it->path(), ignored)) ++removed;
  }
  for (const auto& p : patterns) {
    const auto slash = p.find('/');
    if (slash == std::string::npos) continue;
    const fs::path sub = path_ / p.substr(0, slash);
    std::error_code ignored;
    if (fs::is_directory(fs::symlink_status(sub, ignored)) && fs::is_empty(sub, ignored)) {
      fs::remove(sub, ignored);
    }
  }
  manifest_["files"] = json::array({manifest_file_name, lock_file_name});
  manifest_["complete"] = false;
  save();
  return removed;
}

void OutputFolder::complete() {
  manifest_["complete"] = true;
  save();
}

}  // namespace regolith::io
