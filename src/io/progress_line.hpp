#pragma once

#include <string>

// The progress of a long run on stderr, as every driver prints it: on a terminal one line
// rewritten in place every couple of seconds; into a file or a pipe (a batch job's log) a line
// of its own every half minute, so a log stays readable. Messages (warnings, stage changes) get a
// line of their own either way.

namespace regolith::io {

class ProgressLine {
 public:
  /// `interval` [s of wall clock] between progress lines; 0: 2 s on a terminal, 30 s otherwise.
  explicit ProgressLine(bool quiet, double interval = 0.0);
  /// Whether a progress line is due at `wall` [s since the run started].
  bool due(double wall) const { return !quiet_ && wall - last_ >= interval_; }
  /// Shows `text` as the progress line at `wall`.
  void line(double wall, const std::string& text);
  /// A line of its own (after the progress line, which it ends); nothing when quiet.
  void message(const std::string& text);
  /// The same, quiet or not (a warning).
  void notice(const std::string& text);
  /// Ends a progress line left open on a terminal.
  void finish();

 private:
  bool quiet_;
  bool terminal_;
  double interval_;
  double last_ = 0.0;
  bool pending_newline_ = false;
};

/// [s of wall clock] to take `steps_left` at `steps_per_s`; 0 when the rate is not yet known.
double eta_seconds(double steps_left, double steps_per_s);

}  // namespace regolith::io
