#include "lune/speed_profile.hpp"

#include <fmt/format.h>

#include "core/angles.hpp"

namespace regolith::lune {

SpeedProfile speed_profile(const Scenario& scenario, const state::ParticleState& g) {
  std::vector<double> sum(latitude_bins, 0.0);
  SpeedProfile p{std::vector<double>(latitude_bins, 0.0),
                 std::vector<std::size_t>(latitude_bins, 0)};
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (g.fixed[i]) continue;
    const std::size_t b = latitude_bin(radians_to_degrees(scenario.latitude(g.position[i])));
    sum[b] += scenario.horizontal_speed(g.position[i], g.velocity[i]);
    ++p.count[b];
  }
  for (std::size_t b = 0; b < latitude_bins; ++b) {
    if (p.count[b]) p.mean[b] = sum[b] / static_cast<double>(p.count[b]);
  }
  return p;
}

std::string speed_profile_rows(const SpeedProfile& p, std::uint64_t step, double time,
                               double run_time, double spin, double critical) {
  std::string rows;
  for (std::size_t b = 0; b < latitude_bins; ++b) {
    rows += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.6g},{:.0f},{:.0f},{},{:.9g}\n", step, time,
                        run_time, spin, spin / critical, -90.0 + 3.0 * static_cast<double>(b),
                        -87.0 + 3.0 * static_cast<double>(b), p.count[b], p.mean[b]);
  }
  return rows;
}

}  // namespace regolith::lune
