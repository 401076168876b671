#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <omp.h>

#include "core/input_error.hpp"
#include "shaken_bed.hpp"

// The step's threads cut the grains into fixed blocks, each writing only its own grains, and
// add the rest in a fixed order: a run must give the same bits on any number of threads.

namespace regolith::testing {
namespace {

std::unique_ptr<sim::Simulation> falling_bed(int threads) { return shaken_periodic_bed(threads); }

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(Threads, ARunGivesTheSameBitsOnOneTwoAndThreeThreads) {
  auto one = falling_bed(1);
  one->run(2000);  // neighbours collide at once and the lattice falls: contacts made and broken
  ASSERT_GT(one->last_tally().contacts, 500u);
  ASSERT_GT(one->neighbors().builds(), 3u);
  for (const int threads : {2, 3}) {
    auto many = falling_bed(threads);
    many->run(2000);
    EXPECT_TRUE(same_bits(one->state().position, many->state().position)) << threads;
    EXPECT_TRUE(same_bits(one->state().velocity, many->state().velocity)) << threads;
    EXPECT_TRUE(same_bits(one->state().angular_velocity, many->state().angular_velocity))
        << threads;
    EXPECT_TRUE(same_bits(one->state().force, many->state().force)) << threads;
    const auto a = one->energy();
    const auto b = many->energy();
    EXPECT_EQ(std::memcmp(&a, &b, sizeof(a)), 0) << threads << ": the energy ledger differs";
    EXPECT_EQ(one->last_tally().contacts, many->last_tally().contacts);
  }
}

// A block's grains are finished (their slots summed, the closing kick) once every block that
// writes to them is done, on whichever thread: one finished early would miss a pair's force on
// it (a step late, or lost where the pair writes its slot again), and the pair's two forces
// would not act in the same step. Along x and y nothing acts but the pairs (the floor is
// frictionless, gravity along z), so that the momentum is kept to round-off only if each pair's
// two forces act in the same step.
TEST(Threads, ForcesAcrossBlocksActInTheirOwnStep) {
  for (const int threads : {1, 2}) {
    auto bed = falling_bed(threads);
    auto momentum = [&] {
      Vec3 p;
      for (std::size_t i = 0; i < bed->state().owned; ++i)
        p += bed->state().mass[i] * bed->state().velocity[i];
      return p;
    };
    // The tolerance: the round-off of 2000 steps' kicks summed over 1350 grains, which stays
    // below 1e-16 of this scale here (measured); one pair's force acting a step late or lost
    // moved the sum by 2.5e-5 of the scale in a mutated build.
    double scale = 0.0;  // the momentum of every grain at 1 m/s
    for (std::size_t i = 0; i < bed->state().owned; ++i) scale += bed->state().mass[i];
    const Vec3 p0 = momentum();
    std::size_t most_contacts = 0;
    for (int k = 0; k < 20; ++k) {
      bed->run(100);
      most_contacts = std::max(most_contacts, bed->last_tally().contacts);
      const Vec3 p = momentum();
      ASSERT_LT(std::abs(p.x - p0.x), 1e-13 * scale)
          << threads << " threads, step " << bed->steps_taken();
      ASSERT_LT(std::abs(p.y - p0.y), 1e-13 * scale)
          << threads << " threads, step " << bed->steps_taken();
    }
    ASSERT_GT(most_contacts, 300u);
  }
}

// The team follows the free cores only when nobody asked for a size: not with a thread count,
// not with OMP_NUM_THREADS, not below 4000 grains (a default team of one).
TEST(Threads, TheTeamFollowsTheFreeCoresOnlyWhenNoSizeWasAsked) {
  if (omp_get_max_threads() < 2) GTEST_SKIP() << "one core: there is no team to size";
  const char* before = std::getenv("OMP_NUM_THREADS");
  if (before != nullptr) GTEST_SKIP() << "OMP_NUM_THREADS is set for the test run";
  auto bed = [](std::size_t per_side, int threads) {
    const auto grains = lattice_grains(per_side, per_side, 10, 0.03, 0.01, 0.01, 0.0, 1);
    sim::SimulationSetup setup = make_setup(grains, elastic_hertz(), 1e-5);
    setup.options.threads = threads;
    return std::make_unique<sim::Simulation>(std::move(setup));
  };
  EXPECT_TRUE(bed(20, 0)->adapts_threads());    // 4000 grains, the default: a team of two
  EXPECT_FALSE(bed(20, 2)->adapts_threads());   // a thread count given
  EXPECT_FALSE(bed(10, 0)->adapts_threads());   // 1000 grains: the default team is one thread
  setenv("OMP_NUM_THREADS", "2", 1);
  EXPECT_FALSE(bed(20, 0)->adapts_threads());   // the environment asked for two
  unsetenv("OMP_NUM_THREADS");
  EXPECT_EQ(bed(20, 0)->threads(), 2);  // starts as the default team, sized once it runs
}

TEST(Threads, ANegativeThreadCountIsRefused) {
  const auto grains = lattice_grains(2, 2, 2, 0.03, 0.01, 0.01, 0.0, 1);
  sim::SimulationSetup setup = make_setup(grains, elastic_hertz(), 1e-5);
  setup.options.threads = -1;
  EXPECT_THROW(sim::Simulation{std::move(setup)}, regolith::InputError);
}

}  // namespace
}  // namespace regolith::testing
