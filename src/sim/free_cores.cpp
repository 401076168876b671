#include "sim/free_cores.hpp"

#include <sched.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace regolith::sim {

std::vector<int> allowed_cpu_list() {
  std::vector<int> cpus;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

namespace {

// This process's utime + stime [ticks]: fields 14 and 15 of /proc/self/stat, counted after the
// command name's closing parenthesis (the name itself may hold spaces and parentheses).
std::optional<std::uint64_t> own_ticks() {
  std::ifstream in("/proc/self/stat");
  std::string line;
  if (!std::getline(in, line)) return std::nullopt;
  const auto close = line.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream rest(line.substr(close + 1));
  std::string field;
  std::uint64_t utime = 0, stime = 0;
  for (int k = 3; k <= 15; ++k) {  // field 3 is the state, just after the name
    if (!(rest >> field)) return std::nullopt;
    if (k == 14) utime = std::stoull(field);
    if (k == 15) stime = std::stoull(field);
  }
  return utime + stime;
}

}  // namespace

std::optional<CpuTicks> read_cpu_ticks(const std::vector<int>& cpus) {
  std::ifstream in("/proc/stat");
  if (!in) return std::nullopt;
  CpuTicks ticks;
  std::size_t found = 0;
  std::string line;
  while (std::getline(in, line)) {
    // "cpuN user nice system idle iowait irq softirq steal guest guest_nice"
    if (line.rfind("cpu", 0) != 0 || line.size() < 4 || !std::isdigit(static_cast<unsigned char>(line[3]))) continue;
    std::istringstream fields(line.substr(3));
    int cpu = -1;
    std::uint64_t v[8] = {};
    fields >> cpu;
    for (auto& x : v) fields >> x;
    if (!fields || !std::binary_search(cpus.begin(), cpus.end(), cpu)) continue;
    const std::uint64_t idle = v[3] + v[4];
    const std::uint64_t busy = v[0] + v[1] + v[2] + v[5] + v[6] + v[7];
    ticks.busy += busy;
    ticks.total += busy + idle;
    ++found;
  }
  if (found != cpus.size() || found == 0) return std::nullopt;
  const auto own = own_ticks();
  if (!own) return std::nullopt;
  ticks.own = *own;
  return ticks;
}

std::optional<double> free_cores_between(const CpuTicks& before, const CpuTicks& after,
                                         std::size_t cpus) {
  if (after.total < before.total || after.busy < before.busy || after.own < before.own)
    return std::nullopt;
  const auto total = static_cast<double>(after.total - before.total);
  if (total < 20.0 || cpus == 0) return std::nullopt;
  const double elapsed = total / static_cast<double>(cpus);  // ticks of one CPU
  // The counters are sampled at different instants: this process's share can exceed what the
  // CPUs show by a tick or two, so the others' is floored at zero.
  const double others = std::max(0.0, static_cast<double>(after.busy - before.busy) -
                                          static_cast<double>(after.own - before.own));
  return std::clamp(static_cast<double>(cpus) - others / elapsed, 0.0,
                    static_cast<double>(cpus));
}

int team_for_free_cores(double free, int most) {
  return std::clamp(static_cast<int>(std::floor(free + 0.3)), 1, std::max(1, most));
}

}  // namespace regolith::sim
