#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

// run.json: what made an output folder. The build (version, commit, compiler, flags), and one
// entry per session (a start and each resume): the command line, the working directory, the
// host and processor, the engine's instruction-set version, the threads, the start and end
// times (UTC) and how the session ended. Written when the session starts and again when it
// ends (atomically each time), so a session killed outright still shows its start.

namespace regolith::app {

/// The command line main() was given (set once there).
void set_command_line(int argc, char** argv);
const std::vector<std::string>& command_line();

/// The build as a JSON object (also `regolith --version --verbose`).
nlohmann::json build_record();

/// The time step of each stage from a lune run's events.jsonl (stage, time_step_s, reason), in
/// the order they started.
nlohmann::json lune_time_steps(const std::filesystem::path& folder);

class RunRecord {
 public:
  /// Starts a session in `folder` (run.json created, or extended on a resume).
  RunRecord(const std::filesystem::path& folder, const std::string& command);
  RunRecord(const RunRecord&) = delete;
  RunRecord& operator=(const RunRecord&) = delete;
  /// A session not ended by end() is recorded as "failed" (an exception left it).
  ~RunRecord();

  /// Adds to the session (e.g. its time steps); written at the end.
  void set(const std::string& key, nlohmann::json value);
  /// "finished" or "stopped" (with a checkpoint), and the end time.
  void end(const std::string& status);

 private:
  void write() const;
  std::filesystem::path file_;
  nlohmann::json record_;
  bool ended_ = false;
};

}  // namespace regolith::app
