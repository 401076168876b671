// The benchmark's pinning of one-thread timings (bench/cpu_pinning.hpp): a pinned thread runs on
// the one CPU asked for, and gets back the affinity it had.
#include <gtest/gtest.h>
#include <sched.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "cpu_pinning.hpp"

namespace {

using regolith::bench::allowed_cpus;
using regolith::bench::PinnedToCpu;

cpu_set_t current_affinity() {
  cpu_set_t set;
  CPU_ZERO(&set);
  EXPECT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  return set;
}

TEST(CpuPinning, ListsTheCpusOfTheAffinityMaskInOrder) {
  const cpu_set_t mask = current_affinity();
  const auto cpus = allowed_cpus();
  ASSERT_EQ(static_cast<int>(cpus.size()), CPU_COUNT(&mask));
  EXPECT_TRUE(std::is_sorted(cpus.begin(), cpus.end()));
  for (const int c : cpus) EXPECT_TRUE(CPU_ISSET(c, &mask)) << "CPU " << c;
}

TEST(CpuPinning, RunsOnTheCpuAskedForAndRestoresTheMask) {
  const cpu_set_t before = current_affinity();
  for (const int cpu : allowed_cpus()) {
    {
      const PinnedToCpu pin(cpu);
      const cpu_set_t inside = current_affinity();
      EXPECT_EQ(CPU_COUNT(&inside), 1);
      EXPECT_TRUE(CPU_ISSET(cpu, &inside));
      // The kernel moves the calling thread before sched_setaffinity returns.
      EXPECT_EQ(sched_getcpu(), cpu);
    }
    const cpu_set_t after = current_affinity();
    EXPECT_TRUE(CPU_EQUAL(&after, &before)) << "after pinning to CPU " << cpu;
  }
}

TEST(CpuPinning, ANegativeCpuPinsNothing) {
  const cpu_set_t before = current_affinity();
  {
    const PinnedToCpu pin(-1);
    const cpu_set_t inside = current_affinity();
    EXPECT_TRUE(CPU_EQUAL(&inside, &before));
  }
  const cpu_set_t after = current_affinity();
  EXPECT_TRUE(CPU_EQUAL(&after, &before));
}

TEST(CpuPinning, ACpuOutsideTheMaskIsRefusedAndChangesNothing) {
  const cpu_set_t before = current_affinity();
  EXPECT_THROW(PinnedToCpu(CPU_SETSIZE), std::runtime_error);
  const int past_last = allowed_cpus().back() + 1;  // no such CPU, or one this process lacks
  if (past_last < CPU_SETSIZE) {
    try {
      const PinnedToCpu pin(past_last);
      // Allowed after all only if the mask was not the process's whole set; then it must hold.
      const cpu_set_t inside = current_affinity();
      EXPECT_TRUE(CPU_ISSET(past_last, &inside));
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("CPU " + std::to_string(past_last)), std::string::npos)
          << e.what();
    }
  }
  const cpu_set_t after = current_affinity();
  EXPECT_TRUE(CPU_EQUAL(&after, &before));
}

}  // namespace
