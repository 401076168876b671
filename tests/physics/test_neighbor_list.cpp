#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include <omp.h>

#include "core/random.hpp"
#include "neighbor/neighbor_list.hpp"
#include "state/particle_state.hpp"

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
state::ParticleState row_of_grains(const std::vector<std::uint32_t>& order,
                                   const std::vector<std::uint64_t>& ids, bool wrap_last) {
  state::ParticleState s;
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

void give_histories(neighbor::NeighborList& list, const state::ParticleState& s) {
  for (std::size_t i = 0; i < list.grains(); ++i)
    for (std::size_t e = list.begin(i); e < list.end(i); ++e)
      list.history(e) = history_of(s.id[i], s.id[list.neighbor(e)]);
}

// Every entry holds its pair's history as seen from its row's grain; returns the entries.
std::size_t expect_histories(const neighbor::NeighborList& list, const state::ParticleState& s) {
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

// row_of_grains with grain k at index k and id k.
state::ParticleState numbered_row() {
  std::vector<std::uint32_t> in_order(grains);
  std::vector<std::uint64_t> ids(grains);
  for (int k = 0; k < grains; ++k) {
    in_order[k] = static_cast<std::uint32_t>(k);
    ids[k] = static_cast<std::uint64_t>(k);
  }
  return row_of_grains(in_order, ids, false);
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
  auto s = numbered_row();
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

// A loose cloud of grains of mixed sizes in a box periodic along x, with the images of the
// grains within reach of the two x faces; `shake` moves every grain by up to that much.
state::ParticleState cloud(double shake) {
  constexpr int count = 700;
  constexpr double box = 0.2;  // [m] cube: a loose pack, with some overlaps
  RandomStream random(20261215);
  state::ParticleState s;
  for (int k = 0; k < count; ++k) {
    const Vec3 x{random.uniform(0.0, box), random.uniform(0.0, box), random.uniform(0.0, box)};
    const double r = random.uniform(0.005, 0.015);
    // Sparse ids in an order unrelated to the indices, as a scene read from a file has them.
    s.add_grain(7919ULL * static_cast<std::uint64_t>((k * 37) % count) + 11, x, {}, {}, r, 2000.0,
                false);
  }
  RandomStream moves(7);
  for (int k = 0; k < count; ++k) s.position[k] += shake * moves.direction();
  const std::size_t owned = s.owned;
  for (std::size_t i = 0; i < owned; ++i) {
    if (s.position[i].x < 0.04) s.add_ghost(i, {box, 0.0, 0.0});
    if (s.position[i].x > box - 0.04) s.add_ghost(i, {-box, 0.0, 0.0});
  }
  return s;
}

// The list built at `before`, each entry given its pair's history, then rebuilt at `after` by a
// team of `threads`.
neighbor::NeighborList rebuilt_by_team(const state::ParticleState& before,
                                       const state::ParticleState& after, int threads) {
  neighbor::NeighborList list(skin);
  list.update(before, true);
  give_histories(list, before);
#pragma omp parallel num_threads(threads)
  list.rebuild(after);
  return list;
}

TEST(NeighborList, ATeamBuildsTheListOneThreadBuildsAndFindsEveryPairOnce) {
  const auto before = cloud(0.0);
  const auto after = cloud(0.004);
  const auto alone = rebuilt_by_team(before, after, 1);
  // Against all pairs: every owned pair within r_i + r_j + skin listed once, by the row of the
  // smaller index; a grain and an image from the side of the smaller id; nothing else.
  std::size_t expected = 0;
  for (std::size_t i = 0; i < after.owned; ++i) {
    std::vector<std::uint32_t> row;
    for (std::size_t j = 0; j < after.size(); ++j) {
      const bool ahead = j < after.owned ? j > i : after.id[j] > after.id[i];
      const double range = after.radius[i] + after.radius[j] + skin;
      if (ahead && norm2(after.position[j] - after.position[i]) < range * range)
        row.push_back(static_cast<std::uint32_t>(j));
    }
    ASSERT_EQ(alone.end(i) - alone.begin(i), row.size()) << "row " << i;
    for (std::size_t k = 0; k < row.size(); ++k)
      EXPECT_EQ(alone.neighbor(alone.begin(i) + k), row[k]) << "row " << i;
    expected += row.size();
  }
  ASSERT_GT(expected, after.owned);  // a cloud with pairs to find
  EXPECT_EQ(alone.entries(), expected);
  // A pair listed at `before` (directly or through an image) carries its history as seen from
  // its new row's grain; a pair new to the list starts from nothing.
  std::set<std::pair<std::uint64_t, std::uint64_t>> listed_before;
  for (std::size_t i = 0; i < before.owned; ++i) {
    for (std::size_t j = 0; j < before.size(); ++j) {
      const double range = before.radius[i] + before.radius[j] + skin;
      if (before.id[i] != before.id[j] &&
          norm2(before.position[j] - before.position[i]) < range * range)
        listed_before.insert(std::minmax(before.id[i], before.id[j]));
    }
  }
  std::size_t carried = 0, fresh = 0, images = 0;
  for (std::size_t i = 0; i < alone.grains(); ++i) {
    for (std::size_t e = alone.begin(i); e < alone.end(i); ++e) {
      const std::uint64_t a = after.id[i];
      const std::uint64_t b = after.id[alone.neighbor(e)];
      const bool kept = listed_before.count(std::minmax(a, b)) > 0;
      EXPECT_EQ(alone.history(e), kept ? history_of(a, b) : contact::ContactHistory{})
          << "pair of ids " << a << " and " << b;
      (kept ? carried : fresh) += 1;
      images += alone.neighbor(e) >= after.owned;
    }
  }
  // Both ways taken, and pairs through the periodic images among them.
  EXPECT_GT(carried, 0u);
  EXPECT_GT(fresh, 0u);
  EXPECT_GT(images, 0u);
  for (int threads : {2, 3}) {
    const auto team = rebuilt_by_team(before, after, threads);
    ASSERT_EQ(team.entries(), alone.entries()) << threads << " threads";
    for (std::size_t i = 0; i < alone.grains(); ++i) {
      ASSERT_EQ(team.begin(i), alone.begin(i)) << threads << " threads, row " << i;
      for (std::size_t e = alone.begin(i); e < alone.end(i); ++e) {
        EXPECT_EQ(team.neighbor(e), alone.neighbor(e)) << threads << " threads, entry " << e;
        EXPECT_EQ(team.history(e), alone.history(e)) << threads << " threads, entry " << e;
      }
    }
  }
}

// Two fixed grains exert no force on each other, so the list leaves their pair out (a tenth of
// a lune's entries, whose floor is a layer of fixed grains), through a periodic image too; a
// fixed grain's pairs with free grains stay. A history stored while the two were free is dropped
// when they are both fixed by the time it is put back (the lune fixes its floor after settling).
TEST(NeighborList, LeavesOutThePairsOfTwoFixedGrains) {
  const auto free_row = numbered_row();
  neighbor::NeighborList list(skin);
  list.update(free_row, true);
  give_histories(list, free_row);
  const auto stored = list.stored_histories(free_row);
  ASSERT_EQ(stored.size(), static_cast<std::size_t>(grains));  // the closed ring of pairs

  // Grains 0, 1, 2 and the last one fixed: the pairs 0-1, 1-2 and (through the images) 11-0
  // go, the pairs 2-3 and 10-11 stay.
  state::ParticleState row;
  for (int k = 0; k < grains; ++k) {
    const bool fixed = k <= 2 || k == grains - 1;
    row.add_grain(free_row.id[k], free_row.position[k], {}, {}, radius, 2000.0, fixed);
  }
  row.add_ghost(0, {length, 0.0, 0.0});
  row.add_ghost(grains - 1, {-length, 0.0, 0.0});
  list.update(row, true);
  std::set<std::pair<std::uint64_t, std::uint64_t>> listed;
  for (std::size_t i = 0; i < list.grains(); ++i)
    for (std::size_t e = list.begin(i); e < list.end(i); ++e)
      listed.insert(std::minmax(row.id[i], row.id[list.neighbor(e)]));
  std::set<std::pair<std::uint64_t, std::uint64_t>> expected;
  for (int k = 2; k < grains - 1; ++k)
    expected.insert({static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(k + 1)});
  EXPECT_EQ(listed, expected);

  // The stored ring put back: the three pairs of fixed grains dropped, the others in place.
  EXPECT_NO_THROW(list.restore_histories(row, stored));
  EXPECT_EQ(expect_histories(list, row), static_cast<std::size_t>(grains - 3));
}

TEST(NeighborList, AStateWithNoGrainsGivesAnEmptyList) {
  const state::ParticleState none;
  neighbor::NeighborList list(skin);
#pragma omp parallel num_threads(2)
  list.rebuild(none);
  EXPECT_EQ(list.grains(), 0u);
  EXPECT_EQ(list.entries(), 0u);
  EXPECT_FALSE(list.needs_rebuild(none));
}

// The list keeps its last build's buffers to fill at the next one. A list that gains a few
// entries at every build must not make them double in turn (what std::vector's resize does):
// after 40 such builds it holds about what a fresh list built twice for the same grains holds.
TEST(NeighborList, AListThatGrowsAtEveryBuildHoldsNoMoreThanAFreshOne) {
  auto line_of_grains = [](int n) {
    state::ParticleState s;
    for (int k = 0; k < n; ++k)
      s.add_grain(static_cast<std::uint64_t>(k), {k * pitch, 0.0, 0.0}, {}, {}, radius, 2000.0,
                  false);
    return s;
  };
  neighbor::NeighborList growing(skin);
  for (int n = 1000; n <= 1040; ++n) growing.rebuild(line_of_grains(n));
  const state::ParticleState last = line_of_grains(1040);
  neighbor::NeighborList fresh(skin);
  fresh.rebuild(last);
  fresh.rebuild(last);
  ASSERT_EQ(growing.entries(), fresh.entries());
  ASSERT_EQ(fresh.entries(), 1039u);  // each grain touches the next one only
  // Both lists' buffers keep at most a sixteenth to spare: 0.97 x measured; buffers that doubled
  // gave 1.68 x. The 10 % margin is for the search's scratch, which may still grow by doubling.
  EXPECT_LE(static_cast<double>(growing.heap_bytes()),
            1.1 * static_cast<double>(fresh.heap_bytes()));
}

}  // namespace
}  // namespace regolith::testing
