#include "threads_option.hpp"

#include <omp.h>

#include <cstdlib>
#include <string>

namespace regolith::app {

void add_threads_option(CLI::App& command) {
  command
      .add_option_function<int>(
          "--threads",
          [](int n) {
            // Before any simulation exists: the engine reads both when it builds its team.
            ::setenv("OMP_NUM_THREADS", std::to_string(n).c_str(), 1);
            omp_set_num_threads(n);
          },
          "Threads (as OMP_NUM_THREADS=N; default: the free cores)")
      ->check(CLI::Range(1, 4096));
}

std::size_t threads_asked_or(std::size_t fallback) {
  const char* asked = std::getenv("OMP_NUM_THREADS");
  const int n = asked ? std::atoi(asked) : 0;
  return n > 0 ? static_cast<std::size_t>(n) : fallback;
}

}  // namespace regolith::app
