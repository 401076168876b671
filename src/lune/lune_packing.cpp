#include "lune/lune_packing.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/constants.hpp"
#include "core/random.hpp"
#include "lune/bed_measures.hpp"
#include "lune/lune_scenario.hpp"

namespace regolith::lune {

Lattice initial_lattice(const LuneConfig& c) {
  const double d_max = c.grains.diameter_max;
  const double a = c.settle.lattice_spacing * d_max;
  const double row = a * std::sqrt(3.0) / 2.0;                         // between rows of a layer
  const double layer = a * std::sqrt(2.0 / 3.0);                       // between layers
  const double half_width = 0.5 * c.body.core_radius * c.width_angle;  // the lune at the equator
  const double half_length = 0.5 * pi * c.body.core_radius;
  const double y_room = std::max(0.0, 2.0 * (half_width - 0.5 * d_max) - row / 3.0);
  const auto rows = static_cast<std::size_t>(std::floor(y_room / row)) + 1;
  const auto columns = static_cast<std::size_t>(std::floor(2.0 * (half_length - a) / a)) + 1;

  const scenario::LuneGeometry lune = c.lune();
  Lattice out;
  RandomStream sizes(c.grains.seed);
  RandomStream thinning(c.grains.seed ^ 0x7a11ce5ULL);
  std::size_t placed = 0;
  for (std::size_t k = 0; placed < c.grains.count; ++k) {
    // HCP: layers alternate between the A and B sites of the triangular net.
    const bool b_layer = k % 2 == 1;
    const double z = 0.5 * a + static_cast<double>(k) * layer;
    std::vector<Vec3> sites;
    for (std::size_t j = 0; j < rows; ++j) {
      const double y = rows == 1
                           ? 0.0
                           : (static_cast<double>(j) - 0.5 * static_cast<double>(rows - 1)) * row +
                                 (b_layer ? row / 6.0 : -row / 6.0);
      for (std::size_t i = 0; i < columns; ++i) {
        const double x = (static_cast<double>(i) - 0.5 * static_cast<double>(columns - 1)) * a +
                         (j % 2 == 1 ? 0.25 * a : -0.25 * a) + (b_layer ? 0.25 * a : -0.25 * a);
        sites.push_back({x, y, z});
      }
    }
    // A partial top layer fills from the equator outward, so the pile stays symmetric.
    std::stable_sort(sites.begin(), sites.end(),
                     [](const Vec3& p, const Vec3& q) { return std::abs(p.x) < std::abs(q.x); });
    for (const Vec3& site : sites) {
      if (placed == c.grains.count) break;
      // A site is kept with probability (lune width / box width) at its latitude, so the grains
      // per unit of lune area come out even once the walls have closed. A lattice filling the
      // whole box (the paper's) is squeezed into heaps toward the poles (its "valley at the
      // centre"), and the jammed bed keeps that shape through every later stage.
      if (thinning.uniform() * 2.0 * half_width > lune.width(site.x, 0.0)) continue;
      const double d = sizes.uniform(c.grains.diameter_min, d_max);
      out.grains.add_grain(placed, site, {}, {}, 0.5 * d, c.body.grain_density, false);
      out.top = std::max(out.top, site.z + 0.5 * d);
      ++placed;
    }
  }
  out.start_half_width = half_width + a;
  return out;
}

std::size_t fix_floor_grains(state::ParticleState& g, double tolerance) {
  std::size_t fixed = 0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (g.position[i].z - g.radius[i] < tolerance) {
      g.set_fixed(i, true);
      g.tag[i] = floor_layer;
      ++fixed;
    }
  }
  return fixed;
}

std::size_t tag_uppermost_layer(state::ParticleState& g) {
  std::vector<std::size_t> by_x(g.owned);
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t p, std::size_t q) { return g.position[p].x < g.position[q].x; });
  double r_max = 0.0;
  for (std::size_t i = 0; i < g.owned; ++i) r_max = std::max(r_max, g.radius[i]);
  std::size_t tagged = 0;
  for (std::size_t n = 0; n < by_x.size(); ++n) {
    const std::size_t i = by_x[n];
    if (g.fixed[i]) continue;
    bool covered = false;
    const double reach = g.radius[i] + r_max;
    for (std::size_t m = n;
         !covered && m-- > 0 && g.position[i].x - g.position[by_x[m]].x < reach;) {
      const std::size_t j = by_x[m];
      const double dx = g.position[j].x - g.position[i].x, dy = g.position[j].y - g.position[i].y;
      const double r = g.radius[i] + g.radius[j];
      covered = !g.fixed[j] && g.position[j].z > g.position[i].z && dx * dx + dy * dy < r * r;
    }
    for (std::size_t m = n + 1;
         !covered && m < by_x.size() && g.position[by_x[m]].x - g.position[i].x < reach; ++m) {
      const std::size_t j = by_x[m];
      const double dx = g.position[j].x - g.position[i].x, dy = g.position[j].y - g.position[i].y;
      const double r = g.radius[i] + g.radius[j];
      covered = !g.fixed[j] && g.position[j].z > g.position[i].z && dx * dx + dy * dy < r * r;
    }
    if (!covered) {
      g.tag[i] = uppermost_layer;
      ++tagged;
    }
  }
  return tagged;
}

BedMeasures measure_bed(const state::ParticleState& g, const LuneConfig& c) {
  return measure_bed(LuneScenario(c), g, c.grains.diameter_max);
}

}  // namespace regolith::lune
