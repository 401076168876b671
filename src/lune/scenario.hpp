#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/vec3.hpp"
#include "lune/lune_config.hpp"
#include "lune/stage_plan.hpp"
#include "scenario/rotating_frame.hpp"
#include "sim/simulation.hpp"
#include "state/particle_state.hpp"

// What a scenario (a body and its regolith) supplies to the one driver that carries any scenario
// through the settling, spin-up and hold protocol (lune_run.hpp): its packing, the walls and
// fields of each stage, the surface coordinates its diagnostics and bed measures read (latitude,
// height, the horizontal and upward speeds, the side walls' clearance, the bed's volume). The
// driver does everything else: the stages' order and lengths, the time steps, the logs, snapshots,
// checkpoints and resume, the failure watch, the lost grains, the summary.
//
// Two scenarios exist (`scenario` in the run's config): "lune", the paper's lune mapped to a box
// (lune_scenario.hpp), and "sphere", the whole body in Cartesian coordinates about its centre
// (sphere_scenario.hpp). docs/extending.md gives the recipe for a third.

namespace regolith::lune {

/// Grain tags (ParticleState::tag) every scenario uses.
enum GrainTag : std::uint8_t { bulk = 0, floor_layer = 1, uppermost_layer = 2 };

/// The grains a run settles from, at rest, and what holds them at the start.
struct StartBed {
  state::ParticleState grains;
  double lid = 0.0;               ///< [m] height of the lid above the core's surface (0: none)
  double start_half_width = 0.0;  ///< [m] where closing side walls start (0: no side walls)
};

/// What a stage's walls and fields depend on besides the stage itself.
struct StageSetting {
  double lid = 0.0;               ///< [m] the lid's height above the core's surface; 0: none
  double start_half_width = 0.0;  ///< [m] closing side walls start here (StartBed)
  double stage_start_time = 0.0;  ///< [s]
  /// The body's spin in rad/s (the run's stage); nullptr: the body does not spin (settling).
  const scenario::SpinSchedule* spin = nullptr;
};

/// The state a lofted grain's orbit is computed from: its position from the body's centre and
/// its inertial velocity, in any frame (only lengths and a cross product are taken).
struct OrbitState {
  Vec3 position;          ///< [m] from the body's centre
  Vec3 velocity;          ///< [m/s] inertial: v + omega x r
  double radius = 0.0;    ///< [m] |position|
  double latitude = 0.0;  ///< [rad]
};

class Scenario {
 public:
  virtual ~Scenario() = default;

  /// The output folder's kind and the config's `scenario` name ("lune", "sphere").
  virtual std::string kind() const = 0;
  /// The scenario in one line, for the terminal.
  virtual std::string describe() const = 0;
  /// Its own entries of summary.json and of the "start" event.
  virtual void describe(nlohmann::json& summary) const = 0;

  /// The grains to settle from (ids 0..count-1), at rest.
  virtual StartBed initial_bed() const = 0;
  /// The walls and fields of `stage` (the drag, the gravity, the lid, the spinning frame), in
  /// the order their forces are summed.
  virtual void add_walls_and_fields(const StageSpec& stage, const StageSetting& setting,
                                    sim::SimulationSetup& setup) const = 0;

  // The surface coordinates of a point x [m] (a grain's centre) and a velocity v [m/s] there.
  virtual double latitude(const Vec3& x) const = 0;  ///< [rad] about the spin axis
  virtual double height(const Vec3& x) const = 0;    ///< [m] above the core's surface
  virtual double upward_speed(const Vec3& x, const Vec3& v) const = 0;      ///< [m/s], radial
  virtual double horizontal_speed(const Vec3& x, const Vec3& v) const = 0;  ///< [m/s]
  /// [m] from x to the nearest side wall (+inf for a scenario without side walls).
  virtual double side_clearance(const Vec3& x) const = 0;
  /// The orbit state of a grain at x moving at v in the frame spinning at omega [rad/s].
  virtual OrbitState orbit_state(const Vec3& x, const Vec3& v, double omega) const = 0;

  /// Fixes the grains whose bottom is within `tolerance` [m] of the core (the rough floor) and
  /// tags them floor_layer; returns how many.
  virtual std::size_t fix_floor(state::ParticleState& grains, double tolerance) const = 0;
  /// Tags uppermost_layer the free grains no other free grain covers from above; how many.
  virtual std::size_t tag_uppermost(state::ParticleState& grains) const = 0;
  /// [m^3] the bed's volume between the heights lo and hi above the core, |latitude| below
  /// max_latitude [rad] (bed_measures.hpp's packing).
  virtual double band_volume(double lo, double hi, double max_latitude) const = 0;
};

/// The names `scenario` may take in a config.
const std::vector<std::string>& scenario_names();

/// The scenario `config.scenario` names, reading its geometry from `config` (kept by reference:
/// it must outlive the scenario).
std::unique_ptr<Scenario> make_scenario(const LuneConfig& config);

}  // namespace regolith::lune
