#include "lune/lune_scenario.hpp"

#include <cmath>

#include "core/angles.hpp"
#include "dynamics/stokes_drag.hpp"
#include "lune/lune_packing.hpp"
#include "lune/run_report.hpp"
#include "scenario/shell_gravity.hpp"

namespace regolith::lune {

std::string LuneScenario::describe() const { return describe_lune(c_); }

void LuneScenario::describe(nlohmann::json& summary) const {
  summary["width_angle_deg"] = radians_to_degrees(c_.width_angle);
}

StartBed LuneScenario::initial_bed() const {
  Lattice lattice = initial_lattice(c_);
  StartBed bed;
  bed.grains = std::move(lattice.grains);
  bed.lid = lattice.top + c_.grains.diameter_max;
  bed.start_half_width = lattice.start_half_width;
  return bed;
}

void LuneScenario::add_walls_and_fields(const StageSpec& st, const StageSetting& at,
                                        sim::SimulationSetup& setup) const {
  setup.walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  scenario::WallClosing closing;
  if (st.close_walls) closing = {at.start_half_width, at.stage_start_time, c_.settle.closing_time};
  // Both side walls as one wall of two faces (+ then -): the same forces, in the same order,
  // as two walls, from half the trigonometry.
  setup.walls.push_back(std::make_unique<scenario::LuneSideWall>(
      lune_, scenario::LuneSideWall::BothSides{}, closing));
  if (at.lid > 0.0) {
    setup.walls.push_back(
        std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, at.lid}, Vec3{0, 0, -1}));
  }
  if (st.gravity > 0.0) {
    setup.fields.push_back(std::make_unique<dynamics::UniformGravity>(Vec3{0, 0, -st.gravity}));
  } else {
    setup.fields.push_back(std::make_unique<scenario::ShellGravityField>(c_.body.shell()));
  }
  if (st.drag_time > 0.0)
    setup.fields.push_back(std::make_unique<dynamics::StokesDrag>(st.drag_time));
  if (at.spin) {
    const scenario::RotatingFrameOptions frame{c_.body.core_radius, c_.run.centrifugal,
                                               c_.run.coriolis, c_.run.euler};
    setup.fields.push_back(std::make_unique<scenario::RotatingFrameField>(frame, *at.spin));
  }
}

// Position r z^ in the local frame, inertial velocity v + omega x r with the spin axis
// (cos d, 0, sin d).
OrbitState LuneScenario::orbit_state(const Vec3& x, const Vec3& v, double omega) const {
  OrbitState s;
  s.latitude = lune_.latitude(x.x);
  s.radius = lune_.radius + x.z;
  s.position = {0.0, 0.0, s.radius};
  s.velocity = v + Vec3{0.0, -omega * std::cos(s.latitude) * s.radius, 0.0};
  return s;
}

std::size_t LuneScenario::fix_floor(state::ParticleState& grains, double tolerance) const {
  return fix_floor_grains(grains, tolerance);
}

std::size_t LuneScenario::tag_uppermost(state::ParticleState& grains) const {
  return tag_uppermost_layer(grains);
}

// The mapped lune's volume: d_lambda (R1 z + z^2 / 2) per unit of meridian length (the integral
// of r dz), over the meridian's 2 R1 sin(max_latitude) between the latitudes.
double LuneScenario::band_volume(double lo, double hi, double max_latitude) const {
  const double r1 = lune_.radius;
  const auto column = [r1](double z) { return r1 * z + 0.5 * z * z; };
  return lune_.width_angle * (column(hi) - column(lo)) * 2.0 * r1 * std::sin(max_latitude);
}

}  // namespace regolith::lune
