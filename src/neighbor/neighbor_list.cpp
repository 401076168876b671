#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "core/heap_bytes.hpp"

namespace regolith::neighbor {

namespace {

struct PairKey {
  std::uint64_t a;
  std::uint64_t b;
  bool operator==(const PairKey& o) const { return a == o.a && b == o.b; }
};

struct PairKeyHash {
  std::size_t operator()(const PairKey& k) const {
    return std::hash<std::uint64_t>()(k.a * 0x9E3779B97F4A7C15ULL ^ (k.b + 0x632BE59BD9B4E019ULL));
  }
};

bool is_zero(const contact::ContactHistory& h) {
  return h.tangential == Vec3{} && h.rolling == Vec3{} && h.normal_damping_power == 0.0 &&
         h.tangential_damping_power == 0.0;
}

// Histories are stored as seen from the grain listed first (i). Keyed by ordered ids they must
// be flipped when the order of the pair changes: both springs are odd under exchange, the
// powers even.
contact::ContactHistory oriented(const contact::ContactHistory& h, bool flip) {
  if (!flip) return h;
  return {-h.tangential, -h.rolling, h.normal_damping_power, h.tangential_damping_power};
}

}  // namespace

NeighborList::NeighborList(double skin) : skin_(skin) {
  if (!(skin > 0.0)) throw std::invalid_argument("neighbour skin must be positive");
}

bool NeighborList::needs_rebuild(const sim::ParticleState& state) const {
  if (!built_for(state)) return true;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (moved_too_far(i, state.position[i])) return true;
  }
  return false;
}

std::size_t NeighborList::heap_bytes() const {
  return regolith::heap_bytes(offsets_, neighbors_, histories_, positions_at_build_, ids_at_build_,
                              cell_of_, cell_start_, sorted_);
}

bool NeighborList::update(const sim::ParticleState& state, bool force_rebuild) {
  if (!force_rebuild && builds_ > 0 && !needs_rebuild(state)) return false;
  rebuild(state);
  return true;
}

std::vector<NeighborList::StoredHistory> NeighborList::stored_histories(
    const sim::ParticleState& state) const {
  return stored_histories_by_id(state.id);
}

std::vector<NeighborList::StoredHistory> NeighborList::stored_histories_by_id(
    const std::vector<std::uint64_t>& ids) const {
  std::vector<StoredHistory> out;
  for (std::size_t i = 0; i < grains(); ++i) {
    for (std::size_t e = begin(i); e < end(i); ++e) {
      if (is_zero(histories_[e])) continue;
      const auto id_i = ids[i];
      const auto id_j = ids[neighbors_[e]];
      const bool flip = id_i > id_j;
      out.push_back({std::min(id_i, id_j), std::max(id_i, id_j), oriented(histories_[e], flip)});
    }
  }
  return out;
}

void NeighborList::restore_histories(const sim::ParticleState& state,
                                     const std::vector<StoredHistory>& stored) {
  std::unordered_map<PairKey, contact::ContactHistory, PairKeyHash> wanted;
  for (const auto& s : stored) wanted[{s.id_a, s.id_b}] = s.history;
  histories_.assign(histories_.size(), contact::ContactHistory{});  // only the stored ones count
  std::size_t placed = 0;
  for (std::size_t i = 0; i < grains(); ++i) {
    for (std::size_t e = begin(i); e < end(i); ++e) {
      const auto id_i = state.id[i];
      const auto id_j = state.id[neighbors_[e]];
      const auto it = wanted.find({std::min(id_i, id_j), std::max(id_i, id_j)});
      if (it == wanted.end()) continue;
      histories_[e] = oriented(it->second, id_i > id_j);
      ++placed;
    }
  }
  if (placed != wanted.size()) {
    throw std::invalid_argument("contact histories refer to grain pairs that are not neighbours");
  }
}

