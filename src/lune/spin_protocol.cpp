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

double beyond_levels_max(const SpinProtocol& p) {
  return p.beyond_step > 0.0 ? std::max(0.0, std::round((p.beyond_end - p.end) / p.beyond_step))
                             : 0.0;
}

// When the fine phase starts: the last coarse level held for one whole interval.
double beyond_start(const SpinProtocol& p) {
  return (std::max(0.0, std::round((p.end - p.start) / p.step)) + 1.0) * p.interval;
}

// Fine levels reached, the last one possibly partial: raise j (from 0) starts at
// beyond_start + j beyond_interval, over the ramp.
double beyond_levels(const SpinProtocol& p, double t) {
  const double u = t - beyond_start(p);
  if (p.beyond_step <= 0.0 || u <= 0.0) return 0.0;
  const double j = std::floor(u / p.beyond_interval);
  const double into = u - j * p.beyond_interval;
  return std::min(j + std::min(1.0, into / p.ramp), beyond_levels_max(p));
}

}  // namespace

double SpinProtocol::spin(double t, double frozen_at) const {
  if (frozen_at >= 0.0) t = std::min(t, frozen_at);
  if (!spin_up) return hold;
  return critical *
         (start + step * raised_levels(*this, t) + beyond_step * beyond_levels(*this, t));
}

double SpinProtocol::spin_rate(double t, double frozen_at) const {
  if (!spin_up || (frozen_at >= 0.0 && t >= frozen_at)) return 0.0;
  const double max_levels = std::max(0.0, std::round((end - start) / step));
  const double k = std::floor(t / interval);
  const double into = t - k * interval;
  if (k >= 1.0 && into < ramp && k <= max_levels) return critical * step / ramp;
  const double u = t - beyond_start(*this);
  if (beyond_step > 0.0 && u >= 0.0) {
    const double j = std::floor(u / beyond_interval);
    if (u - j * beyond_interval < ramp && j < beyond_levels_max(*this)) {
      return critical * beyond_step / ramp;
    }
  }
  return 0.0;
}

bool SpinProtocol::raising(double t) const {
  if (!spin_up) return false;
  const double max_levels = std::max(0.0, std::round((end - start) / step));
  return raised_levels(*this, t) < max_levels || beyond_levels(*this, t) < beyond_levels_max(*this);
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
  if (beyond_step > 0.0) {
    require_open_interval("run.spin_up_ramp", ramp, 0.0, beyond_interval,
                          "s (below run.spin_up_beyond_interval)");
    if (!(beyond_end > end)) {
      throw InputError(fmt::format("run.spin_up_beyond_end = {} must be above run.spin_up_end = {}",
                                   format_number(beyond_end), format_number(end)));
    }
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
