#pragma once

#include <atomic>
#include <csignal>

// An interrupted run (Ctrl-C, a batch system's SIGTERM) writes a checkpoint and stops cleanly:
// while a StopOnSignals lives, SIGINT and SIGTERM only set stop_requested(), which the lune driver
// polls between steps.

namespace regolith::app {

/// The flag the handlers set (one per process).
std::atomic<bool>& stop_requested();

class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

}  // namespace regolith::app
