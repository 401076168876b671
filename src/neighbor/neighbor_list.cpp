#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include <omp.h>

#include "core/heap_bytes.hpp"

namespace regolith::neighbor {

namespace {

// Sizes a buffer that a build overwrites. Too small, it is freed and allocated anew with a
// sixteenth to spare: a plain resize would copy the stale contents and double the capacity.
// The list and histories take turns with the last build's: as a list that gains a few entries
// outgrows each in turn, both would double (1.33 KB per grain instead of 0.93 on the
// benchmark's bed after four builds).
template <class T>
void refill(std::vector<T>& buffer, std::size_t size) {
  if (size > buffer.capacity()) {
    std::vector<T>().swap(buffer);
    buffer.reserve(size + size / 16);
  }
  buffer.resize(size);
}

// A grain that no force moves (fixed: zero inverse mass). Two of them exert no force on each
// other, so the list leaves their pair out.
bool immovable(const state::ParticleState& state, std::size_t i) {
  return state.inverse_mass[i] == 0.0;
}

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

constexpr std::uint32_t no_row = std::numeric_limits<std::uint32_t>::max();

bool is_zero(const contact::ContactHistory& h) {
  return h.tangential == Vec3{} && h.rolling == Vec3{} && h.normal_damping_power == 0.0 &&
         h.tangential_damping_power == 0.0;
}

// Histories are stored as seen from the grain listed first (i). Keyed by ordered ids they must
// be flipped when the order of the pair changes: both springs are odd under exchange, the
// powers (and JKR's contact radius, kept beside them) even.
contact::ContactHistory oriented(const contact::ContactHistory& h, bool flip) {
  if (!flip) return h;
  return {-h.tangential, -h.rolling, h.normal_damping_power, h.tangential_damping_power};
}

}  // namespace

NeighborList::NeighborList(double skin) : skin_(skin) {
  if (!(skin > 0.0)) throw std::invalid_argument("neighbour skin must be positive");
}

bool NeighborList::needs_rebuild(const state::ParticleState& state) const {
  if (!built_for(state)) return true;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (moved_too_far(i, state.position[i])) return true;
  }
  return false;
}

std::size_t NeighborList::heap_bytes() const {
  std::size_t found = regolith::heap_bytes(found_, first_row_);
  for (const auto& rows : found_) found += regolith::heap_bytes(rows);
  return found + regolith::heap_bytes(offsets_, neighbors_, rows_, histories_, history_flags_,
                                      last_.offsets, last_.neighbors, last_.histories,
                                      contact_radii_, last_.contact_radii, positions_at_build_,
                                      ids_at_build_, last_row_, cell_of_, cell_start_, sorted_,
                                      candidates_);
}

bool NeighborList::update(const state::ParticleState& state, bool force_rebuild) {
  if (!force_rebuild && builds_ > 0 && !needs_rebuild(state)) return false;
  rebuild(state);
  return true;
}

std::vector<NeighborList::StoredHistory> NeighborList::stored_histories(
    const state::ParticleState& state) const {
  const std::vector<std::uint64_t>& ids = state.id;
  std::vector<StoredHistory> out;
  for (std::size_t i = 0; i < grains(); ++i) {
    for (std::size_t e = begin(i); e < end(i); ++e) {
      const double radius = keeps_contact_radii_ ? contact_radii_[e] : 0.0;
      if (is_zero(histories_[e]) && radius == 0.0) continue;
      const auto id_i = ids[i];
      const auto id_j = ids[neighbors_[e]];
      const bool flip = id_i > id_j;
      out.push_back(
          {std::min(id_i, id_j), std::max(id_i, id_j), oriented(histories_[e], flip), radius});
    }
  }
  return out;
}

