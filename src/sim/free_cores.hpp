#pragma once

#include <cstdint>
#include <optional>
#include <vector>

// How many of this process's CPUs the other processes on the machine leave free, read from the
// kernel's counters (/proc/stat per CPU, /proc/self/stat for this process) between two readings:
// the busy time of the CPUs this process may run on, less this process's own, over the time
// that passed. A team of threads larger than the free cores waits at every barrier for a thread
// that the scheduler has given another process's time slice (milliseconds, against a step of a
// tenth of one), so the team is sized from this (sim::Simulation, SimulationOptions::threads 0).

namespace regolith::sim {

/// Cumulative CPU ticks (USER_HZ): the busy time of `cpus` and this process's own.
struct CpuTicks {
  std::uint64_t busy = 0;   ///< user + nice + system + irq + softirq + steal over `cpus`
  std::uint64_t total = 0;  ///< busy + idle + iowait over `cpus`
  std::uint64_t own = 0;    ///< this process's utime + stime (all its threads)
};

/// The CPUs this process may run on (sched_getaffinity), ascending.
std::vector<int> allowed_cpu_list();

/// The counters now for `cpus`; none where /proc cannot be read (not Linux, a sandbox).
std::optional<CpuTicks> read_cpu_ticks(const std::vector<int>& cpus);

/// Free cores between two readings of `cpus.size()` CPUs: their count less the cores' worth of
/// busy time that was not this process's. None when too little time passed to tell (under
/// 20 ticks of the CPUs together, about 0.1 s on two) or a counter ran backwards.
std::optional<double> free_cores_between(const CpuTicks& before, const CpuTicks& after,
                                         std::size_t cpus);

/// The team size for `free` free cores, at most `most` and at least 1: a core counts when at
/// least 70 % of it is free (a team that has to share a core loses more than the core gives).
int team_for_free_cores(double free, int most);

}  // namespace regolith::sim
