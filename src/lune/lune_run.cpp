#include "lune/lune_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/angles.hpp"
#include "core/input_error.hpp"
#include "core/random.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/input_file.hpp"
#include "io/output_folder.hpp"
#include "io/progress_line.hpp"
#include "io/run_identity.hpp"
#include "io/run_output.hpp"
#include "io/scene.hpp"
#include "lune/bed_measures.hpp"
#include "lune/failure_watch.hpp"
#include "lune/lune_folder.hpp"
#include "lune/run_report.hpp"
#include "lune/run_state.hpp"
#include "lune/run_summary.hpp"
#include "lune/scenario.hpp"
#include "lune/settled_bed.hpp"
#include "lune/speed_profile.hpp"
#include "lune/spin_protocol.hpp"
#include "scenario/rotating_frame.hpp"
#include "sim/health_check.hpp"
#include "sim/run_loop.hpp"
#include "sim/simulation.hpp"
#include "sim/time_step.hpp"

namespace regolith::lune {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr std::size_t check_every = 50;  // steps between stage-end and lost-grain checks

class Driver {
 public:
  Driver(LuneConfig config, fs::path out, DriverOptions options, io::OutputFolder* folder)
      : c_(std::move(config)),
        out_(std::move(out)),
        o_(options),
        progress_(o_.quiet, o_.progress_interval),
        folder_(folder),
        scene_(make_scenario(c_)) {}

  void set_start(const StartBed& bed) {
    d_.lid = bed.lid;
    d_.start_half_width = bed.start_half_width;
  }

  // A new run from its first state (the scenario's packing, or the settled bed of run.settled). The
  // first checkpoint is written before the first step, so a run killed at any moment can resume.
  DriverResult start(sim::Snapshot first, bool from_settled, const std::string& resolved) {
    logs_.create(out_);
    d_.with_run = o_.with_run;
    plan_ = plan_stages(c_, d_.with_run);
    if (from_settled) {
      first.dissipated = {};  // this run's ledger starts here
      d_.settled_start = true;
      d_.lid = 0.0;
    }
    d_.run_id = io::new_run_id();
    d_.config_hash = io::content_hash(resolved);
    d_.bed_hash = io::bed_hash(first.grains);
    folder_->manifest()["run_id"] = d_.run_id;
    folder_->manifest()["config_hash"] = d_.config_hash;
    folder_->manifest()["bed_hash"] = d_.bed_hash;
    folder_->save();
    announce();
    d_.stage = 0;
    d_.started = false;
    write_checkpoint(first);
    return loop(std::move(first));
  }

  // Everything a resume checks before it runs a step: the checkpoint is this run's, of this
  // config (or of one whose edits are allowed and accepted). InputError refuses it by name.
  void prepare_resume(const io::Checkpoint& checkpoint, const std::string& where,
                      const std::string& resolved_now) {
    d_ = DriverState::from(checkpoint.attachments, where);
    const std::string folder_run = folder_->manifest().value("run_id", "");
    if (d_.run_id.empty() || d_.run_id != folder_run) {
      throw InputError(fmt::format(
          "checkpoint {}: it belongs to {}, not to this folder's run {}", where,
          d_.run_id.empty() ? "a run without an id" : "run " + d_.run_id, folder_run));
    }
    const std::string hash_now = io::content_hash(resolved_now);
    if (hash_now != d_.config_hash) {
      config_changes_ = accepted_config_changes(
          checkpoint, where, resolved_now, out_ / "config.resolved.toml", o_.accept_config_change);
      d_.config_hash = hash_now;
    }
    if (!d_.watch.empty()) {
      watch_.emplace(c_, *scene_);
      watch_->load(d_.watch);
    }
    plan_ = plan_stages(c_, d_.with_run);
    if (d_.stage > plan_.size())
      throw InputError(fmt::format("checkpoint {}: no such stage", where));
  }

  DriverResult resume(const io::Checkpoint& checkpoint, const std::string& where) {
    logs_.reopen(out_, d_);
    event(checkpoint.snapshot.steps, checkpoint.snapshot.time, "resumed",
          {{"checkpoint", fs::path(where).filename().string()}});
    if (!config_changes_.empty()) {
      event(checkpoint.snapshot.steps, checkpoint.snapshot.time, "config_changed",
            {{"changes", config_changes_}});
    }
    progress_.message(fmt::format("resuming {} at t = {:.6g} s (stage {} of {}, {})", out_.string(),
                                  checkpoint.snapshot.time, d_.stage + 1, plan_.size(),
                                  d_.stage < plan_.size() ? plan_[d_.stage].name : "done"));
    return loop(checkpoint.snapshot);
  }

