#pragma once

#include <string>
#include <vector>

#include "lune/lune_config.hpp"

// The protocol of a lune run as a list of stages: the paper's settling (falling stages under
// decreasing uniform gravities with the side walls closing and the lid flattening the top, then
// relaxation stages, the last at the exact shell gravity), then the run at spin.

namespace regolith::lune {

struct StageSpec {
  enum class Kind { settle, run };
  std::string name;
  Kind kind = Kind::settle;
  double gravity = 0.0;      ///< [m/s^2] uniform gravity; 0: the exact shell gravity
  bool close_walls = false;  ///< the side walls close in from outside at the start
  bool flatten = false;      ///< lower the lid onto the highest grain, re-randomise velocities
  bool randomize = false;    ///< random velocities at the start
  bool fix_floor_after = false;
  bool tag_top_after = false;
  double drag_time = 0.0;          ///< [s] Stokes drag relaxation time; 0: no drag
  double random_speed = 0.0;       ///< [m/s]
  double min_time = 0.0;           ///< [s]
  double max_time = 0.0;           ///< [s] (the run's duration)
  double kinetic_threshold = 0.0;  ///< [J] a settle stage ends below it
  double max_impact_speed = 0.0;   ///< [m/s] for the automatic time step
};

/// [s] small-oscillation period of a mean contact carrying the weight of the layer at gravity g
/// (Hertz with the settling contact law): the time unit of the relaxation stages.
double rest_contact_period(const LuneConfig& config, double gravity);

/// The stages of `config`: the settling (unless run.settled names a settled bed) and, when
/// run.enabled and `with_run`, the run.
std::vector<StageSpec> plan_stages(const LuneConfig& config, bool with_run);

/// "settle" or "run".
std::string stage_kind_name(StageSpec::Kind kind);

}  // namespace regolith::lune
