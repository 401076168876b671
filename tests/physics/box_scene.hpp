#pragma once

#include <memory>
#include <random>

#include "dynamics/wall.hpp"
#include "sim/time_step.hpp"
#include "two_grains.hpp"

namespace regolith::testing {

/// Grains on a cubic lattice in the box [0, L]^2 x [0, H], with random velocities of magnitude
/// up to `speed`, radii uniform in [r_min, r_max], and six plane walls. Seeded: reproducible.
inline std::vector<Grain> lattice_grains(int nx, int ny, int nz, double spacing, double r_min,
                                         double r_max, double speed, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> radius(r_min, r_max);
  std::vector<Grain> grains;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        Grain g;
        g.position = {(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing};
        g.velocity = {speed * unit(rng), speed * unit(rng), speed * unit(rng)};
        g.radius = radius(rng);
        grains.push_back(g);
      }
    }
  }
  return grains;
}

/// The full dissipative model of the pile tests: friction, tangential dashpot, rolling
/// resistance (normal damping is set by each test).
inline contact::ContactParameters frictional_rolling(double youngs_modulus) {
  auto p = elastic_hertz();
  p.youngs_modulus = youngs_modulus;
  p.friction = 0.5;
  p.tangential_stiffness = 2e4;
  p.tangential_damping = 0.05;
  p.rolling_stiffness = 1e-2;
  p.rolling_friction = 0.1;
  return p;
}

/// The automatic time step for these grains (see sim/time_step.hpp).
inline double auto_time_step(const std::vector<Grain>& grains, const contact::ContactParameters& p,
                             const contact::WallParameters& wall, double max_impact_speed) {
  state::ParticleState probe;
  for (const auto& g : grains)
    probe.add_grain(0, g.position, g.velocity, {}, g.radius, g.density, g.fixed);
  return sim::choose_time_step(probe, p, wall, max_impact_speed).time_step;
}

inline std::vector<std::unique_ptr<dynamics::Wall>> box_walls(double lx, double ly, double lz) {
  std::vector<std::unique_ptr<dynamics::Wall>> walls;
  walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{1, 0, 0}));
  walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{lx, 0, 0}, Vec3{-1, 0, 0}));
  walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 1, 0}));
  walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, ly, 0}, Vec3{0, -1, 0}));
  walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
  walls.push_back(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, lz}, Vec3{0, 0, -1}));
  return walls;
}

}  // namespace regolith::testing
