#pragma once

#include <memory>

#include "contact/contact_parameters.hpp"
#include "core/vec3.hpp"
#include "sim/simulation.hpp"

// Builders for the small scenes of the physics tests.

namespace regolith::testing {

struct Grain {
  Vec3 position;
  Vec3 velocity;
  Vec3 angular_velocity;
  double radius = 0.01;      // [m]
  double density = 3200.0;   // [kg/m^3]
  bool fixed = false;
};

inline std::unique_ptr<sim::Simulation> make_simulation(
    const std::vector<Grain>& grains, const contact::ContactParameters& contact, double dt,
    std::vector<std::unique_ptr<dynamics::ExternalField>> fields = {},
    std::vector<std::unique_ptr<dynamics::Wall>> walls = {},
    contact::WallParameters wall = {}) {
  sim::SimulationSetup setup;
  std::uint64_t id = 0;
  for (const auto& g : grains) {
    setup.grains.add_grain(id++, g.position, g.velocity, g.angular_velocity, g.radius, g.density,
                           g.fixed);
  }
  setup.contact = contact;
  setup.wall = wall;
  setup.fields = std::move(fields);
  setup.walls = std::move(walls);
  setup.options.time_step = dt;
  return std::make_unique<sim::Simulation>(std::move(setup));
}

/// Hertz parameters of the tests: E = 1e7 Pa, nu = 0.25 (the bench's soft grains).
inline contact::ContactParameters elastic_hertz() {
  contact::ContactParameters p;
  p.youngs_modulus = 1e7;
  p.poisson_ratio = 0.25;
  return p;
}

}  // namespace regolith::testing
