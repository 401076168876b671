// regolith.Simulation: the DEM engine from Python, built from a scene file (the one `regolith
// run` reads, so a scene gives the same bits either way), stepped, inspected and snapshotted;
// and regolith.run_lune, a lune run as `regolith simulate` makes it.

#include "engine_bindings.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>

#include "core/input_error.hpp"
#include "io/checkpoint.hpp"
#include "io/run_identity.hpp"
#include "io/scene.hpp"
#include "lune/lune_config.hpp"
#include "lune/lune_run.hpp"
#include "sim/health_check.hpp"
#include "sim/simulation.hpp"

namespace py = pybind11;

namespace regolith {

namespace {

class PySimulation {
 public:
  explicit PySimulation(const std::string& scene_path) {
    io::Scene scene = io::load_scene(scene_path);
    run_ = scene.run;
    scene_path_ = std::filesystem::absolute(scene_path).string();
    identity_ = io::scene_identity(scene_path, scene.setup.grains);
    sim_ = std::make_unique<sim::Simulation>(std::move(scene.setup));
  }

  void step(long long n) {
    if (n < 0) throw InputError("step(n): n must be >= 0");
    require_no_views("step");
    py::gil_scoped_release unlocked;
    sim_->run(static_cast<std::size_t>(n));
    require_finite();
  }

  // Steps to `until` [s] (the scene's duration when None), as `regolith run` counts them; the
  // callback, if any, is called with this object every `every` steps and may return False to
  // stop early. Returns the steps taken.
  long long run(std::optional<double> until, const std::function<py::object(PySimulation&)>& callback,
                long long every) {
    const double end = until.value_or(run_.duration);
    if (!std::isfinite(end)) throw InputError("run(until): until must be a finite time [s]");
    if (every < 1) throw InputError("run(every): every must be >= 1 step");
    const double dt = sim_->time_step();
    const auto last = static_cast<long long>(std::ceil(end / dt - 1e-9));
    long long taken = 0;
    while (static_cast<long long>(sim_->steps_taken()) < last) {
      const long long chunk = std::min<long long>(
          callback ? every : last, last - static_cast<long long>(sim_->steps_taken()));
      step(chunk);
      taken += chunk;
      if (callback) {
        py::object answer = callback(*this);
        if (!answer.is_none() && !answer.cast<bool>()) break;
      }
    }
    return taken;
  }

  // The owned grains in id order (the engine keeps them in its own, spatial order).
  std::vector<std::size_t> id_order() const {
    const state::ParticleState& s = sim_->state();
    std::vector<std::size_t> order(s.owned);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
    return order;
  }

  py::array_t<double> vectors(const std::vector<Vec3>& column) const {
    const auto order = id_order();
    py::array_t<double> a({order.size(), std::size_t{3}});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Vec3& x = column[order[k]];
      v(k, 0) = x.x;
      v(k, 1) = x.y;
      v(k, 2) = x.z;
    }
    return a;
  }
  template <class T, class Out = T>
  py::array_t<Out> scalars(const std::vector<T>& column) const {
    const auto order = id_order();
    py::array_t<Out> a(order.size());
    auto v = a.template mutable_unchecked<1>();
    for (std::size_t k = 0; k < order.size(); ++k) v(k) = static_cast<Out>(column[order[k]]);
    return a;
  }

  // Sets velocities or spins (N, 3) in id order; fixed grains keep theirs, as the engine does.
  void set_vectors(std::vector<Vec3>& column, const py::array_t<double>& values, const char* what) {
    const auto order = id_order();
    if (values.ndim() != 2 || values.shape(0) != static_cast<py::ssize_t>(order.size()) ||
        values.shape(1) != 3)
      throw py::value_error(std::string(what) + " must have shape (" +
                            std::to_string(order.size()) + ", 3)");
    auto v = values.unchecked<2>();
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Vec3 x{v(k, 0), v(k, 1), v(k, 2)};
      if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
        throw py::value_error(std::string(what) + ": every entry must be finite");
      if (!sim_->state().fixed[order[k]]) column[order[k]] = x;
    }
  }

