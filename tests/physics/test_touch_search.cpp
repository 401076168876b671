// The pair loop's search for touching pairs (sim/touch_search.hpp): the AVX-512 search, where
// the processor has it, against the one-entry-at-a-time search and against the definition
// (touching: not |x_j - x_i|^2 >= (r_i + r_j)^2), on entries that cross rows, with pairs exactly
// at contact, a NaN position, tails shorter than a vector and batches that fill mid-group; and
// the geometry each touching pair takes into the batch, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "sim/touch_search.hpp"

namespace regolith::sim {
namespace {

struct Scene {
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::vector<std::uint32_t> neighbor, row;
  std::vector<std::uint8_t> flag;
};

// 400 grains in a 4 cm box, each row listing a few grains of higher index: about half the
// entries touch. Some pairs are put exactly at contact along x (|d|^2 == range^2: apart), and
// grain 7 sits at NaN (every pair with it counts as touching).
Scene random_scene(unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> coordinate(0.0, 0.04), size(0.005, 0.015);
  std::uniform_int_distribution<int> row_length(0, 7), coin(0, 1);
  Scene s;
  const std::uint32_t n = 400;
  for (std::uint32_t g = 0; g < n; ++g) {
    s.position.push_back({coordinate(random), coordinate(random), coordinate(random)});
    s.radius.push_back(size(random));
  }
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    // Rows 100-199 nearly empty: a group of eight entries there spans more than eight rows.
    const int length = i >= 100 && i < 200 ? (i % 10 == 0 ? 1 : 0) : row_length(random);
    for (int k = 0; k < length; ++k) {
      const std::uint32_t j = std::min(n - 1, i + 1 + static_cast<std::uint32_t>(k * 3));
      s.neighbor.push_back(j);
      s.row.push_back(i);
      s.flag.push_back(static_cast<std::uint8_t>(coin(random)));
    }
  }
  // g and g + 1 exactly at contact, away from the rest: every number below is exact in binary,
  // the offset (0.75, 0, 0), the range 0.25 + 0.5 and both squares.
  for (std::uint32_t g = 20; g + 1 < n; g += 37) {
    s.radius[g] = 0.25;
    s.radius[g + 1] = 0.5;
    s.position[g] = {0.5, s.position[g].y, s.position[g].z};
    s.position[g + 1] = {1.25, s.position[g].y, s.position[g].z};
  }
  s.position[7].y = std::numeric_limits<double>::quiet_NaN();
  return s;
}

struct Outcome {
  TouchSearchResult result;
  std::vector<std::uint32_t> entry, grain_i, grain_j;
  std::vector<double> offset_x, offset_y, offset_z, distance2, radius_i, radius_j;
  std::vector<EndedCandidate> candidates;
  std::vector<std::uint8_t> flag;
};

template <class Search>
Outcome run(Search search, Scene s, std::size_t begin, std::size_t end, int room) {
  Outcome o;
  const std::size_t size = static_cast<std::size_t>(room) + touch_search_overshoot;
  o.entry.assign(size, 0xDEADBEEF);
  o.grain_i.assign(size, 0xDEADBEEF);
  o.grain_j.assign(size, 0xDEADBEEF);
  for (auto* column :
       {&o.offset_x, &o.offset_y, &o.offset_z, &o.distance2, &o.radius_i, &o.radius_j})
    column->assign(size, -1.0);
  o.candidates.assign(touch_search_span, {0, 0});
  const TouchColumns columns{s.position.size(), s.position.data(), s.radius.data(),
                             s.neighbor.data(), s.row.data(),      s.flag.data()};
  o.result = search(columns, begin, end, room,
                    {o.entry.data(), o.grain_i.data(), o.grain_j.data(), o.offset_x.data(),
                     o.offset_y.data(), o.offset_z.data(), o.distance2.data(), o.radius_i.data(),
                     o.radius_j.data(), o.candidates.data()});
  const auto found = static_cast<std::size_t>(o.result.touching);
  o.entry.resize(found);  // past them: scratch
  o.grain_i.resize(found);
  o.grain_j.resize(found);
  for (auto* column :
       {&o.offset_x, &o.offset_y, &o.offset_z, &o.distance2, &o.radius_i, &o.radius_j})
    column->resize(found);
  o.candidates.resize(static_cast<std::size_t>(o.result.candidates));
  o.flag = s.flag;
  return o;
}

// The same doubles, bit for bit (NaN included).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool touching(const Scene& s, std::size_t e) {
  const Vec3 d = s.position[s.neighbor[e]] - s.position[s.row[e]];
  const double range = s.radius[s.row[e]] + s.radius[s.neighbor[e]];
  return !(norm2(d) >= range * range);
}

