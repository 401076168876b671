#include "lune/bed_measures.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/constants.hpp"

namespace regolith::lune {

BedMeasures measure_bed(const Scenario& s, const state::ParticleState& g, double diameter_max) {
  BedMeasures m;
  const double bin = 6.0 * pi / 180.0;
  const std::size_t bins = 30;  // 6 deg each, pole to pole
  std::vector<double> top(bins, 0.0);
  std::vector<std::size_t> in_bin(bins, 0);
  for (std::size_t i = 0; i < g.owned; ++i) {
    const Vec3& x = g.position[i];
    const double h = s.height(x), clearance = s.side_clearance(x);
    const auto b = static_cast<std::size_t>(
        std::clamp((s.latitude(x) + 0.5 * pi) / bin, 0.0, static_cast<double>(bins) - 1.0));
    top[b] = std::max(top[b], h + g.radius[i]);
    ++in_bin[b];
    if (!g.fixed[i]) {  // the floor layer keeps the overlap it was fixed with
      m.max_wall_overlap = std::max({m.max_wall_overlap, g.radius[i] - clearance, g.radius[i] - h});
    }
    if (clearance < 0.0 || h < 0.0) ++m.outside;
  }
  std::vector<double> central;
  for (std::size_t b = 0; b < bins; ++b) {
    const double centre = -0.5 * pi + (static_cast<double>(b) + 0.5) * bin;
    if (in_bin[b] > 0 && std::abs(centre) < 60.0 * pi / 180.0) central.push_back(top[b]);
  }
  if (central.empty()) return m;
  std::sort(central.begin(), central.end());
  m.thickness = central[central.size() / 2];
  m.surface_range = central.back() - central.front();
  // The interior, one largest diameter away from the floor and the top (whose wall layers are
  // looser): the part of each sphere between the two levels (exact for planes; a centre count
  // would follow the layering of the grains).
  const double z_lo = diameter_max, z_hi = m.thickness - diameter_max;
  const double lat_max = 60.0 * pi / 180.0;
  if (z_hi > z_lo) {
    double solid = 0.0;
    for (std::size_t i = 0; i < g.owned; ++i) {
      const Vec3& x = g.position[i];
      if (std::abs(s.latitude(x)) >= lat_max) continue;
      const double r = g.radius[i], h = s.height(x);
      const double a = std::max(z_lo, h - r) - h, b = std::min(z_hi, h + r) - h;
      if (b > a) solid += pi * (r * r * (b - a) - (b * b * b - a * a * a) / 3.0);
    }
    m.packing = solid / s.band_volume(z_lo, z_hi, lat_max);
  }
  return m;
}

}  // namespace regolith::lune
