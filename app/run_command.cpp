#include "run_command.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/input_file.hpp"
#include "io/output_folder.hpp"
#include "io/progress_line.hpp"
#include "io/run_identity.hpp"
#include "io/run_output.hpp"
#include "io/scene.hpp"
#include "run_record.hpp"
#include "sim/health_check.hpp"
#include "sim/run_loop.hpp"
#include "sim/simulation.hpp"
#include "stop_on_signals.hpp"
#include "threads_option.hpp"

namespace regolith::app {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

struct RunOptions {
  std::string scene;
  std::string out;
  std::string resume;
  std::string from;  // a checkpoint regolith.Simulation wrote from this scene
  bool overwrite = false;
  bool quiet = false;
};

// A run's outputs are written into DIR/.partial-run and moved into DIR only when the run has
// finished, so an interrupted or failed run never leaves partial output among the finished
// files nor damages an earlier output. The checkpoint there (written at every output and on
// SIGINT/SIGTERM) lets --resume continue bit for bit.
constexpr const char* staging_name = ".partial-run";
constexpr const char* checkpoint_name = "checkpoint.ckpt";
constexpr int stopped_exit = 3;

// The run's place in its outputs, carried by the checkpoint.
struct Progress {
  std::string run_id;
  std::size_t output_index = 0;
  std::uint64_t energy_bytes = 0;
  std::uint64_t contact_bytes = 0;
  std::vector<std::pair<double, std::string>> series;
  double reference_total = 0.0;  // the health check's start, so a resume judges the same way
  double health_scale = 0.0;
  std::uint64_t list_builds = 0;  // neighbour-list builds so far (contacts.csv counts on)

  NLOHMANN_DEFINE_TYPE_INTRUSIVE(Progress, run_id, output_index, energy_bytes, contact_bytes,
                                 series, reference_total, health_scale, list_builds)
};

class SceneRun {
 public:
  /// `sim` is built from the scene before the folder is claimed: what only the engine can check
  /// (a skin too short for JKR's reach, a periodic box too small) then touches no folder.
  SceneRun(io::OutputFolder folder, std::unique_ptr<sim::Simulation> sim,
           const io::RunSettings& settings, const RunOptions& o)
      : folder_(std::move(folder)), settings_(settings), o_(o), sim_(std::move(sim)) {
    staging_ = folder_.path() / staging_name;
  }

  // A new run: the staging folder starts empty, the first output and checkpoint come at once.
  // From a checkpoint, the run continues that state (time, steps, contact histories) to the
  // scene's duration; its first output is the checkpoint's state.
  void start(const fs::path& scene_file, const std::string& identity, const io::Checkpoint* from,
             const fs::path& from_file) {
    std::error_code ignored;
    if (fs::is_directory(fs::symlink_status(staging_, ignored))) {
      for (const auto& entry : fs::directory_iterator(staging_)) {
        if (entry.is_regular_file() && !entry.is_symlink()) fs::remove(entry.path(), ignored);
      }
    } else {
      fs::create_directory(staging_);
    }
    progress_.run_id = io::new_run_id();
    json& partial = folder_.manifest()["partial"];
    partial = {{"run_id", progress_.run_id},
               {"scene", fs::absolute(scene_file).string()},
               {"scene_identity", identity}};
    if (from) partial["from_checkpoint"] = fs::absolute(from_file).string();
    folder_.save();
    if (from) sim_->restore(from->snapshot);
    // What made the output (run.json) and the scene as given: published with the rest.
    io::write_file_atomically(staging_ / "scene.toml", io::read_input_file(scene_file, "scene"));
    open_record();
    if (from) {
      record_->set("started_from", {{"checkpoint", fs::absolute(from_file).string()},
                                    {"time_s", sim_->time()},
                                    {"steps", sim_->steps_taken()}});
    }
    const sim::EnergyLedger start = sim_->energy();
    health_.emplace(sim_->state(), start, settings_.max_impact_speed);
    progress_.reference_total = start.total();
    progress_.health_scale = health_->scale();
    energy_.emplace(staging_ / "energy.csv");
    contacts_.emplace(staging_ / "contacts.csv");
    write_output();
    write_checkpoint();
  }