TEST(TouchSearch, FindsThePairsTheDefinitionFindsInOrderAndKeepsTheFlags) {
  const Scene s = random_scene(1);
  ASSERT_GT(s.neighbor.size(), 600u);
  std::size_t ties = 0, touching_entries = 0, nan_entries = 0;
  for (std::size_t e = 0; e < s.neighbor.size(); ++e) {
    const Vec3 d = s.position[s.neighbor[e]] - s.position[s.row[e]];
    const double range = s.radius[s.row[e]] + s.radius[s.neighbor[e]];
    ties += norm2(d) == range * range;
    touching_entries += touching(s, e);
    nan_entries += std::isnan(norm2(d));
  }
  ASSERT_GT(ties, 3u) << "the scene must have pairs exactly at contact";
  ASSERT_GT(nan_entries, 0u);
  ASSERT_GT(touching_entries, s.neighbor.size() / 5);
  ASSERT_LT(touching_entries, s.neighbor.size() * 4 / 5);

  // Searched from the start to the end of the list, call after call, with room for everything.
  Scene after = s;
  std::vector<std::uint32_t> found;
  std::vector<EndedCandidate> candidates;
  std::size_t e = 0;
  while (e < s.neighbor.size()) {
    const Outcome o = run(search_touching, after, e, s.neighbor.size(), 1 << 12);
    ASSERT_GT(o.result.next_entry, e);
    EXPECT_EQ(o.result.next_entry, std::min(s.neighbor.size(), e + touch_search_span));
    for (std::size_t k = 0; k < static_cast<std::size_t>(o.result.touching); ++k) {
      const std::uint32_t i = s.row[o.entry[k]], j = s.neighbor[o.entry[k]];
      EXPECT_EQ(o.grain_i[k], i);
      EXPECT_EQ(o.grain_j[k], j);
      // The geometry the batch takes: the test's own numbers.
      const Vec3 d = s.position[j] - s.position[i];
      EXPECT_TRUE(same_bits(o.offset_x[k], d.x) && same_bits(o.offset_y[k], d.y) &&
                  same_bits(o.offset_z[k], d.z))
          << "entry " << o.entry[k];
      EXPECT_TRUE(same_bits(o.distance2[k], norm2(d))) << "entry " << o.entry[k];
      EXPECT_TRUE(same_bits(o.radius_i[k], s.radius[i]) && same_bits(o.radius_j[k], s.radius[j]))
          << "entry " << o.entry[k];
    }
    for (const auto& c : o.candidates)
      candidates.push_back({c.entry, c.touching_before + static_cast<std::uint32_t>(found.size())});
    found.insert(found.end(), o.entry.begin(), o.entry.end());
    after.flag = o.flag;
    e = o.result.next_entry;
  }
  std::vector<std::uint32_t> expected;
  std::vector<EndedCandidate> expected_candidates;
  for (std::size_t k = 0; k < s.neighbor.size(); ++k) {
    if (touching(s, k)) {
      expected.push_back(static_cast<std::uint32_t>(k));
      EXPECT_EQ(after.flag[k], 1) << "entry " << k;
    } else {
      if (s.flag[k] != 0)
        expected_candidates.push_back(
            {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(expected.size())});
      EXPECT_EQ(after.flag[k], 0) << "entry " << k;
    }
  }
  EXPECT_EQ(found, expected);
  ASSERT_EQ(candidates.size(), expected_candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    EXPECT_EQ(candidates[k].entry, expected_candidates[k].entry);
    EXPECT_EQ(candidates[k].touching_before, expected_candidates[k].touching_before);
  }
}

TEST(TouchSearch, StopsAtTheSameEntryAsOneAtATimeOnceTheRoomIsFilled) {
  if (!touch_search_is_vectorised())
    GTEST_SKIP() << "no AVX-512 here: search_touching is the one-at-a-time search";
  for (const unsigned seed : {2u, 3u}) {
    const Scene s = random_scene(seed);
    const std::size_t n = s.neighbor.size();
    for (const std::size_t begin : {std::size_t{0}, std::size_t{5}, std::size_t{13}, n - 3}) {
      for (const std::size_t end : {n, begin + 3, begin + 9, begin + 300}) {
        for (const int room : {1, 7, 30, 64, 1 << 12}) {
          const std::size_t stop = std::min(end, n);
          const Outcome a = run(search_touching, s, begin, stop, room);
          const Outcome b = run(search_touching_one_by_one, s, begin, stop, room);
          SCOPED_TRACE(::testing::Message() << "seed " << seed << ", entries " << begin << "-"
                                            << stop << ", room " << room);
          EXPECT_EQ(a.result.next_entry, b.result.next_entry);
          EXPECT_EQ(a.result.touching, b.result.touching);
          EXPECT_LE(a.result.touching, room + touch_search_overshoot - 1);
          EXPECT_EQ(a.entry, b.entry);
          EXPECT_EQ(a.grain_i, b.grain_i);
          EXPECT_EQ(a.grain_j, b.grain_j);
          EXPECT_TRUE(same_bits(a.offset_x, b.offset_x) && same_bits(a.offset_y, b.offset_y) &&
                      same_bits(a.offset_z, b.offset_z));
          EXPECT_TRUE(same_bits(a.distance2, b.distance2));
          EXPECT_TRUE(same_bits(a.radius_i, b.radius_i) && same_bits(a.radius_j, b.radius_j));
          EXPECT_EQ(a.flag, b.flag);
          ASSERT_EQ(a.candidates.size(), b.candidates.size());
          for (std::size_t k = 0; k < a.candidates.size(); ++k) {
            EXPECT_EQ(a.candidates[k].entry, b.candidates[k].entry);
            EXPECT_EQ(a.candidates[k].touching_before, b.candidates[k].touching_before);
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace regolith::sim
