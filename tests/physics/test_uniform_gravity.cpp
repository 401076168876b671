// UniformGravity::add_forces runs eight grains at a time over flat columns (core/flat_columns.hpp):
// against the definition, a grain at a time (f += m g on free grains, nothing on fixed ones),
// bit for bit, for every start and length of the range (the vector loop's tails).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "dynamics/external_field.hpp"
#include "state/particle_state.hpp"

namespace regolith::dynamics {
namespace {

TEST(UniformGravity, AddsEachFreeGrainsWeightAsAGrainAtATimeDoes) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(0.01, 0.015);
  state::ParticleState state;
  const std::size_t n = 40;
  for (std::size_t i = 0; i < n; ++i)
    state.add_grain(i, {unit(random), unit(random), unit(random)}, {}, {}, size(random), 3200.0,
                    i % 7 == 2);  // every seventh grain fixed
  std::vector<Vec3> start(n);
  for (auto& f : start) f = {unit(random), unit(random), unit(random)};
  const Vec3 g{0.3, -1.7, -9.81};
  const UniformGravity gravity(g);
  for (std::size_t begin : {0u, 1u, 3u, 8u}) {
    for (std::size_t length = 0; length + begin <= n && length <= 27; ++length) {
      std::vector<Vec3> ours = start, expected = start;
      gravity.add_forces(state, 0.0, {begin, begin + length}, ours);
      for (std::size_t i = begin; i < begin + length; ++i)
        if (!state.fixed[i]) expected[i] = expected[i] + state.mass[i] * g;
      EXPECT_EQ(std::memcmp(ours.data(), expected.data(), n * sizeof(Vec3)), 0)
          << "grains " << begin << " to " << begin + length;
    }
  }
}

}  // namespace
}  // namespace regolith::dynamics
