#include "io/progress_line.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace regolith::io {

ProgressLine::ProgressLine(bool quiet, double interval)
    : quiet_(quiet), terminal_(::isatty(::fileno(stderr)) != 0) {
  interval_ = interval > 0.0 ? interval : (terminal_ ? 2.0 : 30.0);
}

void ProgressLine::line(double wall, const std::string& text) {
  last_ = wall;
  if (quiet_) return;
  if (terminal_) {
    fmt::print(stderr, "\r{:<110}", text);
    pending_newline_ = true;
  } else {
    fmt::print(stderr, "{}\n", text);
  }
  std::fflush(stderr);
}

void ProgressLine::message(const std::string& text) {
  if (!quiet_) notice(text);
}

void ProgressLine::notice(const std::string& text) {
  finish();
  fmt::print(stderr, "{}\n", text);
}

void ProgressLine::finish() {
  if (pending_newline_) fmt::print(stderr, "\n");
  pending_newline_ = false;
}

double eta_seconds(double steps_left, double steps_per_s) {
  return steps_per_s > 0.0 ? steps_left / steps_per_s : 0.0;
}

}  // namespace regolith::io
