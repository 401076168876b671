#pragma once

#include "lune/lune_config.hpp"
#include "lune/scenario.hpp"

// The whole body (`scenario = "sphere"`): the regolith as a shell on a spherical core, in plain
// Cartesian coordinates about the body's centre (the origin) with the spin axis along z. No
// mapped box and no side walls: the core is a sphere wall (sphere/sphere_wall.hpp), the lid a
// sphere wall holding the grains from outside, gravity the shell's (sphere/radial_shell_gravity)
// or, in the settling's first stages, a constant pull to the centre (sphere/central_gravity), and
// the spinning frame the body's (sphere/body_spin.hpp), exact at every height. The same keys as
// the lune's config, but [lune]: grains.count 0 (the default here) fills body.regolith_thickness
// at body.filling_fraction; the start is concentric Fibonacci spheres (sphere/shell_packing.hpp).

namespace regolith::lune {

class SphereScenario final : public Scenario {
 public:
  explicit SphereScenario(const LuneConfig& config) : c_(config) {}

  std::string kind() const override { return "sphere"; }
  std::string describe() const override;
  void describe(nlohmann::json& summary) const override;
  StartBed initial_bed() const override;
  void add_walls_and_fields(const StageSpec& stage, const StageSetting& setting,
                            sim::SimulationSetup& setup) const override;

  double latitude(const Vec3& x) const override;
  double height(const Vec3& x) const override { return norm(x) - c_.body.core_radius; }
  double upward_speed(const Vec3& x, const Vec3& v) const override;
  double horizontal_speed(const Vec3& x, const Vec3& v) const override;
  double side_clearance(const Vec3& x) const override;
  OrbitState orbit_state(const Vec3& x, const Vec3& v, double omega) const override;

  std::size_t fix_floor(state::ParticleState& grains, double tolerance) const override;
  std::size_t tag_uppermost(state::ParticleState& grains) const override;
  double band_volume(double lo, double hi, double max_latitude) const override;

 private:
  const LuneConfig& c_;
};

/// [m^3] the solid volume of a shell of body.regolith_thickness on the core at
/// body.filling_fraction.
double sphere_fill_volume(const BodyConfig& body);

/// The number of grains of the config's sizes that fill it (grains.count's default on a
/// sphere); the caller keeps it within what a size_t holds.
std::size_t sphere_fill_count(const BodyConfig& body, const GrainsConfig& grains);

}  // namespace regolith::lune