 private:
  // ---- the stage loop ------------------------------------------------------------------------
  DriverResult loop(sim::Snapshot state) {
    session_start_ = clock::now();
    last_checkpoint_wall_ = 0.0;
    while (d_.stage < plan_.size()) {
      const StageSpec& st = plan_[d_.stage];
      if (!d_.started) {
        begin_stage(st, state);
      } else {
        sim_ = build(st, state.grains);
        sim_->restore(state);
        health_.emplace(d_.health_total, d_.health_scale);
      }
      if (run_stage(st) == DriverResult::stopped) return DriverResult::stopped;
      state = end_stage(st);
    }
    finish(state);
    return DriverResult::finished;
  }

  void begin_stage(const StageSpec& st, sim::Snapshot& state) {
    state::ParticleState& g = state.grains;
    if (st.flatten) {
      double top = 0.0;
      for (std::size_t i = 0; i < g.owned; ++i) {
        top = std::max(top, scene_->height(g.position[i]) + g.radius[i]);
      }
      d_.lid = top;
    }
    if (st.randomize || st.flatten) {
      RandomStream random(c_.grains.seed * 0x100000001b3ULL + 0x5eedULL + d_.stage);
      for (std::size_t i = 0; i < g.owned; ++i) {
        if (!g.fixed[i]) g.velocity[i] = st.random_speed * random.direction();
      }
    }
    if (st.kind == StageSpec::Kind::run) {
      d_.lid = 0.0;  // nothing holds the grains down
      d_.frozen_at = -1.0;
      d_.next_profile_time = state.time;

      watch_.emplace(c_, *scene_);
      watch_->start(g);
    }
    d_.time_step = choose_step(st, g);
    d_.stage_start_time = state.time;
    d_.stage_start_step = state.steps;
    d_.next_snapshot_time = state.time + c_.output.snapshot_interval;
    d_.next_checkpoint_time = state.time + c_.output.checkpoint_interval;
    sim_ = build(st, g);
    if (d_.stage > 0) {
      sim_->continue_from(state, d_.mechanical_before);
    } else if (d_.settled_start) {
      sim_->continue_from(state);
    }
    health_.emplace(sim_->state(), sim_->energy(), st.max_impact_speed);
    d_.health_total = health_->reference_total();
    d_.health_scale = health_->scale();
    d_.started = true;
    json details = {{"gravity_m_s2", st.gravity > 0.0 ? st.gravity : c_.body.surface_gravity()},
                    {"time_step_s", d_.time_step},
                    {"time_step_reason", step_reason_},
                    {"kind", stage_kind_name(st.kind)}};
    if (d_.lid > 0.0) details["lid_m"] = d_.lid;
    if (st.drag_time > 0.0) details["drag_time_s"] = st.drag_time;
    if (st.random_speed > 0.0) details["random_speed_m_s"] = st.random_speed;
    event(sim_->steps_taken(), sim_->time(), "stage_start", details);
    progress_.message(fmt::format(
        "stage {}/{} {}: g = {:.4g} m/s^2, dt = {:.4g} s ({}), ends {}", d_.stage + 1, plan_.size(),
        st.name, st.gravity > 0.0 ? st.gravity : c_.body.surface_gravity(), d_.time_step,
        step_reason_,
        st.kind == StageSpec::Kind::run
            ? fmt::format("after {:.6g} s", st.max_time)
            : fmt::format("when KE < {:.3g} J (after {:.3g} s, at most {:.3g} s)",
                          st.kinetic_threshold, st.min_time, st.max_time)));
    write_energy_row();
    if (d_.stage == 0) snapshot_output();
    flush_logs();
  }