void NeighborList::restore_histories(const state::ParticleState& state,
                                     const std::vector<StoredHistory>& stored) {
  // (Grains fixed since the histories were stored, as the lune's floor is after settling, no
  // longer act on each other.)
  std::unordered_set<std::uint64_t> fixed;
  for (std::size_t i = 0; i < state.owned; ++i)
    if (immovable(state, i)) fixed.insert(state.id[i]);
  std::unordered_map<PairKey, const StoredHistory*, PairKeyHash> wanted;
  for (const auto& s : stored) {
    if (fixed.count(s.id_a) && fixed.count(s.id_b)) continue;
    if (s.contact_radius != 0.0 && !keeps_contact_radii_)
      throw std::invalid_argument("contact histories hold JKR contact radii; the law has none");
    wanted[{s.id_a, s.id_b}] = &s;
  }
  histories_.assign(histories_.size(), contact::ContactHistory{});  // only the stored ones count
  history_flags_.assign(histories_.size(), 1);
  if (keeps_contact_radii_) contact_radii_.assign(histories_.size(), 0.0);
  std::size_t placed = 0;
  for (std::size_t i = 0; i < grains(); ++i) {
    for (std::size_t e = begin(i); e < end(i); ++e) {
      const auto id_i = state.id[i];
      const auto id_j = state.id[neighbors_[e]];
      const auto it = wanted.find({std::min(id_i, id_j), std::max(id_i, id_j)});
      if (it == wanted.end()) continue;
      histories_[e] = oriented(it->second->history, id_i > id_j);
      if (keeps_contact_radii_) contact_radii_[e] = it->second->contact_radius;
      ++placed;
    }
  }
  if (placed != wanted.size()) {
    throw std::invalid_argument("contact histories refer to grain pairs that are not neighbours");
  }
}

// A pair's history follows its grains by id, as it was at the last build, so a re-ordered or
// resized state keeps every contact's memory. The last list held the pair in the row of one
// of its two grains (as seen from that grain): a new entry looks for its partner's id in its
// own grain's last row, then for its own id in the partner's (the ghost's owner's) last row.
// Rows are short (a few entries), so this costs a few loads per entry where a table keyed by
// id pairs cost an insertion per contact and a lookup per entry (most of a rebuild's time).
void NeighborList::find_last_rows(const state::ParticleState& state) {
  last_row_.clear();
  if (last_.offsets.size() < 2) return;  // the first build, or no grain at the last one
  const std::size_t owned = state.owned;
  const std::size_t last_owned = last_.offsets.size() - 1;
  last_row_.assign(owned, no_row);
  if (owned == last_owned &&
      std::equal(state.id.begin(), state.id.begin() + static_cast<std::ptrdiff_t>(owned),
                 ids_at_build_.begin())) {
    for (std::size_t i = 0; i < owned; ++i) last_row_[i] = static_cast<std::uint32_t>(i);
  } else if (const std::uint64_t top =
                 *std::max_element(ids_at_build_.begin(), ids_at_build_.begin() + last_owned);
             top < 4 * static_cast<std::uint64_t>(last_owned) + 1024) {
    // Ids numbered from zero, as scenes number them: a table by id.
    std::vector<std::uint32_t> row_of_id(top + 1, no_row);
    for (std::size_t r = 0; r < last_owned; ++r)
      row_of_id[ids_at_build_[r]] = static_cast<std::uint32_t>(r);
    for (std::size_t i = 0; i < owned; ++i)
      if (state.id[i] <= top) last_row_[i] = row_of_id[state.id[i]];
  } else {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> by_id(last_owned);
    for (std::size_t r = 0; r < last_owned; ++r)
      by_id[r] = {ids_at_build_[r], static_cast<std::uint32_t>(r)};
    std::sort(by_id.begin(), by_id.end());
    for (std::size_t i = 0; i < owned; ++i) {
      const auto it = std::lower_bound(by_id.begin(), by_id.end(),
                                       std::pair<std::uint64_t, std::uint32_t>{state.id[i], 0});
      if (it != by_id.end() && it->first == state.id[i]) last_row_[i] = it->second;
    }
  }
}

