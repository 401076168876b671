#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "contact/contact_parameters.hpp"
#include "core/constants.hpp"
#include "core/vec3.hpp"
#include "dynamics/external_field.hpp"
#include "sim/simulation.hpp"

// Builders for the small scenes of the physics tests.

namespace regolith::testing {

struct Grain {
  Vec3 position;
  Vec3 velocity;
  Vec3 angular_velocity;
  double radius = 0.01;     // [m]
  double density = 3200.0;  // [kg/m^3]
  bool fixed = false;
};

/// Earth's gravity, -9.81 m/s^2 along z, as the field list of a test scene.
inline std::vector<std::unique_ptr<dynamics::ExternalField>> earth_gravity() {
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields;
  fields.push_back(std::make_unique<dynamics::UniformGravity>(Vec3{0, 0, -9.81}));
  return fields;
}

/// A setup with these grains (ids 0, 1, ...), contact law and time step; the rest default.
inline sim::SimulationSetup make_setup(const std::vector<Grain>& grains,
                                       const contact::ContactParameters& contact, double dt) {
  sim::SimulationSetup setup;
  std::uint64_t id = 0;
  for (const auto& g : grains) {
    setup.grains.add_grain(id++, g.position, g.velocity, g.angular_velocity, g.radius, g.density,
                           g.fixed);
  }
  setup.contact = contact;
  setup.options.time_step = dt;
  return setup;
}

inline std::unique_ptr<sim::Simulation> make_simulation(
    const std::vector<Grain>& grains, const contact::ContactParameters& contact, double dt,
    std::vector<std::unique_ptr<dynamics::ExternalField>> fields = {},
    std::vector<std::unique_ptr<dynamics::Wall>> walls = {}, contact::WallParameters wall = {}) {
  sim::SimulationSetup setup = make_setup(grains, contact, dt);
  setup.wall = wall;
  setup.fields = std::move(fields);
  setup.walls = std::move(walls);
  return std::make_unique<sim::Simulation>(std::move(setup));
}

/// Uniform acceleration g [m/s^2] raised linearly from zero over `ramp` seconds, for loads that
/// must be applied quasi-statically.
class RampedGravity final : public dynamics::ExternalField {
 public:
  RampedGravity(const Vec3& g, double ramp) : g_(g), ramp_(ramp) {}
  void add_forces(const state::ParticleState& s, double time, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override {
    const double scale = std::min(1.0, time / ramp_);
    for (std::size_t i = grains.begin; i < grains.end; ++i) {
      if (!s.fixed[i]) force[i] += s.mass[i] * scale * g_;
    }
  }
  double potential_energy(const state::ParticleState&, double) const override { return 0.0; }
  std::string describe() const override { return "ramped uniform acceleration"; }

 private:
  Vec3 g_;
  double ramp_;
};

/// A free grain of radius `r_free` on a fixed one of radius `r_fixed` below it, overlapping by
/// `start_overlap` [m], pulled up by a force raised linearly to `pull` [N] over 0.1 s (a load
/// slow against the contact's period, so it is held without overshoot); 3200 kg/m^3, dt 1e-6 s.
inline std::unique_ptr<sim::Simulation> pulled_apart(const contact::ContactParameters& contact,
                                                     double pull, double start_overlap,
                                                     double r_free = 0.01,
                                                     double r_fixed = 0.01) {
  const double m = 3200.0 * 4.0 / 3.0 * pi * std::pow(r_free, 3);
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields;
  fields.push_back(std::make_unique<RampedGravity>(Vec3{0.0, 0.0, pull / m}, 0.1));
  std::vector<Grain> grains{{{0, 0, r_free + r_fixed - start_overlap}, {}, {}, r_free},
                            {{0, 0, 0}, {}, {}, r_fixed, 3200.0, true}};
  return make_simulation(grains, contact, 1e-6, std::move(fields));
}

/// Hertz parameters of the tests: E = 1e7 Pa, nu = 0.25 (the bench's soft grains).
inline contact::ContactParameters elastic_hertz() {
  contact::ContactParameters p;
  p.youngs_modulus = 1e7;
  p.poisson_ratio = 0.25;
  return p;
}

}  // namespace regolith::testing