  // The stage's loop (sim/run_loop.hpp), its order: the energy row, warnings; in the run, the
  // lost and lofted grains, the speed profile, the snapshots and the stage's length; in a
  // settling stage, whether the bed is still; then a checkpoint (and a stop) when due, and the
  // progress.
  DriverResult run_stage(const StageSpec& st) {
    const bool is_run = st.kind == StageSpec::Kind::run;
    const auto run_steps = static_cast<std::uint64_t>(std::ceil(st.max_time / d_.time_step - 1e-9));
    std::size_t warnings_seen = sim_->warnings().size();
    stage_wall_start_ = wall();
    const std::uint64_t steps_at_stage_start = sim_->steps_taken();
    auto stage_time = [this] { return sim_->time() - d_.stage_start_time; };
    sim::RunLoop loop(*sim_);
    loop.every_steps(c_.output.energy_every, [this] { write_energy_row(); });
    loop.each_step([&] {
      for (; warnings_seen < sim_->warnings().size(); ++warnings_seen) {
        event(sim_->steps_taken(), sim_->time(), "warning",
              {{"message", sim_->warnings()[warnings_seen]}});
        progress_.message("warning: " + sim_->warnings()[warnings_seen]);
      }
    });
    if (is_run) {
      loop.every_steps(check_every, [&] {
        remove_lost_grains();
        check_rise();
        const double spin = current_spin();
        const std::size_t lofted =
            watch_->check_lofting(*sim_, stage_time(), spin * c_.body.spin_unit(), spin);
        if (lofted > 0)
          event(sim_->steps_taken(), sim_->time(), "grains_lofted", {{"count", lofted}});
      });
      loop.at_times(d_.next_profile_time, c_.output.profile_interval,
                    [this] { write_speed_profile(); });
      loop.at_times(d_.next_snapshot_time, c_.output.snapshot_interval,
                    [this] { snapshot_output(); });
      loop.check([&] {
        if (sim_->steps_taken() - d_.stage_start_step < run_steps) return sim::LoopEnd::running;
        end_reason_ = "duration reached";
        return sim::LoopEnd::finished;
      });
    } else {
      loop.check_every(check_every, [&] {
        if (stage_time() < st.min_time) return sim::LoopEnd::running;
        const double ke = sim_->energy().kinetic();
        if (ke < st.kinetic_threshold) {
          end_reason_ = "kinetic energy below the threshold";
          return sim::LoopEnd::finished;
        }
        if (stage_time() < st.max_time) return sim::LoopEnd::running;
        end_reason_ = "time cap reached";
        const std::string text = fmt::format(
            "stage {} ended at its time cap {:.4g} s with kinetic energy {:.3g} J, above the "
            "threshold {:.3g} J (raise settle.max_stage_time for a quieter bed)",
            st.name, st.max_time, ke, st.kinetic_threshold);
        event(sim_->steps_taken(), sim_->time(), "warning", {{"message", text}});
        progress_.message("warning: " + text);
        return sim::LoopEnd::finished;
      });
    }
    loop.check([&] {
      const double t = sim_->time();
      const double now = wall();
      const bool stop = t >= o_.stop_at_time ||
                        (o_.stop_requested && o_.stop_requested->load()) || stop_asked_;
      if (stop || (is_run && t >= d_.next_checkpoint_time) ||
          now - last_checkpoint_wall_ >= c_.output.checkpoint_wall_interval) {
        if (is_run && t >= d_.next_checkpoint_time) {
          d_.next_checkpoint_time += c_.output.checkpoint_interval;
        }
        write_checkpoint(sim_->snapshot());
        if (stop) {
          progress_.message(fmt::format(
              "stopped at t = {:.6g} s after a checkpoint; continue with: regolith {} --resume {}",
              t, d_.with_run ? "simulate" : "settle", out_.string()));
          return sim::LoopEnd::stopped;
        }
      }
      const std::uint64_t stage_steps = sim_->steps_taken() - steps_at_stage_start;
      if (progress_.due(now)) report(st, stage_time(), stage_steps, now);
      if (o_.on_progress && now - last_callback_wall_ >= callback_interval()) {
        last_callback_wall_ = now;
        stop_asked_ = !o_.on_progress(progress_of(st, stage_time(), stage_steps, now));
      }
      return sim::LoopEnd::running;
    });
    return loop.run() == sim::LoopEnd::stopped ? DriverResult::stopped : DriverResult::finished;
  }

  sim::Snapshot end_stage(const StageSpec& st) {
    require_healthy();
    sim::Snapshot s = sim_->snapshot();
    d_.mechanical_before = sim_->energy().mechanical();
    write_energy_row();
    json details = {{"reason", end_reason_},
                    {"stage_time_s", s.time - d_.stage_start_time},
                    {"steps", s.steps - d_.stage_start_step},
                    {"kinetic_energy_j", sim_->energy().kinetic()},
                    {"wall_s", wall() - stage_wall_start_}};
    if (st.fix_floor_after) {
      details["fixed_floor_grains"] =
          scene_->fix_floor(s.grains, c_.settle.floor_layer * c_.grains.diameter_min);
    }
    if (st.tag_top_after) details["uppermost_layer_grains"] = scene_->tag_uppermost(s.grains);
    event(s.steps, s.time, "stage_end", details);
    d_.stages_done.push_back(
        {{"stage", st.name},
         {"gravity_m_s2", st.gravity > 0.0 ? st.gravity : c_.body.surface_gravity()},
         {"time_step_s", d_.time_step},
         {"steps", s.steps - d_.stage_start_step},
         {"simulated_s", s.time - d_.stage_start_time},
         {"wall_s", wall() - stage_wall_start_},
         {"end", end_reason_}});
    progress_.message(
        fmt::format("stage {} done: {} after {:.4g} s simulated, {} steps, {:.1f} s "
                    "wall",
                    st.name, end_reason_, s.time - d_.stage_start_time,
                    s.steps - d_.stage_start_step, wall() - stage_wall_start_));
    io::write_grain_csv(out_ / fmt::format("{}_grains.csv", st.name), s.grains, s.time);
    snapshot_output(&s.grains, s.time);
    const bool last_settle =
        st.kind == StageSpec::Kind::settle &&
        (d_.stage + 1 == plan_.size() || plan_[d_.stage + 1].kind != StageSpec::Kind::settle);
    if (last_settle) write_settled(s);
    ++d_.stage;
    d_.started = false;
    sim_.reset();
    spin_.reset();
    write_checkpoint(s);
    return s;
  }

