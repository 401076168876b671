#include "io/atomic_file.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "io/input_file.hpp"

namespace regolith::io {

namespace fs = std::filesystem;

namespace {

std::string temporary_prefix(const fs::path& path) {
  return fmt::format(".{}.tmp-", path.filename().string());
}

[[noreturn]] void fail(const fs::path& path, int error) {
  throw std::runtime_error(fmt::format("cannot write {}: {}", path.string(), std::strerror(error)));
}

}  // namespace

void fault_point_before_rename(const fs::path& target) {
  const char* hook = std::getenv("REGOLITH_FAULT_BEFORE_RENAME");
  if (!hook || !*hook) return;
  // "TEXT" kills at the first matching write, "TEXT@K" at the K-th.
  std::string needle = hook;
  long at = 1;
  if (const auto mark = needle.rfind('@'); mark != std::string::npos) {
    at = std::strtol(needle.c_str() + mark + 1, nullptr, 10);
    needle.resize(mark);
  }
  static long seen = 0;
  if (target.filename().string().find(needle) != std::string::npos && ++seen >= at) {
    std::raise(SIGKILL);
  }
}

void check_output_file(const fs::path& path, std::string_view option) {
  if (path.empty()) throw InputError(fmt::format("{}: an empty path names no file", option));
  struct stat existing {};
  if (::lstat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
    throw InputError(fmt::format(
        "{} {}: exists and is not a regular file (a {}); regolith replaces only regular files",
        option, path.string(), file_type_name(existing.st_mode)));
  }
  const fs::path folder = fs::absolute(path).parent_path();
  struct stat dir {};
  if (::stat(folder.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode)) {
    throw InputError(fmt::format("{} {}: the folder {} does not exist", option, path.string(),
                                 folder.string()));
  }
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // nothing to flush through (the rename itself has succeeded)
  ::fsync(fd);
  ::close(fd);
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  struct stat existing {};
  if (::lstat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
    throw std::runtime_error(fmt::format(
        "cannot write {}: it exists and is not a regular file (a {}); regolith replaces only "
        "regular files",
        path.string(), file_type_name(existing.st_mode)));
  }
  const fs::path temporary =
      path.parent_path() / (temporary_prefix(path) + std::to_string(::getpid()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, errno);
  auto give_up = [&](int error) {
    ::close(fd);
    ::unlink(temporary.c_str());
    fail(path, error);
  };
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      give_up(errno);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) give_up(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, error);
  }
  fault_point_before_rename(path);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, error);
  }
  sync_directory(path.parent_path());
}

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    // Only names of our own pattern, ".NAME.tmp-PID": nothing a user wrote is touched.
    const std::string name = entry.path().filename().string();
    const auto mark = name.rfind(".tmp-");
    if (name.size() < 2 || name[0] != '.' || mark == std::string::npos || mark + 5 == name.size())
      continue;
    if (name.find_first_not_of("0123456789", mark + 5) != std::string::npos) continue;
    if (!entry.is_regular_file(error)) continue;
    std::error_code ignored;
    if (fs::remove(entry.path(), ignored)) ++removed;
  }
  return removed;
}

}  // namespace regolith::io