void NeighborList::rebuild(const sim::ParticleState& state) {
  const std::size_t n = state.size();
  const std::size_t owned = state.owned;
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("neighbour list: more than 2^32 grains on one process");
  }

  // Carry the histories of pairs in contact over by their grain ids, as they were at the last
  // build, so a reordered or resized state keeps every contact's memory.
  std::unordered_map<PairKey, contact::ContactHistory, PairKeyHash> carried;
  for (const auto& s : stored_histories_by_id(ids_at_build_)) carried[{s.id_a, s.id_b}] = s.history;

  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  Vec3 hi = -lo;
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = state.position[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    r_max = std::max(r_max, state.radius[i]);
  }
  offsets_.assign(owned + 1, 0);
  neighbors_.clear();
  histories_.clear();
  if (n > 0) {
    // Cells no smaller than the largest interaction range, and no more cells than ~8 per grain
    // so a sparse or widely spread scene does not allocate a huge grid.
    double cell = 2.0 * r_max + skin_;
    auto dims = [&](double c) {
      return std::array<std::size_t, 3>{static_cast<std::size_t>((hi.x - lo.x) / c) + 1,
                                        static_cast<std::size_t>((hi.y - lo.y) / c) + 1,
                                        static_cast<std::size_t>((hi.z - lo.z) / c) + 1};
    };
    auto d = dims(cell);
    while (static_cast<double>(d[0]) * d[1] * d[2] > 8.0 * static_cast<double>(n) + 27.0) {
      cell *= 1.26;
      d = dims(cell);
    }
    const std::size_t cells = d[0] * d[1] * d[2];
    auto coord = [&](double x, double origin, std::size_t dim) {
      return std::min(static_cast<std::size_t>((x - origin) / cell), dim - 1);
    };
    cell_of_.resize(n);
    cell_start_.assign(cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& x = state.position[i];
      const std::size_t c =
          (coord(x.z, lo.z, d[2]) * d[1] + coord(x.y, lo.y, d[1])) * d[0] + coord(x.x, lo.x, d[0]);
      cell_of_[i] = static_cast<std::uint32_t>(c);
      ++cell_start_[c + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
    sorted_.resize(n);
    {
      std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        sorted_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }

    for (std::size_t i = 0; i < owned; ++i) {
      const Vec3& xi = state.position[i];
      const std::size_t c = cell_of_[i];
      const std::size_t cx = c % d[0], cy = (c / d[0]) % d[1], cz = c / (d[0] * d[1]);
      const std::size_t first = neighbors_.size();
      for (std::size_t z = cz > 0 ? cz - 1 : 0; z <= std::min(cz + 1, d[2] - 1); ++z) {
        for (std::size_t y = cy > 0 ? cy - 1 : 0; y <= std::min(cy + 1, d[1] - 1); ++y) {
          for (std::size_t x = cx > 0 ? cx - 1 : 0; x <= std::min(cx + 1, d[0] - 1); ++x) {
            const std::size_t cc = (z * d[1] + y) * d[0] + x;
            for (std::uint32_t s = cell_start_[cc]; s < cell_start_[cc + 1]; ++s) {
              const std::uint32_t j = sorted_[s];
              // Each pair once: owned pairs by index; a grain and a ghost (a copy of a grain
              // owned elsewhere, with that grain's id) only from the side of the smaller id,
              // since the partner sees a ghost of this grain too. A grain's own image is skipped.
              if (j < owned ? j <= i : state.id[j] <= state.id[i]) continue;
              const double range = state.radius[i] + state.radius[j] + skin_;
              if (norm2(state.position[j] - xi) < range * range) neighbors_.push_back(j);
            }
          }
        }
      }
      // Sorted entries make the force loop's memory access, and its result, independent of the
      // cell traversal order.
      std::sort(neighbors_.begin() + static_cast<std::ptrdiff_t>(first), neighbors_.end());
      offsets_[i + 1] = neighbors_.size();
    }
    histories_.assign(neighbors_.size(), contact::ContactHistory{});
    if (!carried.empty()) {
      for (std::size_t i = 0; i < owned; ++i) {
        for (std::size_t e = offsets_[i]; e < offsets_[i + 1]; ++e) {
          const auto id_i = state.id[i];
          const auto id_j = state.id[neighbors_[e]];
          const bool flip = id_i > id_j;
          const auto it = carried.find({std::min(id_i, id_j), std::max(id_i, id_j)});
          if (it != carried.end()) histories_[e] = oriented(it->second, flip);
        }
      }
    }
  }
  positions_at_build_ = state.position;
  ids_at_build_ = state.id;
  owned_at_build_ = owned;
  size_at_build_ = n;
  ++builds_;
}

}  // namespace regolith::neighbor