  void resume(const io::Checkpoint& checkpoint, const std::string& where) {
    try {
      progress_ = json::parse(checkpoint.attachments.at("run")).get<Progress>();
    } catch (const std::exception& e) {
      throw InputError(fmt::format("checkpoint {}: its run state is unreadable ({})", where,
                                   e.what()));
    }
    const std::string expected = folder_.manifest()["partial"].value("run_id", "");
    if (progress_.run_id != expected) {
      throw InputError(fmt::format(
          "checkpoint {}: it belongs to run {}, but this folder's run is {}; refusing it", where,
          progress_.run_id, expected));
    }
    sim_->restore(checkpoint.snapshot);
    builds_offset_ = static_cast<std::int64_t>(progress_.list_builds) -
                     static_cast<std::int64_t>(sim_->neighbors().builds());
    health_.emplace(progress_.reference_total, progress_.health_scale);
    energy_.emplace(staging_ / "energy.csv", static_cast<std::int64_t>(progress_.energy_bytes));
    contacts_.emplace(staging_ / "contacts.csv",
                      static_cast<std::int64_t>(progress_.contact_bytes));
    open_record();
    if (!o_.quiet) {
      fmt::print(stderr, "resuming {} at t = {:.6g} s (step {}, output {})\n",
                 folder_.path().string(), sim_->time(), sim_->steps_taken(),
                 progress_.output_index);
    }
  }

  // Returns the exit status: 0 finished, 3 stopped by a signal (checkpoint written).
  int loop() {
    const double dt = sim_->time_step();
    const auto total_steps =
        static_cast<std::size_t>(std::ceil(settings_.duration / dt - 1e-9));
    const auto output_every = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::llround(settings_.output_interval / dt)));
    const std::size_t grains = sim_->state().owned;
    StopOnSignals signals;
    io::ProgressLine progress(o_.quiet);
    std::size_t warnings_shown = 0;
    sim::RunLoop loop(*sim_);
    loop.every_steps(health_every,
                     [&] { health_->require(sim_->state(), sim_->energy(), sim_->steps_taken()); })
        .each_step([&] {
          const std::size_t step = sim_->steps_taken();
          if (step % output_every == 0 || step == total_steps) {
            write_output();
            write_checkpoint();
          }
          for (; warnings_shown < sim_->warnings().size(); ++warnings_shown)
            progress.notice("warning: " + sim_->warnings()[warnings_shown]);
        })
        .check([&] {
          if (!stop_requested().load() || sim_->steps_taken() >= total_steps)
            return sim::LoopEnd::running;
          write_checkpoint();
          record_->end("stopped");
          return sim::LoopEnd::stopped;
        })
        .each_step([&] {
          const std::size_t step = sim_->steps_taken();
          const double elapsed = loop.wall();
          if (!progress.due(elapsed) && !(step == total_steps && !o_.quiet)) return;
          const double rate = static_cast<double>(loop.steps()) / std::max(elapsed, 1e-9);
          progress.line(
              elapsed,
              fmt::format("t = {:.6g} / {:.6g} s ({:.0f} %), {:.3g} grain-steps/s, ETA {:.0f} s",
                          sim_->time(), settings_.duration,
                          100.0 * static_cast<double>(step) / static_cast<double>(total_steps),
                          rate * static_cast<double>(grains),
                          io::eta_seconds(static_cast<double>(total_steps - step), rate)));
        });
    if (loop.run(total_steps) == sim::LoopEnd::stopped) {
      progress.finish();
      fmt::print(stderr,
                 "stopped at t = {:.6g} s after a checkpoint; continue with: regolith run "
                 "--resume {}\n",
                 sim_->time(), folder_.path().string());
      return stopped_exit;
    }
    progress.finish();
    record_->end("finished");
    commit();
    return 0;
  }

 private:
  static constexpr std::size_t health_every = 500;

  void write_output() {
    health_->require(sim_->state(), sim_->energy(), sim_->steps_taken());
    const std::string stem = fmt::format("grains_{:06d}", progress_.output_index++);
    io::write_grain_csv(staging_ / (stem + ".csv"), sim_->state(), sim_->time());
    io::write_grain_vtp(staging_ / (stem + ".vtp"), sim_->state());
    progress_.series.emplace_back(sim_->time(), stem + ".vtp");
    energy_->append(sim_->energy());
    contacts_->append(sim_->time(), sim_->last_tally(), sim_->state().owned, list_builds());
  }

  void write_checkpoint() {
    health_->require(sim_->state(), sim_->energy(), sim_->steps_taken());
    energy_->file().sync();
    contacts_->file().sync();
    progress_.energy_bytes = energy_->file().size();
    progress_.contact_bytes = contacts_->file().size();
    progress_.list_builds = list_builds();
    io::write_checkpoint(staging_ / checkpoint_name, sim_->snapshot(),
                         {{"run", json(progress_).dump()}});
  }

  void open_record() {
    record_.emplace(staging_, "run");
    record_->set("scene", folder_.manifest()["partial"].value("scene", ""));
    record_->set("time_step", {{"time_step_s", sim_->time_step()},
                               {"reason", settings_.time_step_reason}});
  }

  // The finished run's files replace the earlier output's (only the files that one wrote), then
  // the manifest, written last, says the folder holds a complete output.
  void commit() {
    io::PvdSeries series;
    for (const auto& [time, file] : progress_.series) series.add(time, file);
    series.write(staging_ / "grains.pvd");
    std::error_code ignored;
    fs::remove(staging_ / checkpoint_name, ignored);
    const json partial = folder_.manifest()["partial"];
    const bool earlier = folder_.manifest().value("complete", false);
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(staging_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    // A name the earlier output did not write but the folder holds (a file the user added) is
    // never replaced: the run's file stays in the staging folder and the run says so.
    // Checked before the earlier output goes, so a refused commit loses nothing.
    std::vector<std::string> kept;
    for (const auto& name : names) {
      if (fs::exists(fs::symlink_status(folder_.path() / name, ignored)) &&
          !(earlier && folder_.records(name))) {
        kept.push_back(name);
      }
    }
    if (!kept.empty()) {
      throw std::runtime_error(fmt::format(
          "{}: holds {} that this run did not write; nothing was replaced, and the finished "
          "outputs stay in {}",
          folder_.path().string(), fmt::join(kept, ", "), staging_.string()));
    }
    if (earlier) folder_.remove_recorded_files();
    json files = json::array({io::manifest_file_name, io::lock_file_name});
    for (const auto& name : names) {
      fs::rename(staging_ / name, folder_.path() / name);
      files.push_back(name);
    }
    fs::remove(staging_, ignored);
    io::sync_directory(folder_.path());
    json& m = folder_.manifest();
    m["files"] = files;
    m["run_id"] = partial.value("run_id", "");
    m["scene"] = partial.value("scene", "");
    m["scene_identity"] = partial.value("scene_identity", "");
    m.erase("partial");
    folder_.complete();
    if (!o_.quiet) fmt::print(stderr, "wrote {}\n", folder_.path().string());
  }

  std::size_t list_builds() const {
    return static_cast<std::size_t>(static_cast<std::int64_t>(sim_->neighbors().builds()) +
                                    builds_offset_);
  }

  io::OutputFolder folder_;
  io::RunSettings settings_;
  std::int64_t builds_offset_ = 0;
  const RunOptions& o_;
  fs::path staging_;
  std::unique_ptr<sim::Simulation> sim_;
  Progress progress_;
  std::optional<sim::HealthCheck> health_;
  std::optional<io::EnergyCsv> energy_;
  std::optional<io::ContactCsv> contacts_;
  std::optional<RunRecord> record_;
};

