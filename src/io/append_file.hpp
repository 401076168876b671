#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

// A log that grows by appends (energy.csv, contacts.csv): every write is checked, and a failed
// one (a full disk, a file-size limit) throws with the path and the system's reason instead of
// leaving a row cut in half unnoticed.

namespace regolith::io {

class AppendFile {
 public:
  /// Opens `path` for appending; `truncate_to` >= 0 first cuts it to that many bytes (a resume
  /// drops what was written after its checkpoint), < 0 starts it empty.
  AppendFile(const std::filesystem::path& path, std::int64_t truncate_to = -1);
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  ~AppendFile();

  void append(std::string_view text);
  /// Flushes the appended rows to the disk (before a checkpoint that records the size).
  void sync();
  /// Bytes in the file.
  std::uint64_t size() const { return size_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace regolith::io
