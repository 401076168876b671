#include "run_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "io/run_output.hpp"
#include "io/scene.hpp"
#include "sim/simulation.hpp"

namespace regolith::app {

namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string scene;
  std::string out;
  bool quiet = false;
};

// Outputs go to a staging folder beside DIR that replaces DIR only when the run has finished,
// so an interrupted or failed run never leaves partial output in DIR nor damages an earlier one.
class StagedDirectory {
 public:
  explicit StagedDirectory(const fs::path& target)
      : target_(fs::absolute(target)),
        staging_(target_.parent_path() /
                 fmt::format(".{}.partial-{}", target_.filename().string(), ::getpid())) {
    fs::create_directories(target_.parent_path());
    fs::remove_all(staging_);
    fs::create_directory(staging_);
  }
  ~StagedDirectory() {
    if (!committed_) {
      std::error_code ignored;
      fs::remove_all(staging_, ignored);
    }
  }
  const fs::path& path() const { return staging_; }
  void commit() {
    const fs::path old =
        target_.parent_path() / fmt::format(".{}.old-{}", target_.filename().string(), ::getpid());
    if (fs::exists(target_)) fs::rename(target_, old);
    fs::rename(staging_, target_);
    committed_ = true;
    std::error_code ignored;
    fs::remove_all(old, ignored);
  }

 private:
  fs::path target_;
  fs::path staging_;
  bool committed_ = false;
};

void run_scene(const RunOptions& o) {
  io::Scene scene = io::load_scene(o.scene);  // all validation happens before DIR is touched
  const io::RunSettings settings = scene.run;
  auto sim = std::make_unique<sim::Simulation>(std::move(scene.setup));
  const double dt = sim->time_step();
  const auto total_steps = static_cast<std::size_t>(std::ceil(settings.duration / dt - 1e-9));
  const auto output_every = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(settings.output_interval / dt)));
  const std::size_t grains = sim->state().owned;
  if (!o.quiet) {
    fmt::print(stderr, "regolith run: {} grains, {:.6g} s simulated in {} steps\n", grains,
               settings.duration, total_steps);
    fmt::print(stderr, "time step: {}\n", settings.time_step_reason);
  }

  StagedDirectory dir(o.out);
  io::EnergyCsv energy(dir.path() / "energy.csv");
  io::ContactCsv contacts(dir.path() / "contacts.csv");
  io::PvdSeries series;
  std::size_t output_index = 0;
  auto write_output = [&] {
    const std::string stem = fmt::format("grains_{:06d}", output_index++);
    io::write_grain_csv(dir.path() / (stem + ".csv"), sim->state());
    io::write_grain_vtp(dir.path() / (stem + ".vtp"), sim->state());
    series.add(sim->time(), stem + ".vtp");
    energy.append(sim->energy());
    contacts.append(sim->time(), sim->last_tally(), grains, sim->neighbors().builds());
  };
  write_output();

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last_report = start;
  std::size_t warnings_shown = 0;
  for (std::size_t step = 1; step <= total_steps; ++step) {
    sim->step();
    if (step % output_every == 0 || step == total_steps) write_output();
    for (; warnings_shown < sim->warnings().size(); ++warnings_shown) {
      fmt::print(stderr, "warning: {}\n", sim->warnings()[warnings_shown]);
    }
    const auto now = clock::now();
    if (!o.quiet && (now - last_report > std::chrono::seconds(2) || step == total_steps)) {
      last_report = now;
      const double elapsed = std::chrono::duration<double>(now - start).count();
      const double rate = static_cast<double>(step) / std::max(elapsed, 1e-9);
      fmt::print(stderr, "t = {:.6g} / {:.6g} s ({:.0f} %), {:.3g} grain-steps/s, ETA {:.0f} s\n",
                 sim->time(), settings.duration,
                 100.0 * static_cast<double>(step) / static_cast<double>(total_steps),
                 rate * static_cast<double>(grains),
                 static_cast<double>(total_steps - step) / rate);
    }
  }
  series.write(dir.path() / "grains.pvd");
  dir.commit();
  if (!o.quiet) fmt::print(stderr, "wrote {}\n", fs::absolute(o.out).string());
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Run a DEM scene (TOML) and write grain states (CSV, VTK .vtp/.pvd), energy.csv and "
      "contacts.csv");
  run->add_option("scene", o->scene, "Scene file (TOML); see examples/")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--out", o->out, "Output folder (replaced only when the run completes)")
      ->required();
  run->add_flag("--quiet", o->quiet, "No progress lines");
  run->callback([o] { run_scene(*o); });
}

}  // namespace regolith::app