  py::dict energy() const {
    const sim::EnergyLedger e = sim_->energy();
    py::dict d;
    d["time"] = e.time;
    sim::for_each_ledger_entry(e, [&](const char* name, double v) { d[name] = v; });
    d["kinetic"] = e.kinetic();
    d["mechanical"] = e.mechanical();
    d["total"] = e.total();
    return d;
  }

  // Read-only arrays over the engine's own columns, in its order (no copy). Stepping may reorder
  // or reallocate those columns, so the engine refuses to change while any of them is alive.
  py::dict views(const py::object& self) {
    const state::ParticleState& s = sim_->state();
    const std::size_t n = s.owned;
    py::dict d;
    auto keep = [&](const char* name, py::array a) {
      a.attr("setflags")(py::arg("write") = false);
      views_.append(py::weakref(a));
      d[name] = a;
    };
    auto vectors = [&](const char* name, const std::vector<Vec3>& c) {
      static_assert(sizeof(Vec3) == 3 * sizeof(double));
      // (An empty column may have no storage at all: an empty array then, owning nothing.)
      keep(name, n == 0 ? py::array_t<double>(std::vector<py::ssize_t>{0, 3})
                        : py::array_t<double>({n, std::size_t{3}}, {sizeof(Vec3), sizeof(double)},
                                              &c.data()->x, self));
    };
    auto scalars = [&](const char* name, const auto& c) {
      using T = typename std::decay_t<decltype(c)>::value_type;
      keep(name, n == 0 ? py::array_t<T>(std::size_t{0})
                        : py::array_t<T>({n}, {sizeof(T)}, c.data(), self));
    };
    scalars("ids", s.id);
    vectors("positions", s.position);
    vectors("velocities", s.velocity);
    vectors("angular_velocities", s.angular_velocity);
    vectors("forces", s.force);
    vectors("torques", s.torque);
    scalars("radii", s.radius);
    scalars("masses", s.mass);
    return d;
  }

  // The engine changes only when no view of it is alive (they would read moved memory).
  void require_no_views(const char* what) {
    py::list alive;
    for (const py::handle w : views_) {
      if (!w.cast<py::weakref>()().is_none()) alive.append(w);
    }
    views_ = alive;
    if (!alive.empty()) {
      throw std::runtime_error(std::string(what) + ": " + std::to_string(alive.size()) +
                               " array(s) from views() are still alive; del them (or copy "
                               "what you need) first");
    }
  }

  void save_checkpoint(const std::string& path) const {
    io::write_checkpoint(path, sim_->snapshot(),
                         {{"scene", scene_path_}, {"scene_identity", identity_}});
  }

  sim::Simulation& engine() { return *sim_; }
  const sim::Simulation& engine() const { return *sim_; }
  const io::RunSettings& settings() const { return run_; }

 private:
  void require_finite() const {
    if (const auto bad = sim::nonfinite_grain(sim_->state()))
      throw sim::RunDiverged(*bad + " at step " + std::to_string(sim_->steps_taken()));
  }

  io::RunSettings run_;
  std::string scene_path_;
  std::string identity_;
  py::list views_;  // weak references to the arrays views() handed out
  std::unique_ptr<sim::Simulation> sim_;
};

}  // namespace

