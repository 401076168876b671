#include "lune/spin_protocol.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::lune {

namespace {

// Levels above the start reached by the raises, the last one possibly partial (a ramp).
double raised_levels(const SpinProtocol& p, double t) {
  if (t <= 0.0) return 0.0;
  const double max_levels = std::max(0.0, std::round((p.end - p.start) / p.step));
  const double k = std::floor(t / p.interval);  // completed intervals
  const double into = t - k * p.interval;
  // Raise k happens at the start of interval k (k >= 1), over the ramp.
  double levels = std::max(0.0, k - 1.0) + (k >= 1.0 ? std::min(1.0, into / p.ramp) : 0.0);
  return std::min(levels, max_levels);
}

}  // namespace

double SpinProtocol::spin(double t, double frozen_at) const {
  if (frozen_at >= 0.0) t = std::min(t, frozen_at);
  if (!spin_up) return hold;
  return critical * (start + step * raised_levels(*this, t));
}

double SpinProtocol::spin_rate(double t, double frozen_at) const {
  if (!spin_up || (frozen_at >= 0.0 && t >= frozen_at)) return 0.0;
  const double max_levels = std::max(0.0, std::round((end - start) / step));
  const double k = std::floor(t / interval);
  const double into = t - k * interval;
  if (k < 1.0 || into >= ramp || k > max_levels) return 0.0;
  return critical * step / ramp;
}

bool SpinProtocol::raising(double t) const {
  if (!spin_up) return false;
  const double max_levels = std::max(0.0, std::round((end - start) / step));
  return raised_levels(*this, t) < max_levels;
}

void SpinProtocol::validate() const {
  require_non_negative("run.spin", hold);
  require_positive("critical spin", critical);
  if (!spin_up) return;
  require_non_negative("run.spin_up_start", start);
  require_positive("run.spin_up_step", step);
  require_positive("run.spin_up_interval", interval, "s");
  require_open_interval("run.spin_up_ramp", ramp, 0.0, interval, "s (below the interval)");
  if (end < start) {
    throw InputError(fmt::format("run.spin_up_end = {} is below run.spin_up_start = {}",
                                 format_number(end), format_number(start)));
  }
}

LiveSpin::LiveSpin(SpinProtocol protocol, double spin_unit, double run_start, double frozen_at)
    : state_(std::make_shared<State>(State{protocol, spin_unit, run_start, frozen_at})) {}

scenario::SpinSchedule LiveSpin::schedule() const {
  auto s = state_;
  return {[s](double t) { return s->spin_unit * s->protocol.spin(t - s->run_start, s->frozen_at); },
          [s](double t) {
            return s->spin_unit * s->protocol.spin_rate(t - s->run_start, s->frozen_at);
          }};
}

}  // namespace regolith::lune
