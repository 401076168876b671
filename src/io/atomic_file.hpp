#pragma once

#include <filesystem>
#include <string_view>

namespace regolith::io {

/// Writes `content` to a temporary file beside `path` (".NAME.tmp-PID"), flushes it to the disk,
/// renames it over `path` and flushes the folder, so a reader never sees partial output and an
/// earlier good file survives any failure, a crash or a power cut included. Refuses to replace
/// anything but a regular file (a folder, a device, a FIFO, a socket). Throws std::runtime_error
/// naming the path and the system's reason ("No space left on device") when the write fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Throws InputError naming `option` unless `path` can take a file written by
/// write_file_atomically: it must not exist or be a regular file, and its folder must exist.
void check_output_file(const std::filesystem::path& path, std::string_view option);

/// Flushes a folder's entries to the disk (after a rename or a new file in it).
void sync_directory(const std::filesystem::path& dir);

/// Removes the temporary files a killed write_file_atomically left in `dir` (not recursive);
/// returns how many.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

/// For tests of crash safety: when the environment variable REGOLITH_FAULT_BEFORE_RENAME holds a
/// text that the target's file name contains, the process kills itself (SIGKILL) after writing
/// the temporary file and before the rename: what a crash at the worst moment leaves. "TEXT@K"
/// waits for the K-th such write.
void fault_point_before_rename(const std::filesystem::path& target);

}  // namespace regolith::io
