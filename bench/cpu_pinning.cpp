#include "cpu_pinning.hpp"

#include "sim/free_cores.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace regolith::bench {

std::vector<int> allowed_cpus() {
  std::vector<int> cpus = sim::allowed_cpu_list();
  if (cpus.empty())
    throw std::runtime_error(std::string("sched_getaffinity: ") + std::strerror(errno));
  return cpus;
}

PinnedToCpu::PinnedToCpu(int cpu) {
  CPU_ZERO(&previous_);
  if (cpu < 0) return;
  if (cpu >= CPU_SETSIZE)
    throw std::runtime_error("CPU " + std::to_string(cpu) + " is beyond the largest CPU number " +
                             std::to_string(CPU_SETSIZE - 1));
  if (sched_getaffinity(0, sizeof previous_, &previous_) != 0)
    throw std::runtime_error(std::string("sched_getaffinity: ") + std::strerror(errno));
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  if (sched_setaffinity(0, sizeof one, &one) != 0)
    throw std::runtime_error("cannot run on CPU " + std::to_string(cpu) + " (" +
                             std::strerror(errno) +
                             "); the CPUs this process may use are "
                             "listed by `taskset -pc $$`");
  pinned_ = true;
}

PinnedToCpu::~PinnedToCpu() {
  if (pinned_) sched_setaffinity(0, sizeof previous_, &previous_);
}

}  // namespace regolith::bench
