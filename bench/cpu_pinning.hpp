#pragma once

#include <sched.h>

#include <vector>

// One-thread timings pinned to one CPU. The vCPUs of a VM do not always run at the same speed:
// at times one of them runs this code a quarter slower than the other, presumably while the host
// runs something else on it (bench/README.md, "One core for every one-thread figure").
// A one-thread run that the scheduler placed on either then measured either speed, and a ratio
// of two such runs (regolith against LAMMPS, a large bed against the small one) moved by as much.
// Pinned to the same CPU, both runs of a ratio see the same core.

namespace regolith::bench {

/// The CPUs this process may run on, in increasing order.
std::vector<int> allowed_cpus();

/// While in scope, the calling thread runs on `cpu` only; the affinity it had is restored on
/// leaving. A negative cpu pins nothing. Throws std::runtime_error if the CPU cannot be used.
/// (OpenMP's worker threads are not affected: a one-thread parallel region starts none, and a
/// worker started later, after the scope, takes the restored affinity.)
class PinnedToCpu {
 public:
  explicit PinnedToCpu(int cpu);
  ~PinnedToCpu();
  PinnedToCpu(const PinnedToCpu&) = delete;
  PinnedToCpu& operator=(const PinnedToCpu&) = delete;

 private:
  cpu_set_t previous_;
  bool pinned_ = false;
};

}  // namespace regolith::bench