  // ---- building a stage -----------------------------------------------------------------------
  double choose_step(const StageSpec& st, const state::ParticleState& g) {
    const auto& contact = st.kind == StageSpec::Kind::run ? c_.run.contact : c_.settle.contact;
    const double steps = st.kind == StageSpec::Kind::run ? c_.run.steps_per_contact : 50.0;
    const auto choice =
        sim::choose_time_step(g, contact, wall_parameters(contact), st.max_impact_speed, steps);
    step_reason_ = choice.reason;
    if (st.kind == StageSpec::Kind::run) {
      step_reason_ += c_.run.steps_per_contact == lune::RunConfig{}.steps_per_contact
                          ? "; run.steps_per_contact's default: collision outcomes within 1 % "
                            "of a step four times finer (docs/dem.md, time step)"
                          : "; run.steps_per_contact as configured";
    }
    return choice.time_step;
  }

  static contact::WallParameters wall_parameters(const contact::ContactParameters& p) {
    contact::WallParameters w;
    w.youngs_modulus = p.youngs_modulus;
    w.poisson_ratio = p.poisson_ratio;
    w.normal_stiffness = p.normal_stiffness;
    return w;
  }

  std::unique_ptr<sim::Simulation> build(const StageSpec& st, const state::ParticleState& grains) {
    const bool is_run = st.kind == StageSpec::Kind::run;
    sim::SimulationSetup setup;
    setup.grains = grains;
    setup.grains.clear_ghosts();
    setup.contact = is_run ? c_.run.contact : c_.settle.contact;
    setup.wall = wall_parameters(setup.contact);
    setup.options.time_step = d_.time_step;
    // The lattice's order is layered (a row of the floor, then the next): re-ordered along a
    // Morton curve, each thread's grains are one stretch of the lune. Every grain is followed by
    // id, never by index.
    setup.options.reorder_interval = sim::default_reorder_interval;
    // Settling at 9.81 m/s^2 loads these soft grains to about 1.5 % of a radius at rest.
    setup.options.overlap_warning = is_run ? 0.01 : 0.05;
    // At the body's gravity the grains move at most at about the escape speed (mm/s): a skin of
    // 0.04 mean diameters (1 mm) still keeps a list for hundreds of steps, and lists fewer pairs
    // that do not touch than the engine's default of 0.1 (5 s holds of the paper's lune: paired
    // wall-time ratio 0.86, 0.76-1.02, five interleaved runs). From the configured diameters,
    // not from the grains left: a run resumed after grains were lost must keep the run's own
    // skin (it sets the cells of the Morton order, and so the grains' order).
    if (is_run) setup.options.skin = 0.04 * c_.grains.mean_diameter();
    StageSetting setting;
    setting.lid = d_.lid;
    setting.start_half_width = d_.start_half_width;
    setting.stage_start_time = d_.stage_start_time;
    scenario::SpinSchedule spin;
    if (is_run) {
      spin_.emplace(protocol(), c_.body.spin_unit(), d_.stage_start_time, d_.frozen_at);
      spin = spin_->schedule();
      setting.spin = &spin;
    }
    scene_->add_walls_and_fields(st, setting, setup);
    return std::make_unique<sim::Simulation>(std::move(setup));
  }

  SpinProtocol protocol() const {
    SpinProtocol p;
    p.spin_up = c_.run.spin_up;
    p.hold = c_.run.spin;
    p.critical = c_.run.critical_spin;
    p.start = c_.run.spin_up_start;
    p.step = c_.run.spin_up_step;
    p.end = c_.run.spin_up_end;
    p.interval = c_.run.spin_up_interval;
    p.ramp = c_.run.spin_up_ramp;
    p.beyond_step = c_.run.spin_up_beyond_step;
    p.beyond_interval = c_.run.spin_up_beyond_interval;
    p.beyond_end = c_.run.spin_up_beyond_end;
    return p;
  }

  double current_spin() const { return spin_ ? spin_->spin(sim_->time()) : 0.0; }