void announce(const io::Scene& scene, std::size_t grains, const RunOptions& o) {
  if (o.quiet) return;
  const double dt = scene.setup.options.time_step;
  fmt::print(stderr, "regolith run: {} grains, {:.6g} s simulated in {} steps\n", grains,
             scene.run.duration,
             static_cast<std::size_t>(std::ceil(scene.run.duration / dt - 1e-9)));
  fmt::print(stderr, "time step: {}\n", scene.run.time_step_reason);
}

// A checkpoint regolith.Simulation.save_checkpoint wrote from this very scene, short of its
// duration; anything else is refused with what it is instead.
io::Checkpoint start_checkpoint(const fs::path& file, const fs::path& scene_file,
                                const std::string& identity, const io::Scene& scene) {
  io::require_regular_file(file, "checkpoint");
  io::Checkpoint checkpoint = io::read_checkpoint_file(file);
  const auto& a = checkpoint.attachments;
  if (a.count("run")) {
    throw InputError(
        fmt::format("--from {}: a regolith run folder's own checkpoint; continue "
                    "that run with --resume DIR",
                    file.string()));
  }
  const auto written = a.find("scene_identity");
  if (written == a.end()) {
    throw InputError(
        fmt::format("--from {}: the checkpoint names no scene (it was not written "
                    "by regolith.Simulation.save_checkpoint)",
                    file.string()));
  }
  if (written->second != identity) {
    const auto named = a.find("scene");
    throw InputError(fmt::format(
        "--from {}: written from another scene ({}), or {} (or its grains file) has changed "
        "since",
        file.string(), named == a.end() ? "unnamed" : named->second, scene_file.string()));
  }
  const double dt = scene.setup.options.time_step;
  const auto total_steps = static_cast<std::size_t>(std::ceil(scene.run.duration / dt - 1e-9));
  if (checkpoint.snapshot.steps >= total_steps) {
    throw InputError(fmt::format(
        "--from {}: the checkpoint is at t = {:.6g} s, not before the scene's run.duration = "
        "{:.6g} s; nothing is left to run",
        file.string(), checkpoint.snapshot.time, scene.run.duration));
  }
  return checkpoint;
}

