#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <random>

#include "shaken_bed.hpp"
#include "sim/spatial_order.hpp"

// Re-ordering the grains along a Morton curve (SimulationOptions::reorder_interval) moves every
// column of a grain together and changes nothing but the order of the sums: the trajectory is the
// same to round-off, a resumed run re-orders at the same steps (same bits), the thread count still
// does not matter, and a scrambled bed comes out with its contacts between near indices.

namespace regolith::testing {
namespace {

// The shaken bed of the thread test, its order scrambled unless `scramble` is false.
std::unique_ptr<sim::Simulation> bed(std::size_t reorder_interval, int threads = 1,
                                     bool scramble = true) {
  return shaken_periodic_bed(threads, reorder_interval, scramble);
}

std::map<std::uint64_t, std::size_t> index_by_id(const state::ParticleState& s) {
  std::map<std::uint64_t, std::size_t> out;
  for (std::size_t i = 0; i < s.owned; ++i) out[s.id[i]] = i;
  return out;
}

// Fraction of the list's entries whose two grains lie within one 256-row block of each other.
double near_entries(const sim::Simulation& sim) {
  const auto& list = sim.neighbors();
  std::size_t near = 0;
  for (std::size_t i = 0; i < list.grains(); ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      near += j < sim.state().owned && j - i < 256 ? 1 : 0;
    }
  }
  return static_cast<double>(near) / static_cast<double>(list.entries());
}

TEST(Reorder, MovesEachGrainWholeAndKeepsItsTrajectoryToRoundOff) {
  auto plain = bed(0);
  auto sorted = bed(50);
  plain->run(1);
  sorted->run(1);  // re-ordered at the start of step 1
  ASSERT_EQ(sorted->reorders(), 1u);
  const auto& a = plain->state();
  const auto& b = sorted->state();
  const auto where = index_by_id(b);
  bool moved = false;
  // The first step's drift uses the forces from before the re-ordering, carried with each
  // grain: positions are the same bits; the new forces differ only by the order of their sums.
  for (std::size_t i = 0; i < a.owned; ++i) {
    const std::size_t k = where.at(a.id[i]);
    moved = moved || k != i;
    ASSERT_EQ(a.position[i], b.position[k]) << "grain " << a.id[i];
    ASSERT_EQ(a.radius[i], b.radius[k]);
    ASSERT_EQ(a.mass[i], b.mass[k]);
    ASSERT_EQ(a.inverse_inertia[i], b.inverse_inertia[k]);
    ASSERT_EQ(a.fixed[i], b.fixed[k]);
    ASSERT_EQ(a.tag[i], b.tag[k]);
    ASSERT_LE(norm(a.force[i] - b.force[k]), 1e-12 * (norm(a.force[i]) + 1e-6));
  }
  EXPECT_TRUE(moved);
  // Over a longer stretch (contacts made and broken, eight re-orderings) the two runs stay
  // together: a shaken bed amplifies round-off, but not to a grain's size in 400 steps.
  plain->run(399);
  sorted->run(399);
  EXPECT_EQ(sorted->reorders(), 8u);
  double worst = 0.0;
  const auto after = index_by_id(sorted->state());
  for (std::size_t i = 0; i < a.owned; ++i)
    worst = std::max(worst, norm(a.position[i] - b.position[after.at(a.id[i])]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(sorted->energy().total(), plain->energy().total(),
              1e-9 * std::abs(plain->energy().total()));
}

TEST(Reorder, AScrambledBedComesOutWithItsContactsBetweenNearIndices) {
  auto sim = bed(100);
  const double before = near_entries(*sim);
  sim->run(1);
  const double after = near_entries(*sim);
  // 1350 grains shuffled: 2 x 256 / 1350 - (256 / 1350)^2 = 0.34 of random pairs fall near.
  EXPECT_LT(before, 0.45);
  EXPECT_GT(after, 0.9) << "before " << before;
}

TEST(Reorder, AResumedRunReordersAtTheSameStepsAndGivesTheSameBits) {
  auto whole = bed(200);
  whole->run(300);
  const sim::Snapshot middle = whole->snapshot();  // between two re-orderings
  whole->run(400);
  auto resumed = bed(200);
  resumed->restore(middle);
  resumed->run(400);
  ASSERT_EQ(whole->steps_taken(), resumed->steps_taken());
  EXPECT_EQ(whole->state().id, resumed->state().id);
  for (std::size_t i = 0; i < whole->state().owned; ++i) {
    ASSERT_EQ(whole->state().position[i], resumed->state().position[i]) << "grain " << i;
    ASSERT_EQ(whole->state().angular_velocity[i], resumed->state().angular_velocity[i]);
  }
  EXPECT_EQ(whole->energy().total(), resumed->energy().total());
}

TEST(Reorder, TheThreadCountStillDoesNotChangeABit) {
  auto one = bed(150, 1);
  auto two = bed(150, 2);
  one->run(600);
  two->run(600);
  EXPECT_EQ(one->state().id, two->state().id);
  EXPECT_EQ(std::memcmp(one->state().position.data(), two->state().position.data(),
                        one->state().owned * sizeof(Vec3)),
            0);
  const auto a = one->energy();
  const auto b = two->energy();
  EXPECT_EQ(std::memcmp(&a, &b, sizeof(a)), 0);
}

TEST(Reorder, MortonKeysInterleaveTheCellBits) {
  EXPECT_EQ(sim::morton_key(1, 0, 0), 1u);
  EXPECT_EQ(sim::morton_key(0, 1, 0), 2u);
  EXPECT_EQ(sim::morton_key(0, 0, 1), 4u);
  EXPECT_EQ(sim::morton_key(3, 0, 0), 9u);
  EXPECT_EQ(sim::morton_key(5, 6, 7), 0b111110101u);  // x 101, y 110, z 111 -> zyx per level
  EXPECT_EQ(sim::morton_key((1u << 21) - 1, 0, 0), 0x1249249249249249ULL);
}

TEST(Reorder, PermuteRefusesWhatIsNotAPermutation) {
  state::ParticleState s;
  for (std::uint64_t k = 0; k < 3; ++k)
    s.add_grain(k, {double(k), 0, 0}, {}, {}, 0.1, 1000.0, false);
  EXPECT_THROW(s.permute({0, 0, 1}), std::logic_error);
  EXPECT_THROW(s.permute({0, 1}), std::logic_error);
  s.permute({2, 0, 1});
  EXPECT_EQ(s.id, (std::vector<std::uint64_t>{2, 0, 1}));
  EXPECT_EQ(s.position[0].x, 2.0);
}

}  // namespace
}  // namespace regolith::testing