void bind_engine(py::module_& m) {
  py::register_exception<sim::RunDiverged>(m, "RunDiverged", PyExc_RuntimeError);
  py::class_<sim::Snapshot>(m, "Snapshot",
                            "Everything that evolves in a run: restore() continues it bit for bit");

  py::class_<PySimulation>(m, "Simulation", R"(The DEM engine, built from a scene file.

Simulation(scene_path): the scene `regolith run` reads (TOML: grains, contact law, walls,
gravity, time step; docs/dem.md), so a scene stepped here gives the CLI's bits. The array
properties are copies in grain-id order; views() gives the engine's memory itself, read-only, in
its own (spatial) order. SI units throughout.
regolith.write_scene() writes a scene from numpy arrays.)")
      .def(py::init<const std::string&>(), py::arg("scene_path"))
      .def("step", &PySimulation::step, py::arg("n") = 1,
           "Advance n steps (the GIL released); RunDiverged if a grain goes non-finite")
      .def("run", &PySimulation::run, py::arg("until") = py::none(), py::arg("callback") = nullptr,
           py::arg("every") = 1000,
           "Step to `until` [s] (default: the scene's run.duration), as `regolith run` counts the "
           "steps; callback(sim) every `every` steps, False from it stops. Returns steps taken.")
      .def_property_readonly(
          "time", [](const PySimulation& s) { return s.engine().time(); }, "Simulated time [s]")
      .def_property_readonly(
          "time_step", [](const PySimulation& s) { return s.engine().time_step(); },
          "Time step [s]")
      .def_property_readonly(
          "time_step_reason", [](const PySimulation& s) { return s.settings().time_step_reason; },
          "How the time step was chosen")
      .def_property_readonly(
          "duration", [](const PySimulation& s) { return s.settings().duration; },
          "The scene's run.duration [s]")
      .def_property_readonly(
          "steps", [](const PySimulation& s) { return s.engine().steps_taken(); }, "Steps taken")
      .def_property_readonly(
          "threads", [](const PySimulation& s) { return s.engine().threads(); },
          "Threads of the engine's team now")
      .def_property_readonly("grain_count",
                             [](const PySimulation& s) { return s.engine().state().owned; })
      .def_property_readonly(
          "ids",
          [](const PySimulation& s) { return s.scalars<std::uint64_t>(s.engine().state().id); },
          "(N,) grain ids, ascending: the order of every array here")
      .def_property_readonly(
          "positions", [](const PySimulation& s) { return s.vectors(s.engine().state().position); },
          "(N, 3) [m]")
      .def_property(
          "velocities",
          [](const PySimulation& s) { return s.vectors(s.engine().state().velocity); },
          [](PySimulation& s, const py::array_t<double>& v) {
            s.set_vectors(s.engine().mutable_state().velocity, v, "velocities");
          },
          "(N, 3) [m/s]; settable (fixed grains keep theirs)")
      .def_property(
          "angular_velocities",
          [](const PySimulation& s) { return s.vectors(s.engine().state().angular_velocity); },
          [](PySimulation& s, const py::array_t<double>& v) {
            s.set_vectors(s.engine().mutable_state().angular_velocity, v, "angular_velocities");
          },
          "(N, 3) [rad/s]; settable (fixed grains keep theirs)")
      .def_property_readonly(
          "forces", [](const PySimulation& s) { return s.vectors(s.engine().state().force); },
          "(N, 3) of the last step [N]")
      .def_property_readonly(
          "torques", [](const PySimulation& s) { return s.vectors(s.engine().state().torque); },
          "(N, 3) of the last step [N m]")
      .def_property_readonly(
          "radii", [](const PySimulation& s) { return s.scalars(s.engine().state().radius); },
          "(N,) [m]")
      .def_property_readonly(
          "masses", [](const PySimulation& s) { return s.scalars(s.engine().state().mass); },
          "(N,) [kg]")
      .def_property_readonly(
          "fixed",
          [](const PySimulation& s) {
            return s.scalars<std::uint8_t, bool>(s.engine().state().fixed);
          },
          "(N,) held in place")
      .def("energy", &PySimulation::energy,
           "The energy ledger [J]: kinetic and stored terms, what each dissipation took, total")
      .def(
          "snapshot", [](const PySimulation& s) { return s.engine().snapshot(); },
          "The state to restore() later (the same scene's Simulation)")
      .def(
          "restore",
          [](PySimulation& s, const sim::Snapshot& snap) {
            s.require_no_views("restore");
            s.engine().restore(snap);
          },
          py::arg("snapshot"), "Continue from a snapshot, bit for bit")
      .def("save_checkpoint", &PySimulation::save_checkpoint, py::arg("path"),
           "Write the snapshot to a checkpoint file (atomically), naming this scene: "
           "`regolith run SCENE --from PATH --out DIR` continues it to run.duration")
      .def(
          "load_checkpoint",
          [](PySimulation& s, const std::string& path) {
            s.require_no_views("load_checkpoint");
            s.engine().restore(io::read_checkpoint(path));
          },
          py::arg("path"), "Continue from a checkpoint file save_checkpoint wrote")
      .def(
          "views", [](py::object self) { return self.cast<PySimulation&>().views(self); },
          R"(Read-only arrays over the engine's own memory, no copy: ids, positions [m],
velocities [m/s], angular_velocities [rad/s], forces [N], torques [N m], radii [m], masses [kg],
in the engine's order (spatial; `ids` says which grain each row is). step(), run(), restore()
and load_checkpoint() refuse while any of them is alive: del them or copy first.)");

  m.def("run_lune", [](const std::string& target, bool resume, bool settle_only,
                        const std::string& out, bool quiet,
                        const std::function<py::object(py::dict)>& progress,
                        double progress_interval) {
          lune::DriverOptions options;
          options.with_run = !settle_only;
          options.quiet = quiet;
          if (!(progress_interval >= 0.0) || !std::isfinite(progress_interval))
            throw InputError("progress_interval must be >= 0 [s] of wall clock");
          options.progress_interval = progress_interval;
          // The callback runs with the GIL, between steps; an exception in it stops the run with
          // a checkpoint and is raised once the run has returned.
          std::exception_ptr raised;
          if (progress) {
            options.on_progress = [&](const lune::LuneProgress& p) {
              py::gil_scoped_acquire locked;
              try {
                py::dict d;
                d["stage"] = p.stage;
                d["stage_index"] = p.stage_index;
                d["stages"] = p.stages;
                d["time_s"] = p.time_s;
                d["stage_time_s"] = p.stage_time_s;
                d["stage_max_s"] = p.stage_max_s;
                d["spin_over_critical"] = p.spin_over_critical;
                d["lost"] = p.lost;
                d["steps_per_s"] = p.steps_per_s;
                d["eta_s"] = p.eta_s;
                py::object answer = progress(d);
                return answer.is_none() || answer.cast<bool>();
              } catch (...) {
                raised = std::current_exception();
                return false;
              }
            };
          }
          lune::DriverResult result;
          if (resume) {
            if (!out.empty()) throw InputError("run_lune(resume=True) takes the run's folder as target, no out");
            py::gil_scoped_release unlocked;
            result = lune::resume_lune_run(target, options);
          } else {
            if (out.empty())
              throw InputError("run_lune(config, out=FOLDER): give the output folder");
            const lune::LuneConfig config = lune::load_lune_config(target);
            lune::check_new_output(out, false, config.scenario);
            py::gil_scoped_release unlocked;
            result = lune::start_lune_run(config, out, options);
          }
          if (raised) std::rethrow_exception(raised);
          return std::string(result == lune::DriverResult::stopped ? "stopped" : "finished");
        },
        py::arg("target"), py::arg("resume") = false, py::arg("settle_only") = false,
        py::arg("out") = "", py::arg("quiet") = true, py::arg("progress") = nullptr,
        py::arg("progress_interval") = 0.0,
        R"(A lune run as `regolith simulate` (or `settle` with settle_only) makes it.

run_lune(config_path, out=FOLDER) starts one; run_lune(FOLDER, resume=True) continues it from
its last checkpoint. Returns "finished" or "stopped". Progress lines go to stderr unless quiet;
progress(dict) is called every progress_interval s of wall clock (2 s when 0) with stage,
stage_index, stages, time_s, stage_time_s, stage_max_s, spin_over_critical, lost, steps_per_s,
eta_s; returning False checkpoints and stops the run (resume it later).)");
}

}  // namespace regolith
