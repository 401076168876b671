#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

// A batch of lune runs (the beds and cases of `regolith reproduce`), run one after another in
// this process or side by side as child `regolith` processes. A case whose folder already holds a
// finished run is skipped and an interrupted one is resumed, so a second call of the same batch
// picks up where the first stopped.

namespace regolith::app {

struct LuneCase {
  std::string name;                ///< for messages and the log file's name
  std::filesystem::path dir;       ///< the run's folder
  std::string config_text;         ///< its whole config (TOML), used when dir holds no run yet
  std::string source;              ///< where the text came from, for errors
  std::filesystem::path base_dir;  ///< relative paths in the config are relative to this
  bool with_run = true;            ///< false: settle only
};

struct BatchOptions {
  std::size_t jobs = 1;  ///< runs at once; > 1 starts child processes
  bool quiet = false;
  std::filesystem::path work_dir;  ///< where child configs (cases/) and logs (logs/) go
};

/// Runs every case of `cases` (see above). Every config is parsed before anything starts, so a
/// bad one fails the batch without touching any folder. With jobs > 1 each child gets
/// OMP_NUM_THREADS = max(1, cores / jobs) and writes its progress to work_dir/logs/NAME.log.
/// Throws InputError naming the case and its log when a child fails; a child stopped by a
/// signal (exit status 3) stops the batch with CLI's exit status 3 once the others are done.
void run_lune_cases(const std::vector<LuneCase>& cases, const BatchOptions& options);

// The parts a launcher of its own (the MPI task farm, mpi_farm.hpp) shares with run_lune_cases.

/// Whether the case's folder holds a finished run (summary.json).
bool case_finished(const LuneCase& c);
/// Parses every config of a case not yet started; throws InputError on the first bad one.
void check_case_configs(const std::vector<LuneCase>& cases);
/// Starts the case as a child `regolith` (settle or simulate, or --resume when its folder holds
/// a run) on `threads` OpenMP threads, logging to work_dir/logs/NAME.log.
pid_t start_case_process(const LuneCase& c, const BatchOptions& options, std::size_t threads);
/// How a child that waitpid reported ended: 0 finished, 3 stopped with a checkpoint, 128 + N
/// killed by signal N, else its exit status (a failure; `regolith` exits with 0-4 only).
int case_outcome(int wait_status);
/// A failed outcome as a message naming the case, its exit status or signal, and its log.
std::string case_failure(const LuneCase& c, const BatchOptions& options, int outcome);
/// InputError listing the failures ("; "), when there are any.
void throw_if_failed(const std::vector<std::string>& failures);

}  // namespace regolith::app
