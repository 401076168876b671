#pragma once

#include <CLI/CLI.hpp>

// `--threads N` on every command that simulates: the same as OMP_NUM_THREADS=N (the team is at
// most N threads and stays that size instead of following the free cores; child runs of
// `reproduce` get N each), given on the command line.

namespace regolith::app {

void add_threads_option(CLI::App& command);

/// Threads for each child case: OMP_NUM_THREADS (or --threads) when set, else `fallback`.
std::size_t threads_asked_or(std::size_t fallback);

}  // namespace regolith::app
