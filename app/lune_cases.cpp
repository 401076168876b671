#include "lune_cases.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "lune/lune_config.hpp"
#include "lune/lune_run.hpp"
#include "run_record.hpp"
#include "threads_option.hpp"
#include "stop_on_signals.hpp"

extern char** environ;

namespace regolith::app {

namespace {

namespace fs = std::filesystem;

bool finished(const LuneCase& c) { return case_finished(c); }
bool started(const LuneCase& c) { return fs::exists(c.dir / "config.resolved.toml"); }

void run_here(const std::vector<LuneCase>& cases, const std::vector<lune::LuneConfig>& configs,
              const BatchOptions& o) {
  StopOnSignals signals;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const LuneCase& c = cases[k];
    if (finished(c)) continue;
    lune::DriverOptions options;
    options.with_run = c.with_run;
    options.quiet = o.quiet;
    options.stop_requested = &stop_requested();
    std::optional<RunRecord> record;
    options.on_folder_ready = [&](const fs::path& dir) {
      record.emplace(dir, c.with_run ? "simulate" : "settle");
    };
    if (!o.quiet) fmt::print(stderr, "== {} ({} of {})\n", c.name, k + 1, cases.size());
    const lune::DriverResult result = started(c) ? lune::resume_lune_run(c.dir, options)
                                                 : lune::start_lune_run(configs[k], c.dir, options);
    if (record) {
      record->set("time_steps", lune_time_steps(c.dir));
      record->end(result == lune::DriverResult::stopped ? "stopped" : "finished");
    }
    if (result == lune::DriverResult::stopped) throw CLI::RuntimeError(3);
  }
}

// The child's environment: ours with OMP_NUM_THREADS replaced.
std::vector<std::string> child_environment(std::size_t threads) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env.emplace_back(*e);
  }
  env.push_back(fmt::format("OMP_NUM_THREADS={}", threads));
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

pid_t spawn(const LuneCase& c, const BatchOptions& o, std::vector<std::string>& env) {
  const fs::path log = o.work_dir / "logs" / (c.name + ".log");
  std::vector<std::string> args{"regolith", c.with_run ? "simulate" : "settle"};
  if (started(c)) {
    args.insert(args.end(), {"--resume", c.dir.string()});
  } else {
    // Written where a user can read what ran; run.settled in it is absolute.
    const fs::path config = o.work_dir / "cases" / (c.name + ".toml");
    io::write_file_atomically(config, c.config_text);
    args.insert(args.end(), {config.string(), "--out", c.dir.string()});
  }
  args.push_back("--quiet");
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  std::vector<char*> argv = pointers(args);
  std::vector<char*> envp = pointers(env);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, "/proc/self/exe", &files, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&files);
  if (error != 0) {
    throw std::runtime_error(
        fmt::format("{}: cannot start a child regolith: {}", c.name, std::strerror(error)));
  }
  return pid;
}

void run_children(const std::vector<LuneCase>& cases, const BatchOptions& o) {
  fs::create_directories(o.work_dir / "logs");
  fs::create_directories(o.work_dir / "cases");
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::string> env =
      child_environment(threads_asked_or(std::max<std::size_t>(1, cores / o.jobs)));
  // Ctrl-C reaches the children too (one process group): they checkpoint; we wait for them.
  StopOnSignals signals;
  std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
  std::vector<std::string> failures;
  bool stopped = false;
  std::size_t next = 0;
  while (true) {
    while (!stopped && !stop_requested().load() && running.size() < o.jobs && next < cases.size()) {
      const LuneCase& c = cases[next];
      if (!finished(c)) {
        running[spawn(c, o, env)] = {next, std::chrono::steady_clock::now()};
        if (!o.quiet) {
          fmt::print(stderr, "== {} started ({} of {}; log: {})\n", c.name, next + 1, cases.size(),
                     (o.work_dir / "logs" / (c.name + ".log")).string());
        }
      }
      ++next;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("waiting for the cases: {}", std::strerror(errno)));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const LuneCase& c = cases[it->second.first];
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    running.erase(it);
    const int outcome = case_outcome(status);
    if (outcome == 0) {
      if (!o.quiet) fmt::print(stderr, "== {} finished ({:.0f} s wall)\n", c.name, wall);
    } else if (outcome == 3) {
      stopped = true;
      if (!o.quiet) fmt::print(stderr, "== {} stopped with a checkpoint\n", c.name);
    } else {
      failures.push_back(case_failure(c, o, outcome));
    }
  }
  throw_if_failed(failures);
  if (stopped || stop_requested().load()) throw CLI::RuntimeError(3);
}

std::vector<lune::LuneConfig> parsed_configs(const std::vector<LuneCase>& cases) {
  // A folder that holds a run keeps its own config.
  std::vector<lune::LuneConfig> configs;
  for (const LuneCase& c : cases) {
    configs.push_back(started(c) ? lune::LuneConfig{}
                                 : lune::parse_lune_config(c.config_text, c.source, c.base_dir));
  }
  return configs;
}

}  // namespace

bool case_finished(const LuneCase& c) { return fs::exists(c.dir / "summary.json"); }

void check_case_configs(const std::vector<LuneCase>& cases) { parsed_configs(cases); }

pid_t start_case_process(const LuneCase& c, const BatchOptions& options, std::size_t threads) {
  fs::create_directories(options.work_dir / "logs");
  fs::create_directories(options.work_dir / "cases");
  std::vector<std::string> env = child_environment(threads);
  return spawn(c, options, env);
}

int case_outcome(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string case_failure(const LuneCase& c, const BatchOptions& o, int outcome) {
  const std::string log = (o.work_dir / "logs" / (c.name + ".log")).string();
  return outcome >= 128
             ? fmt::format("{} was killed by signal {} (see {})", c.name, outcome - 128, log)
             : fmt::format("{} failed with exit status {} (see {})", c.name, outcome, log);
}

void throw_if_failed(const std::vector<std::string>& failures) {
  if (failures.empty()) return;
  std::string text = failures.front();
  for (std::size_t k = 1; k < failures.size(); ++k) text += "; " + failures[k];
  throw InputError(text);
}

void run_lune_cases(const std::vector<LuneCase>& cases, const BatchOptions& options) {
  if (options.jobs == 0) throw InputError("--jobs must be at least 1");
  // Every config is checked before any run starts.
  const std::vector<lune::LuneConfig> configs = parsed_configs(cases);
  if (options.jobs == 1) {
    run_here(cases, configs, options);
  } else {
    run_children(cases, options);
  }
}

}  // namespace regolith::app