  // The paper stops raising the spin once an uppermost-layer grain has risen one diameter.
  void check_rise() {
    if (!c_.run.spin_up || !c_.run.stop_on_rise || d_.frozen_at >= 0.0) return;
    if (!protocol().raising(sim_->time() - d_.stage_start_time)) return;
    const state::ParticleState& g = sim_->state();
    for (std::size_t i = 0; i < g.owned; ++i) {
      if (g.tag[i] != uppermost_layer) continue;
      const Vec3* start = watch_->start_position(g.id[i]);
      if (!start || scene_->height(g.position[i]) - scene_->height(*start) < 2.0 * g.radius[i])
        continue;
      spin_->freeze(sim_->time());
      d_.frozen_at = spin_->frozen_at();
      const double spin = current_spin();
      event(sim_->steps_taken(), sim_->time(), "spin_up_stopped",
            {{"grain", g.id[i]},
             {"latitude_deg", radians_to_degrees(scene_->latitude(g.position[i]))},
             {"rise_m", scene_->height(g.position[i]) - scene_->height(*start)},
             {"spin", spin},
             {"spin_over_critical", spin / c_.run.critical_spin}});
      progress_.message(fmt::format(
          "spin-up stopped at Omega = {:.4g} ({:.3f} Omega_c): grain {} at latitude {:.1f} deg "
          "rose one diameter",
          spin, spin / c_.run.critical_spin, g.id[i],
          radians_to_degrees(scene_->latitude(g.position[i]))));
      return;
    }
  }

  // Mean horizontal speed in 60 bins of 3 deg of latitude (the paper's speed profile).
  void write_speed_profile() {
    require_healthy();
    const state::ParticleState& g = sim_->state();
    const SpeedProfile profile = lune::speed_profile(*scene_, g);
    const double spin = current_spin();
    const double run_time = sim_->time() - d_.stage_start_time;
    if (watch_ && watch_->observe_profile(sim_->time(), run_time, spin, profile.mean, g)) {
      const auto& onset = watch_->onset();
      event(sim_->steps_taken(), sim_->time(), "failure_onset", onset);
      if (c_.run.spin_up && c_.run.stop_on_onset && d_.frozen_at < 0.0 &&
          protocol().raising(run_time)) {
        spin_->freeze(sim_->time());
        d_.frozen_at = spin_->frozen_at();
        event(sim_->steps_taken(), sim_->time(), "spin_up_stopped",
              {{"reason", "failure onset"},
               {"spin", current_spin()},
               {"spin_over_critical", current_spin() / c_.run.critical_spin}});
      }
      progress_.message(fmt::format(
          "failure onset at t = {:.6g} s, spin {:.3f} Omega_c: latitude {:.1f} deg moves at "
          "{:.3g} m/s (pre-spin noise {:.3g} m/s), a grain {:.3g} mm from its start",
          sim_->time(), spin / c_.run.critical_spin, onset["latitude_deg"].get<double>(),
          onset["speed_m_s"].get<double>(), onset["noise_m_s"].get<double>(),
          1e3 * onset["largest_displacement_m"].get<double>()));
    }
    logs_.profile->append(speed_profile_rows(profile, sim_->steps_taken(), sim_->time(), run_time,
                                             spin, c_.run.critical_spin));
  }

  // ---- grains leaving ---------------------------------------------------------------------------
  void remove_lost_grains() {
    const state::ParticleState& g = sim_->state();
    std::vector<std::uint8_t> leaving(g.owned, 0);
    bool any = false;
    for (std::size_t i = 0; i < g.owned; ++i) {
      if (scene_->height(g.position[i]) > c_.run.escape_height) leaving[i] = 1, any = true;
    }
    if (!any) return;
    // A grain thrown out by a blow-up (an infinite height) is not a lost grain: stop instead.
    require_healthy();
    const state::ParticleState gone = sim_->remove_grains(leaving);
    for (std::size_t i = 0; i < gone.owned; ++i) {
      const double lat = radians_to_degrees(scene_->latitude(gone.position[i]));
      logs_.lost->append(lost_grain_row(sim_->steps_taken(), sim_->time(), gone, i, lat));
      ++d_.lost;
      (lat >= 0.0 ? d_.lost_mass_north : d_.lost_mass_south) += gone.mass[i];
      event(sim_->steps_taken(), sim_->time(), "grain_lost",
            {{"id", gone.id[i]}, {"latitude_deg", lat}, {"speed_m_s", norm(gone.velocity[i])}});
    }
  }

