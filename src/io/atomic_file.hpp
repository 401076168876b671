#pragma once

#include <filesystem>
#include <string_view>

namespace regolith::io {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
/// never sees partial output and an earlier good file survives any failure. Throws
/// std::runtime_error naming the path when the write fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace regolith::io
