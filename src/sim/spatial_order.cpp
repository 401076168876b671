#include "sim/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace regolith::sim {

namespace {

// Spreads the low 21 bits of v so that two zero bits follow each one.
std::uint64_t spread(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x001f00000000ffffULL;
  v = (v | v << 16) & 0x001f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::uint64_t morton_key(std::uint32_t cx, std::uint32_t cy, std::uint32_t cz) {
  return spread(cx) | spread(cy) << 1 | spread(cz) << 2;
}

std::vector<std::uint32_t> morton_order(const state::ParticleState& state, double cell) {
  if (!(cell > 0.0)) throw std::invalid_argument("morton_order: the cell must be positive");
  const std::size_t n = state.owned;
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = state.position[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
  }
  constexpr double top = static_cast<double>((1u << 21) - 1);
  auto coordinate = [&](double x, double from) {
    return static_cast<std::uint32_t>(std::clamp(std::floor((x - from) / cell), 0.0, top));
  };
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = state.position[i];
    key[i] = morton_key(coordinate(x.x, lo.x), coordinate(x.y, lo.y), coordinate(x.z, lo.z));
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : state.id[a] < state.id[b];
  });
  return order;
}

}  // namespace regolith::sim