  // ---- outputs ------------------------------------------------------------------------------
  void event(std::uint64_t step, double time, const std::string& what, json details) {
    json e = {{"step", step},
              {"time_s", time},
              {"stage", d_.stage < plan_.size() ? plan_[d_.stage].name : "done"},
              {"event", what}};
    for (auto& [key, value] : details.items()) e[key] = value;
    logs_.events->append(e.dump() + "\n");
  }

  // Before any output: a run that went non-finite or blew up stops here, with its last good
  // checkpoint kept and the diagnosis in events.jsonl.
  void require_healthy() {
    if (!health_) return;
    try {
      health_->require(sim_->state(), sim_->energy(), sim_->steps_taken());
    } catch (const sim::RunDiverged& e) {
      event(sim_->steps_taken(), sim_->time(), "diverged", {{"diagnosis", e.what()}});
      flush_logs();
      throw;
    }
  }

  void write_energy_row() {
    require_healthy();
    const std::string stage = d_.stage < plan_.size() ? plan_[d_.stage].name : "done";
    const double spin = current_spin();
    logs_.energy->append(fmt::format("{},{},{:.9g},{:.6g},{}\n", sim_->steps_taken(), stage,
                                     spin, spin / c_.run.critical_spin,
                                     io::energy_csv_row(sim_->energy())));
  }

  // What is not appended row by row is written whole at checkpoints, stage ends and the end:
  // the lofted and landed grains (at most one row per grain each) and grains.pvd (from
  // snapshots.csv).
  void flush_logs() {
    if (watch_) {
      io::write_file_atomically(
          out_ / "lofted_grains.csv",
          std::string(FailureWatch::lofted_header()) + "\n" + watch_->lofted_rows());
      io::write_file_atomically(out_ / "landed_grains.csv",
                                "step,time_s,run_time_s,id,latitude_deg\n" + watch_->landed_rows());
    }
    io::PvdSeries series;
    std::istringstream lines(io::read_input_file(out_ / "snapshots.csv", "snapshot list"));
    std::string row;
    std::getline(lines, row);  // the header
    while (std::getline(lines, row)) {
      const auto comma = row.find(',');
      if (comma == std::string::npos) continue;
      series.add(std::stod(row.substr(0, comma)), row.substr(comma + 1));
    }
    series.write(out_ / "grains.pvd");
  }

  void snapshot_output(const state::ParticleState* grains = nullptr, double time = -1.0) {
    if (!grains) require_healthy();
    const state::ParticleState& g = grains ? *grains : sim_->state();
    if (time < 0.0) time = sim_->time();
    io::GrainScalar latitude{"latitude_deg", {}};
    for (std::size_t i = 0; i < g.owned; ++i) {
      latitude.values.push_back(radians_to_degrees(scene_->latitude(g.position[i])));
    }
    const std::string name = fmt::format("snapshots/grains_{:06d}.vtp", d_.snapshot_index++);
    fs::create_directories(out_ / "snapshots");
    io::write_grain_vtp(out_ / name, g, {latitude});
    logs_.snapshots->append(fmt::format("{:.17g},{}\n", time, name));
  }

  void write_checkpoint(const sim::Snapshot& s) {
    if (auto bad = sim::nonfinite_grain(s.grains)) {
      throw sim::RunDiverged(fmt::format("the run diverged at step {}, t = {:.9g} s: {}", s.steps,
                                         s.time, *bad));
    }
    flush_logs();
    logs_.sync_into(d_);
    const double now = wall();
    DriverState saved = d_;
    saved.wall_seconds = d_.wall_seconds + now;
    saved.watch = watch_ ? watch_->save() : std::string();
    const io::Attachments attachments{{"driver", json(saved).dump()},
                                      {"config", resolved_toml(c_)}};
    const fs::path dir = out_ / "checkpoints";
    fs::create_directories(dir);
    io::write_checkpoint(dir / fmt::format("checkpoint_{:012d}.ckpt", s.steps), s, attachments);
    last_checkpoint_wall_ = now;
    // The older ones go only once the new one is safely written.
    keep_newest_checkpoints(dir, c_.output.keep_checkpoints);
  }

  void write_settled(const sim::Snapshot& s) {
    io::write_checkpoint(out_ / "settled.ckpt", s, {{"config", resolved_toml(c_)}});
    io::write_grain_csv(out_ / "settled_grains.csv", s.grains, s.time);
    const BedMeasures bed = measure_bed(*scene_, s.grains, c_.grains.diameter_max);
    d_.settled = bed_json(bed);
    progress_.message(fmt::format(
        "settled: layer {:.4g} m thick, packing {:.3f}, top flat within {:.3g} m, deepest wall "
        "overlap {:.3g} m, {} grains outside",
        bed.thickness, bed.packing, bed.surface_range, bed.max_wall_overlap, bed.outside));
  }

