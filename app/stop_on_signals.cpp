#include "stop_on_signals.hpp"

namespace regolith::app {

namespace {

std::atomic<bool> flag{false};

extern "C" void request_stop(int) { flag.store(true); }

}  // namespace

std::atomic<bool>& stop_requested() { return flag; }

StopOnSignals::StopOnSignals()
    : previous_int_(std::signal(SIGINT, request_stop)),
      previous_term_(std::signal(SIGTERM, request_stop)) {}

StopOnSignals::~StopOnSignals() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

}  // namespace regolith::app