void NeighborList::carry_histories(const state::ParticleState& state, std::size_t begin,
                                   std::size_t end) {
  if (last_row_.empty()) return;
  const std::size_t owned = state.owned;
  // The history the last list held for the pair (row's grain, grain with id `partner`).
  auto held = [&](std::uint32_t row, std::uint64_t partner) -> const contact::ContactHistory* {
    if (row == no_row) return nullptr;
    for (std::size_t e = last_.offsets[row]; e < last_.offsets[row + 1]; ++e) {
      if (ids_at_build_[last_.neighbors[e]] == partner) return &last_.histories[e];
    }
    return nullptr;
  };
  for (std::size_t i = begin; i < end; ++i) {
    for (std::size_t e = offsets_[i]; e < offsets_[i + 1]; ++e) {
      const std::uint32_t j = neighbors_[e];
      const std::size_t owner_j = j < owned ? j : state.ghost_owner[j - owned];
      const contact::ContactHistory* from = held(last_row_[i], state.id[j]);
      if (from != nullptr) {
        histories_[e] = *from;
      } else if ((from = held(last_row_[owner_j], state.id[i])) != nullptr) {
        histories_[e] = oriented(*from, true);
      }
      if (from != nullptr && keeps_contact_radii_)
        contact_radii_[e] =
            last_.contact_radii[static_cast<std::size_t>(from - last_.histories.data())];
    }
  }
}

// Linked cells, no smaller than the largest interaction range, and the grains sorted by cell
// (a counting sort, so the order within a cell is the grains' order).
void NeighborList::bin_grains(const state::ParticleState& state) {
  const std::size_t n = state.size();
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
  // No more cells than ~8 per grain, so a sparse or widely spread scene does not allocate a
  // huge grid.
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
  cells_ = d;
  const std::size_t cells = d[0] * d[1] * d[2];
  auto coord = [&](double x, double origin, std::size_t dim) {
    return std::min(static_cast<std::size_t>((x - origin) / cell), dim - 1);
  };
  refill(cell_of_, n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = state.position[i];
    const std::size_t c =
        (coord(x.z, lo.z, d[2]) * d[1] + coord(x.y, lo.y, d[1])) * d[0] + coord(x.x, lo.x, d[0]);
    cell_of_[i] = static_cast<std::uint32_t>(c);
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  refill(sorted_, n);
  refill(candidates_, n);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = fill[cell_of_[i]]++;
    sorted_[k] = static_cast<std::uint32_t>(i);
    const Vec3& x = state.position[i];
    candidates_[k] = {x.x, x.y, x.z, state.radius[i] + skin_};
  }
}

// Rows [begin, end): each row's entries appended to `found` in increasing order, and the row's
// count written to offsets_[i + 1].
void NeighborList::search_rows(const state::ParticleState& state, std::size_t begin,
                               std::size_t end, std::vector<std::uint32_t>& found) {
  const std::size_t owned = state.owned;
  const auto& d = cells_;
  std::size_t size = 0;  // of found's entries so far; found itself may be longer
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3& xi = state.position[i];
    const double r_i = state.radius[i];
    const std::uint64_t id_i = state.id[i];
    const bool fixed_i = immovable(state, i);
    const std::size_t c = cell_of_[i];
    const std::size_t cx = c % d[0], cy = (c / d[0]) % d[1], cz = c / (d[0] * d[1]);
    const std::size_t first = size;
    const std::size_t x_lo = cx > 0 ? cx - 1 : 0;
    const std::size_t x_hi = std::min(cx + 1, d[0] - 1);
    for (std::size_t z = cz > 0 ? cz - 1 : 0; z <= std::min(cz + 1, d[2] - 1); ++z) {
      for (std::size_t y = cy > 0 ? cy - 1 : 0; y <= std::min(cy + 1, d[1] - 1); ++y) {
        // Cells along x are consecutive: their grains are one run of the sorted grains.
        const std::size_t row = (z * d[1] + y) * d[0];
        const std::uint32_t s0 = cell_start_[row + x_lo];
        const std::uint32_t s1 = cell_start_[row + x_hi + 1];
        if (size + (s1 - s0) > found.size()) found.resize(2 * (size + (s1 - s0)));
        std::uint32_t* out = found.data();
        for (std::uint32_t k = s0; k < s1; ++k) {
          const std::uint32_t j = sorted_[k];
          const Candidate& cand = candidates_[k];
          const double dx = cand.x - xi.x, dy = cand.y - xi.y, dz = cand.z - xi.z;
          const double range = r_i + cand.reach;
          // Each pair once: owned pairs by index; a grain and a ghost (a copy of a grain owned
          // elsewhere, with that grain's id) only from the side of the smaller id, since the
          // partner sees a ghost of this grain too. A grain's own image is skipped.
          const bool ahead = j < owned ? j > i : state.id[j] > id_i;
          // Two fixed grains exert no force on each other: their pair is left out of the list
          // (a tenth of the entries on a lune, whose floor is a layer of fixed grains).
          const bool movable = !(fixed_i & immovable(state, j));
          // Every candidate is written and only a kept one counted: no branch on a test that
          // half the candidates (the half list's) pass at random.
          out[size] = j;
          size += static_cast<std::size_t>(ahead & movable &
                                           (dx * dx + dy * dy + dz * dz < range * range));
        }
      }
    }
    // Sorted entries make the force loop's memory access, and its result, independent of the
    // cell traversal order.
    std::sort(found.begin() + static_cast<std::ptrdiff_t>(first),
              found.begin() + static_cast<std::ptrdiff_t>(size));
    offsets_[i + 1] = size - first;
  }
  found.resize(size);
}