  void finish(const sim::Snapshot& s) {
    io::write_grain_csv(out_ / "final_grains.csv", s.grains, s.time);
    const double total_wall = d_.wall_seconds + wall();
    json summary = {{"scenario", scene_->kind()},
                    {"grains", c_.grains.count},
                    {"grains_now", s.grains.owned},
                    {"surface_gravity_m_s2", c_.body.surface_gravity()},
                    {"spin_unit_rad_s", c_.body.spin_unit()},
                    {"bond_number", c_.run.bond},
                    {"simulated_s", s.time},
                    {"steps", s.steps},
                    {"wall_s", total_wall},
                    {"grains_lost", d_.lost},
                    {"mass_lost_kg", d_.lost_mass_north + d_.lost_mass_south},
                    {"mass_lost_north_kg", d_.lost_mass_north},
                    {"mass_lost_south_kg", d_.lost_mass_south},
                    {"stages", d_.stages_done}};
    scene_->describe(summary);
    if (!d_.settled.is_null()) summary["settled"] = d_.settled;
    summary["final"] = bed_json(measure_bed(*scene_, s.grains, c_.grains.diameter_max));
    if (watch_) summary["failure"] = watch_->summary(s.grains, c_.output.profile_interval);

    summary["critical_spin"] = c_.run.critical_spin;
    summary["spin_up_frozen_at_run_time_s"] = d_.frozen_at;
    for (const auto& stage : d_.stages_done) {
      if (stage["stage"] == "run" && stage["simulated_s"].get<double>() > 0.0) {
        summary["run_wall_s_per_simulated_s"] =
            stage["wall_s"].get<double>() / stage["simulated_s"].get<double>();
      }
    }
    // summary.json says the run has finished: it comes after every other output, and the
    // manifest's completion mark after it.
    flush_logs();
    io::write_file_atomically(out_ / "stages.csv", stages_csv(d_.stages_done));
    io::write_file_atomically(out_ / "summary.json", summary.dump(2) + "\n");
    folder_->complete();
    progress_.message(fmt::format("done: {:.6g} s simulated in {:.1f} s wall; outputs in {}",
                                  s.time, total_wall, out_.string()));
  }

  // ---- start-up -----------------------------------------------------------------------------
  void announce() {
    if (auto text = euler_force_warning(c_)) {
      progress_.message("warning: " + *text);
      warnings_at_start_.push_back(*text);
    }
    progress_.message(scene_->describe());
    progress_.message(describe_body_and_run(c_));
    for (const auto& text : warnings_at_start_) event(0, 0.0, "warning", {{"message", text}});
    json start = {{"scenario", scene_->kind()},
                  {"grains", c_.grains.count},
                  {"surface_gravity_m_s2", c_.body.surface_gravity()},
                  {"bond_number", c_.run.bond},
                  {"critical_spin", c_.run.critical_spin},
                  {"tensile_strength_pa", c_.run.contact.tensile_strength},
                  {"stages", plan_.size()}};
    scene_->describe(start);
    event(0, 0.0, "start", start);
  }

  double callback_interval() const {
    return o_.progress_interval > 0.0 ? o_.progress_interval : 2.0;
  }

  LuneProgress progress_of(const StageSpec& st, double stage_time, std::uint64_t stage_steps,
                           double now) const {
    LuneProgress p;
    p.stage = st.name;
    p.stage_index = d_.stage;
    p.stages = plan_.size();
    p.time_s = sim_->time();
    p.stage_time_s = stage_time;
    p.stage_max_s = st.max_time;
    p.spin_over_critical = current_spin() / c_.run.critical_spin;
    p.lost = d_.lost;
    p.steps_per_s = static_cast<double>(stage_steps) / std::max(now - stage_wall_start_, 1e-9);
    p.eta_s =
        io::eta_seconds(std::max(0.0, st.max_time - stage_time) / d_.time_step, p.steps_per_s);
    return p;
  }

  void report(const StageSpec& st, double stage_time, std::uint64_t stage_steps, double now) {
    progress_.line(now, progress_text(progress_of(st, stage_time, stage_steps, now),
                                      st.kind != StageSpec::Kind::run));
  }

  using clock = std::chrono::steady_clock;
  double wall() const {
    return std::chrono::duration<double>(clock::now() - session_start_).count();
  }

