#include "io/append_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace regolith::io {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, int error) {
  throw std::runtime_error(fmt::format("cannot write {}: {}", path.string(), std::strerror(error)));
}

}  // namespace

AppendFile::AppendFile(const std::filesystem::path& path, std::int64_t truncate_to) : path_(path) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW | (truncate_to < 0 ? O_TRUNC : 0);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0) fail(path, errno);
  struct stat info {};
  if (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(fmt::format("cannot write {}: not a regular file", path.string()));
  }
  if (truncate_to >= 0) {
    if (static_cast<std::int64_t>(info.st_size) < truncate_to) {
      ::close(fd_);
      fd_ = -1;
      throw std::runtime_error(fmt::format(
          "{}: {} bytes, shorter than the {} bytes its checkpoint recorded; the log was cut",
          path.string(), info.st_size, truncate_to));
    }
    if (::ftruncate(fd_, truncate_to) != 0) fail(path, errno);
    size_ = static_cast<std::uint64_t>(truncate_to);
  }
  if (::lseek(fd_, static_cast<off_t>(size_), SEEK_SET) < 0) fail(path, errno);
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      // Drop the partial row so the file still ends at a row boundary.
      [[maybe_unused]] const int ignored = ::ftruncate(fd_, static_cast<off_t>(size_));
      fail(path_, error);
    }
    written += static_cast<std::size_t>(n);
  }
  size_ += text.size();
}

void AppendFile::sync() {
  if (::fsync(fd_) != 0) fail(path_, errno);
}

}  // namespace regolith::io
