#include "run_record.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "core/build_info.hpp"
#include "io/atomic_file.hpp"

namespace regolith::app {

namespace {

std::vector<std::string>& stored_command_line() {
  static std::vector<std::string> line;
  return line;
}

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  return fmt::format("{:%Y-%m-%dT%H:%M:%S}Z",
                     std::chrono::floor<std::chrono::seconds>(now));
}

std::string host_name() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string();
}

nlohmann::json threads_record() {
  const char* env = std::getenv("OMP_NUM_THREADS");
  return {{"omp_max_threads", omp_get_max_threads()},
          {"omp_num_threads_env", env ? nlohmann::json(env) : nlohmann::json()},
          {"team", env ? "fixed by OMP_NUM_THREADS or --threads"
                       : "follows the free cores (sim/free_cores.hpp)"}};
}

}  // namespace

void set_command_line(int argc, char** argv) {
  stored_command_line().assign(argv, argv + argc);
}

const std::vector<std::string>& command_line() { return stored_command_line(); }

nlohmann::json build_record() {
  const BuildInfo b = build_info();
  return {{"version", b.version},
          {"git_commit", b.git_commit},
          {"compiler", b.compiler},
          {"build_type", b.build_type},
          {"flags", b.flags}};
}

nlohmann::json lune_time_steps(const std::filesystem::path& folder) {
  nlohmann::json steps = nlohmann::json::array();
  std::ifstream in(folder / "events.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    const auto e = nlohmann::json::parse(line, nullptr, false);
    if (!e.is_object() || e.value("event", "") != "stage_start") continue;
    steps.push_back({{"stage", e.value("stage", "")},
                     {"time_step_s", e.value("time_step_s", 0.0)},
                     {"reason", e.value("time_step_reason", "")}});
  }
  return steps;
}

RunRecord::RunRecord(const std::filesystem::path& folder, const std::string& command)
    : file_(folder / "run.json") {
  if (std::ifstream in(file_); in) {
    try {
      record_ = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      record_ = nullptr;  // unreadable (not ours to trust): started afresh below
    }
  }
  if (!record_.is_object() || !record_.contains("sessions")) {
    record_ = {{"program", "regolith"}, {"command", command}, {"sessions", nlohmann::json::array()}};
  }
  std::error_code error;
  record_["sessions"].push_back({{"command_line", command_line()},
                                 {"working_directory", std::filesystem::current_path(error).string()},
                                 {"build", build_record()},
                                 {"host", host_name()},
                                 {"processor", processor_name()},
                                 {"engine_vector_version", engine_vector_version()},
                                 {"threads", threads_record()},
                                 {"start_utc", utc_now()},
                                 {"end_utc", nullptr},
                                 {"status", "running"}});
  write();
}

RunRecord::~RunRecord() {
  if (ended_) return;
  try {
    end("failed");
  } catch (...) {  // a destructor must not throw; the folder may be gone
  }
}

void RunRecord::set(const std::string& key, nlohmann::json value) {
  record_["sessions"].back()[key] = std::move(value);
}

void RunRecord::end(const std::string& status) {
  ended_ = true;
  auto& session = record_["sessions"].back();
  session["status"] = status;
  session["end_utc"] = utc_now();
  write();
}

void RunRecord::write() const { io::write_file_atomically(file_, record_.dump(2) + "\n"); }

}  // namespace regolith::app