void NeighborList::rebuild(const state::ParticleState& state) {
  const std::size_t n = state.size();
  const std::size_t owned = state.owned;
  // The team's shares: equal, contiguous runs of rows, one per thread.
  const int thread = omp_get_thread_num();
#pragma omp single
  {
    if (n > std::numeric_limits<std::uint32_t>::max()) {
      throw std::length_error("neighbour list: more than 2^32 grains on one process");
    }
    // The last build's list, kept until its histories are carried over (below); the new list
    // reuses the buffers of the build before. Freed and allocated afresh at every build, the
    // histories' pages were faulted in again each time: a third of a rebuild on this VM.
    std::swap(last_.offsets, offsets_);
    std::swap(last_.neighbors, neighbors_);
    std::swap(last_.histories, histories_);
    std::swap(last_.contact_radii, contact_radii_);
    offsets_.assign(owned + 1, 0);
    if (n > 0) bin_grains(state);  // (no grains: no cells, and no rows to search)
    find_last_rows(state);
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    found_.resize(threads);
    first_row_.resize(threads + 1);
    for (std::size_t t = 0; t <= threads; ++t) first_row_[t] = t * owned / threads;
  }
  const std::size_t begin = first_row_[thread];
  const std::size_t end = first_row_[thread + 1];
  search_rows(state, begin, end, found_[thread]);
#pragma omp barrier
#pragma omp single
  {
    for (std::size_t i = 0; i < owned; ++i) offsets_[i + 1] += offsets_[i];
    refill(neighbors_, offsets_[owned]);
    refill(histories_, offsets_[owned]);  // (cleared by rows below: each thread its own)
    refill(history_flags_, offsets_[owned]);
    if (keeps_contact_radii_) refill(contact_radii_, offsets_[owned]);
    refill(rows_, offsets_[owned]);
  }
  std::copy(found_[thread].begin(), found_[thread].end(),
            neighbors_.begin() + static_cast<std::ptrdiff_t>(offsets_[begin]));
  std::fill(histories_.begin() + static_cast<std::ptrdiff_t>(offsets_[begin]),
            histories_.begin() + static_cast<std::ptrdiff_t>(offsets_[end]),
            contact::ContactHistory{});
  std::fill(history_flags_.begin() + static_cast<std::ptrdiff_t>(offsets_[begin]),
            history_flags_.begin() + static_cast<std::ptrdiff_t>(offsets_[end]), 1);
  if (keeps_contact_radii_)
    std::fill(contact_radii_.begin() + static_cast<std::ptrdiff_t>(offsets_[begin]),
              contact_radii_.begin() + static_cast<std::ptrdiff_t>(offsets_[end]), 0.0);
  for (std::size_t i = begin; i < end; ++i)
    std::fill(rows_.begin() + static_cast<std::ptrdiff_t>(offsets_[i]),
              rows_.begin() + static_cast<std::ptrdiff_t>(offsets_[i + 1]),
              static_cast<std::uint32_t>(i));
  carry_histories(state, begin, end);
#pragma omp barrier  // (every thread's carry-over reads ids_at_build_ until here)
#pragma omp single
  {
    positions_at_build_ = state.position;
    ids_at_build_ = state.id;
    owned_at_build_ = owned;
    size_at_build_ = n;
    ++builds_;
  }
}

}  // namespace regolith::neighbor
