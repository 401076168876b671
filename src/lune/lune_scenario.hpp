#pragma once

#include "lune/lune_config.hpp"
#include "lune/scenario.hpp"
#include "scenario/lune_geometry.hpp"

// The paper's scenario: the regolith on a lune of the body, mapped to a box (x along the
// meridian, latitude x / R1; y across; z up from the core's surface; scenario/lune_geometry.hpp).
// Its floor is the plane z = 0, its side walls the lune's (closing in from outside during the
// first settling stage), its lid a plane; gravity is uniform (the settling's stages) or the
// shell's, and the spinning frame is the mapped one (scenario/rotating_frame.hpp).

namespace regolith::lune {

class LuneScenario final : public Scenario {
 public:
  explicit LuneScenario(const LuneConfig& config) : c_(config), lune_(config.lune()) {}

  std::string kind() const override { return "lune"; }
  std::string describe() const override;
  void describe(nlohmann::json& summary) const override;
  StartBed initial_bed() const override;
  void add_walls_and_fields(const StageSpec& stage, const StageSetting& setting,
                            sim::SimulationSetup& setup) const override;

  double latitude(const Vec3& x) const override { return lune_.latitude(x.x); }
  double height(const Vec3& x) const override { return x.z; }
  double upward_speed(const Vec3&, const Vec3& v) const override { return v.z; }
  double horizontal_speed(const Vec3&, const Vec3& v) const override {
    return std::hypot(v.x, v.y);
  }
  double side_clearance(const Vec3& x) const override {
    return 0.5 * lune_.width(x.x, x.z) - std::abs(x.y);
  }
  OrbitState orbit_state(const Vec3& x, const Vec3& v, double omega) const override;

  std::size_t fix_floor(state::ParticleState& grains, double tolerance) const override;
  std::size_t tag_uppermost(state::ParticleState& grains) const override;
  double band_volume(double lo, double hi, double max_latitude) const override;

 private:
  const LuneConfig& c_;
  scenario::LuneGeometry lune_;
};

}  // namespace regolith::lune