  LuneConfig c_;
  fs::path out_;
  DriverOptions o_;
  io::ProgressLine progress_;
  std::vector<StageSpec> plan_;
  DriverState d_;
  std::unique_ptr<sim::Simulation> sim_;
  std::string step_reason_;
  std::string end_reason_;
  clock::time_point session_start_ = clock::now();
  double last_checkpoint_wall_ = 0.0;
  double last_callback_wall_ = 0.0;
  bool stop_asked_ = false;  // the progress callback asked to stop
  double stage_wall_start_ = 0.0;
  io::OutputFolder* folder_;
  RunLogs logs_;
  std::optional<sim::HealthCheck> health_;
  std::vector<std::string> config_changes_;
  std::vector<std::string> warnings_at_start_;
  std::unique_ptr<Scenario> scene_;  // reads c_: declared after it
  std::optional<LiveSpin> spin_;
  std::optional<FailureWatch> watch_;
};

}  // namespace

DriverResult start_lune_run(const LuneConfig& config, const fs::path& out,
                            const DriverOptions& options) {
  // The run uses the config as read back from its resolved file, so a resume (which reads that
  // file) rebuilds exactly the same stages.
  const std::string resolved = resolved_toml(config);
  LuneConfig exact = parse_lune_config(resolved, config.source, config.base_directory);
  exact.run.settled = config.run.settled;
  if (plan_stages(exact, options.with_run).empty()) {
    throw InputError(fmt::format(
        "{}: nothing to do: {}", config.source,
        config.run.settled.empty() ? "run.enabled = false"
                                   : "run.settled names a settled bed, so there is nothing to "
                                     "settle (use regolith simulate)"));
  }
  // Every input is read and checked before the folder is touched.
  sim::Snapshot first;
  StartBed start;
  const bool from_settled = !exact.run.settled.empty();
  if (from_settled) {
    first = load_settled_bed(exact);
  } else {
    start = make_scenario(exact)->initial_bed();
    first.grains = std::move(start.grains);
  }
  // A run killed before its first checkpoint computed nothing worth keeping: a fresh start into
  // its folder is allowed without --overwrite.
  const bool restartable = restartable_output(out, exact.scenario);
  io::OutputFolder folder =
      io::OutputFolder::claim(out, exact.scenario, options.overwrite || restartable);
  if (options.overwrite || restartable) folder.remove_recorded_files();
  for (const auto& name : lune_output_names()) folder.manifest()["files"].push_back(name);
  folder.save();
  io::write_file_atomically(folder.path() / "config.resolved.toml", resolved);
  if (options.on_folder_ready) options.on_folder_ready(folder.path());
  Driver driver(std::move(exact), folder.path(), options, &folder);
  if (!from_settled) driver.set_start(start);
  return driver.start(std::move(first), from_settled, resolved);
}

DriverResult resume_lune_run(const fs::path& out, const DriverOptions& options) {
  io::OutputFolder folder = io::OutputFolder::reopen(out, run_kind(out));
  const fs::path config_file = folder.path() / "config.resolved.toml";
  if (folder.manifest().value("complete", false) || fs::exists(folder.path() / "summary.json")) {
    throw InputError(
        fmt::format("--resume {}: that run has finished (summary.json is written)", out.string()));
  }
  const std::string resolved_now = io::read_input_file(config_file, "--resume: the run's config");
  LuneConfig config = load_lune_config(config_file);
  if (config.scenario != folder.manifest().value("kind", "")) {
    throw InputError(fmt::format("{}: scenario = \"{}\", but the folder holds a {} run",
                                 config_file.string(), config.scenario,
                                 folder.manifest().value("kind", "")));
  }
  for (const fs::path& dir :
       {folder.path(), folder.path() / "checkpoints", folder.path() / "snapshots"}) {
    io::remove_stale_temporaries(dir);
  }
  std::vector<std::string> refusals;
  for (const auto& file : checkpoints_newest_first(folder.path() / "checkpoints")) {
    // Any fault of a checkpoint (not a regular file, truncated, corrupted, another run's, a
    // config edited since) refuses that one by name; an older one may do.
    io::Checkpoint checkpoint;
    auto driver = std::make_unique<Driver>(config, folder.path(), options, &folder);
    try {
      io::require_regular_file(file, "checkpoint");
      checkpoint = io::read_checkpoint_file(file);
      driver->prepare_resume(checkpoint, file.string(), resolved_now);
    } catch (const std::exception& e) {
      refusals.push_back(e.what());
      fmt::print(stderr, "regolith: refusing {}\n", e.what());
      continue;
    }
    if (options.on_folder_ready) {
      folder.record("run.json");  // a folder an earlier version started does not list it yet
      options.on_folder_ready(folder.path());
    }
    return driver->resume(checkpoint, file.string());
  }
  throw InputError(fmt::format(
      "--resume {}: no usable checkpoint in {}/checkpoints{}", out.string(), out.string(),
      refusals.empty() ? " (the run stopped before its first one: start it again with CONFIG "
                         "--out, which needs no --overwrite for such a folder)"
                       : fmt::format(" ({})", refusals.back())));
}

}  // namespace regolith::lune
