// The team's size from the free cores (sim/free_cores.hpp): the arithmetic on the kernel's
// counters, the rounding to a team, and the counters of this machine read as they move.
#include <gtest/gtest.h>

#include <ctime>

#include "sim/free_cores.hpp"

namespace {

using namespace regolith::sim;

TEST(FreeCores, OtherProcessesBusyTimeIsWhatTheCpusShowLessThisProcesss) {
  // Two CPUs for 1 s (100 ticks each): 150 ticks busy, 60 of them this process's -> the others
  // kept 90 ticks, 0.9 of a core, and 1.1 cores were free.
  const CpuTicks before{1000, 5000, 300};
  const CpuTicks after{1150, 5200, 360};
  EXPECT_NEAR(*free_cores_between(before, after, 2), 1.1, 1e-12);
  // This process alone: everything busy was its own, both cores free to it.
  EXPECT_NEAR(*free_cores_between(before, {1200, 5200, 500}, 2), 2.0, 1e-12);
  // A sample skew that makes this process's share exceed the CPUs' busy time floors at zero.
  EXPECT_NEAR(*free_cores_between(before, {1100, 5200, 410}, 2), 2.0, 1e-12);
  // An idle machine whose other programs keep both cores busy: none free.
  EXPECT_NEAR(*free_cores_between(before, {1200, 5200, 300}, 2), 0.0, 1e-12);
}

TEST(FreeCores, TooShortAWindowOrCountersRunningBackwardsTellNothing) {
  const CpuTicks before{1000, 5000, 300};
  EXPECT_FALSE(free_cores_between(before, {1005, 5010, 300}, 2));  // 10 ticks: too short
  EXPECT_FALSE(free_cores_between(before, {900, 5200, 300}, 2));   // busy ran backwards
  EXPECT_FALSE(free_cores_between(before, {1100, 5200, 200}, 2));  // own ran backwards
  EXPECT_FALSE(free_cores_between(before, {1100, 5200, 400}, 0));  // no CPUs
}

TEST(FreeCores, ACoreCountsWhenSeventyPercentOfItIsFree) {
  EXPECT_EQ(team_for_free_cores(2.0, 2), 2);
  EXPECT_EQ(team_for_free_cores(1.75, 2), 2);
  EXPECT_EQ(team_for_free_cores(1.6, 2), 1);  // a neighbour using 0.4 of a core: one thread
  EXPECT_EQ(team_for_free_cores(1.0, 2), 1);
  EXPECT_EQ(team_for_free_cores(0.0, 2), 1);  // never fewer than one
  EXPECT_EQ(team_for_free_cores(7.9, 4), 4);  // never more than the default team
  EXPECT_EQ(team_for_free_cores(3.0, 0), 1);
}

TEST(FreeCores, ThisMachinesCountersMoveWithThisProcesssWork) {
  const auto cpus = allowed_cpu_list();
  ASSERT_FALSE(cpus.empty());
  const auto before = read_cpu_ticks(cpus);
  if (!before) GTEST_SKIP() << "/proc/stat or /proc/self/stat cannot be read here";
  EXPECT_GT(before->total, before->busy);
  // 0.3 s of this process's CPU time (std::clock, however long the machine takes to give it):
  // the process's ticks (USER_HZ, 100 per second) grow by 30, give or take the ticks' edges.
  const std::clock_t c0 = std::clock();
  volatile double sink = 0.0;
  while (std::clock() - c0 < CLOCKS_PER_SEC * 3 / 10) sink = sink + 1.0;
  const auto after = read_cpu_ticks(cpus);
  ASSERT_TRUE(after);
  EXPECT_GE(after->own - before->own, 27u);
  EXPECT_LE(after->own - before->own, 34u);
  EXPECT_GE(after->total - before->total, after->own - before->own);
  const auto free = free_cores_between(*before, *after, cpus.size());
  ASSERT_TRUE(free);
  EXPECT_GE(*free, 0.0);
  EXPECT_LE(*free, static_cast<double>(cpus.size()));
}

}  // namespace
