#include "contact/normal_damping.hpp"

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"

namespace regolith::contact {

double restitution_of_alpha(double alpha, bool no_attraction) {
  // State (x, v) in units of the Hertz overlap and impact speed; time step small against the
  // contact time (~3.2) so RK4's error is far below the 1e-6 the calibration needs.
  constexpr double dt = 2e-4;
  auto accel = [&](double x, double v) {
    if (x <= 0.0) return 0.0;
    const double f = x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v;
    return -(no_attraction ? std::max(0.0, f) : f);
  };
  double x = 0.0;
  double v = 1.0;
  for (int step = 0; step < 10000000; ++step) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = accel(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = accel(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = accel(x + dt * k3x, v + dt * k3v);
    x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    // Past x = 0 the grains fly free, so the speed at the crossing is the rebound speed (the
    // force within the last step is at most alpha dt^(1/4) ~ 0.1 alpha: error ~1e-5).
    if (x <= 0.0) return -v;
  }
  return 0.0;  // never separated: fully inelastic at this alpha
}

double restitution_damping_alpha(double restitution, bool no_attraction) {
  require_closed_interval("restitution", restitution, 1e-6, 1.0);
  if (restitution == 1.0) return 0.0;
  double lo = 0.0;  // e(lo) > target
  double hi = 1.0;
  while (restitution_of_alpha(hi, no_attraction) > restitution) hi *= 2.0;
  for (int i = 0; i < 60 && hi - lo > 1e-10; ++i) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of_alpha(mid, no_attraction) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace regolith::contact
