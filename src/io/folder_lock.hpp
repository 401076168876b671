#pragma once

#include <filesystem>

// One writer per output folder: an exclusive flock on FOLDER/.regolith.lock, held for the whole
// run and released by the kernel when the process ends, however it ends (no stale locks).

namespace regolith::io {

inline constexpr const char* lock_file_name = ".regolith.lock";

class FolderLock {
 public:
  FolderLock() = default;
  /// Takes the lock of `folder` (which must exist); InputError naming the holder's pid when
  /// another process holds it.
  explicit FolderLock(const std::filesystem::path& folder);
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace regolith::io