int start_run(const RunOptions& o) {
  if (o.scene.empty() || o.out.empty()) throw InputError("give SCENE and --out DIR (or --resume DIR)");
  io::require_regular_file(o.scene, "scene");
  // Everything is checked before DIR is touched: the scene, then the folder.
  io::Scene scene = io::load_scene(o.scene);
  const std::string identity = io::scene_identity(o.scene, scene.setup.grains);
  std::optional<io::Checkpoint> from;
  if (!o.from.empty()) {
    from = start_checkpoint(o.from, o.scene, identity, scene);
    scene.setup.grains = from->snapshot.grains;
    scene.setup.grains.clear_ghosts();
  }
  io::OutputFolder::check_new(o.out, "run", o.overwrite);
  announce(scene, scene.setup.grains.owned, o);
  auto sim = std::make_unique<sim::Simulation>(std::move(scene.setup));
  io::OutputFolder folder = io::OutputFolder::claim(o.out, "run", o.overwrite);
  SceneRun run(std::move(folder), std::move(sim), scene.run, o);
  run.start(o.scene, identity, from ? &*from : nullptr, o.from);
  return run.loop();
}

int resume_run(const RunOptions& o) {
  if (!o.scene.empty() || !o.out.empty() || !o.from.empty()) {
    throw InputError(
        "--resume DIR takes no SCENE, --out nor --from: the run's scene is in its manifest");
  }
  io::OutputFolder folder = io::OutputFolder::reopen(o.resume, "run");
  const json partial = folder.manifest().value("partial", json());
  if (!partial.is_object()) {
    throw InputError(fmt::format("--resume {}: no unfinished run there (its output is complete)",
                                 o.resume));
  }
  const fs::path scene_file = partial.value("scene", "");
  io::Scene scene = io::load_scene(scene_file);
  if (io::scene_identity(scene_file, scene.setup.grains) != partial.value("scene_identity", "")) {
    throw InputError(fmt::format(
        "--resume {}: the scene {} (or its grains file) has changed since the run started; "
        "resuming it would mix two runs (start a new run instead)",
        o.resume, scene_file.string()));
  }
  const fs::path staging = folder.path() / staging_name;
  io::remove_stale_temporaries(staging);
  const fs::path file = staging / checkpoint_name;
  io::require_regular_file(file, "checkpoint");
  io::Checkpoint checkpoint = io::read_checkpoint_file(file);
  announce(scene, scene.setup.grains.owned, o);
  scene.setup.grains = checkpoint.snapshot.grains;
  scene.setup.grains.clear_ghosts();
  auto sim = std::make_unique<sim::Simulation>(std::move(scene.setup));
  SceneRun run(std::move(folder), std::move(sim), scene.run, o);
  run.resume(checkpoint, file.string());
  return run.loop();
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Run a DEM scene (TOML) and write grain states (CSV, VTK .vtp/.pvd), energy.csv and "
      "contacts.csv");
  run->add_option("scene", o->scene, "Scene file (TOML); see examples/");
  add_threads_option(*run);
  run->add_option("--out", o->out,
                  "Output folder: new, empty, or an earlier run's (with --overwrite); the "
                  "outputs appear in it only when the run completes");
  run->add_option("--resume", o->resume,
                  "Continue the interrupted run in this folder (stopped by SIGINT/SIGTERM or "
                  "killed), bit for bit");
  run->add_option("--from", o->from,
                  "Start from a checkpoint regolith.Simulation.save_checkpoint wrote from SCENE "
                  "and run on to its run.duration");
  run->add_flag("--overwrite", o->overwrite,
                "Replace the earlier run output in --out (only the files it wrote; once the new "
                "run has completed)");
  run->add_flag("--quiet", o->quiet, "No progress lines");
  run->callback([o] {
    const int status = o->resume.empty() ? start_run(*o) : resume_run(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace regolith::app
