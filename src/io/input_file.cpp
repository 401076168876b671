#include "io/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <sys/stat.h>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::io {

const char* file_type_name(unsigned mode) {
  return S_ISREG(mode)                    ? "file"
         : S_ISDIR(mode)                  ? "folder"
         : S_ISLNK(mode)                  ? "symbolic link"
         : S_ISCHR(mode) || S_ISBLK(mode) ? "device"
         : S_ISFIFO(mode)                 ? "FIFO"
         : S_ISSOCK(mode)                 ? "socket"
                                          : "special file";
}

void require_regular_file(const std::filesystem::path& path, std::string_view what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    throw InputError(fmt::format("{} {}: {}", what, path.string(), std::strerror(errno)));
  }
  if (!S_ISREG(info.st_mode)) {
    throw InputError(fmt::format("{} {}: not a regular file (a {})", what, path.string(),
                                 file_type_name(info.st_mode)));
  }
}

std::string read_input_file(const std::filesystem::path& path, std::string_view what,
                            std::size_t limit) {
  require_regular_file(path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{} {}: cannot open the file", what, path.string()));
  std::string bytes;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    bytes.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > limit) {
      throw InputError(
          fmt::format("{} {}: larger than {} bytes, not such an input", what, path.string(), limit));
    }
  }
  if (in.bad()) throw InputError(fmt::format("{} {}: read error", what, path.string()));
  return bytes;
}

}  // namespace regolith::io
