#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "neighbor/neighbor_list.hpp"
#include "sim/particle_state.hpp"

// A contact's history follows its two grains by id through a list rebuild: whatever the grains'
// new indices, whichever of the two now lists the pair, and whether they now touch directly or
// through a periodic image. Each pair is given a history made from its ids, odd under exchange
// where the springs are (a history is stored as seen from the grain whose row lists it), so
// after the rebuild every entry must hold exactly that function of its own ids.

namespace regolith::testing {
namespace {

constexpr double radius = 0.01;  // [m]
constexpr double pitch = 0.019;  // [m] centre spacing along x: neighbours overlap
constexpr int grains = 12;
constexpr double length = grains * pitch;  // [m] the periodic box along x
constexpr double skin = 0.002;             // [m]

contact::ContactHistory history_of(std::uint64_t a, std::uint64_t b) {
  const double odd = static_cast<double>(a) - static_cast<double>(b);
  const double even = static_cast<double>(a) + static_cast<double>(b);
  return {odd * Vec3{1.0, 0.5, 0.25}, odd * Vec3{0.1, 0.2, 0.3}, even, even * even};
}

// Grains `order` (positions k * pitch along x, grain k with id ids[k]) with the two periodic
// images that touch across x = 0 and x = length; `wrap_last` moves the last grain across the
// face first, so its pairs change from direct to image and back.
sim::ParticleState row_of_grains(const std::vector<std::uint32_t>& order,
                                 const std::vector<std::uint64_t>& ids, bool wrap_last) {
  sim::ParticleState s;
  std::vector<std::size_t> index_of(grains);
  for (std::size_t n = 0; n < order.size(); ++n) {
    const int k = static_cast<int>(order[n]);
    double x = k * pitch;
    if (wrap_last && k == grains - 1) x -= length;
    s.add_grain(ids[k], {x, 0.0, 0.0}, {}, {}, radius, 2000.0, false);
    index_of[k] = n;
  }
  // The images within reach of the other end: of the first and last grains along x.
  const int first = wrap_last ? grains - 1 : 0;
  const int last = wrap_last ? grains - 2 : grains - 1;
  s.add_ghost(index_of[first], {length, 0.0, 0.0});
  s.add_ghost(index_of[last], {-length, 0.0, 0.0});
  return s;
}

void give_histories(neighbor::NeighborList& list, const sim::ParticleState& s) {
  for (std::size_t i = 0; i < list.grains(); ++i)
    for (std::size_t e = list.begin(i); e < list.end(i); ++e)
      list.history(e) = history_of(s.id[i], s.id[list.neighbor(e)]);
}

// Every entry holds its pair's history as seen from its row's grain; returns the entries.
std::size_t expect_histories(const neighbor::NeighborList& list, const sim::ParticleState& s) {
  std::size_t entries = 0;
  for (std::size_t i = 0; i < list.grains(); ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e, ++entries) {
      const std::uint64_t a = s.id[i];
      const std::uint64_t b = s.id[list.neighbor(e)];
      EXPECT_EQ(list.history(e), history_of(a, b)) << "pair of ids " << a << " and " << b;
    }
  }
  return entries;
}

void check_carry_over(const std::vector<std::uint64_t>& ids) {
  std::vector<std::uint32_t> in_order(grains);
  for (int k = 0; k < grains; ++k) in_order[k] = static_cast<std::uint32_t>(k);
  const auto before = row_of_grains(in_order, ids, false);
  neighbor::NeighborList list(skin);
  list.update(before, true);
  ASSERT_EQ(list.entries(), static_cast<std::size_t>(grains));  // a closed ring of pairs
  give_histories(list, before);

  // New indices (odd grains first, backwards), the last grain across the face.
  std::vector<std::uint32_t> shuffled;
  for (int k = grains - 1; k >= 0; k -= 2) shuffled.push_back(static_cast<std::uint32_t>(k));
  for (int k = 0; k < grains; k += 2) shuffled.push_back(static_cast<std::uint32_t>(k));
  const auto after = row_of_grains(shuffled, ids, true);
  list.update(after, true);
  EXPECT_EQ(expect_histories(list, after), static_cast<std::size_t>(grains));
}

TEST(NeighborList, HistoriesFollowTheirGrainsWithIdsNumberedFromZero) {
  std::vector<std::uint64_t> ids(grains);
  for (int k = 0; k < grains; ++k) ids[k] = static_cast<std::uint64_t>((k * 5) % grains);
  check_carry_over(ids);
}

TEST(NeighborList, HistoriesFollowTheirGrainsWithSparseIds) {
  std::vector<std::uint64_t> ids(grains);
  for (int k = 0; k < grains; ++k) ids[k] = 1000003ULL * static_cast<std::uint64_t>(grains - k);
  check_carry_over(ids);
}

TEST(NeighborList, AContactThatEndsLosesItsHistory) {
  std::vector<std::uint32_t> in_order(grains);
  std::vector<std::uint64_t> ids(grains);
  for (int k = 0; k < grains; ++k) {
    in_order[k] = static_cast<std::uint32_t>(k);
    ids[k] = static_cast<std::uint64_t>(k);
  }
  auto s = row_of_grains(in_order, ids, false);
  neighbor::NeighborList list(skin);
  list.update(s, true);
  give_histories(list, s);
  s.position[5].y += 0.1;  // grain 5 leaves the row: its two pairs are off the list
  list.update(s, true);
  EXPECT_EQ(list.entries(), static_cast<std::size_t>(grains - 2));
  EXPECT_EQ(expect_histories(list, s), static_cast<std::size_t>(grains - 2));
  s.position[5].y -= 0.1;  // back: its pairs return with nothing remembered
  list.update(s, true);
  for (std::size_t i = 0; i < list.grains(); ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const bool with_5 = i == 5 || list.neighbor(e) == 5;
      EXPECT_EQ(list.history(e) == contact::ContactHistory{}, with_5) << "entry " << e;
    }
  }
}

}  // namespace
}  // namespace regolith::testing
