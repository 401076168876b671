#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

// Inputs (configs, scenes, grain tables, catalogs, checkpoints) are read only from regular files:
// a FIFO would block the reader forever and a device such as /dev/zero would feed it without end.

namespace regolith::io {

/// What a file of this st_mode is, for messages: "file", "folder", "symbolic link", "device",
/// "FIFO", "socket" or "special file".
const char* file_type_name(unsigned mode);

/// Throws InputError ("WHAT PATH: ...") unless `path` (after symbolic links) is a regular file.
void require_regular_file(const std::filesystem::path& path, std::string_view what);

/// The whole content of a regular file of at most `limit` bytes; InputError otherwise.
std::string read_input_file(const std::filesystem::path& path, std::string_view what,
                            std::size_t limit = std::size_t{1} << 32);

}  // namespace regolith::io
