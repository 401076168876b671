#include <gtest/gtest.h>

#include <cstddef>

#include "contact/contact_history.hpp"
#include "shaken_bed.hpp"

// The engine's memory count (Simulation::heap_bytes, the benchmark's bytes per grain) against
// the columns it is documented to hold, counted here by hand.

namespace regolith::testing {
namespace {

// A grain's columns in ParticleState: id 8, position, velocity, spin, force, torque 5 x 24,
// radius, mass, inverse mass, inverse inertia 4 x 8, fixed 1, material 2, tag 1.
constexpr std::size_t bytes_per_grain = 8 + 5 * 24 + 4 * 8 + 1 + 2 + 1;
// A ghost adds its owner's index and its shift.
constexpr std::size_t bytes_per_ghost = 4 + 24;

TEST(Memory, ParticleStateCountsEveryColumn) {
  auto sim = shaken_periodic_bed(1);
  sim->run(20);
  const state::ParticleState copy = sim->state();  // a copy's capacities are its sizes
  const std::size_t ghosts = copy.size() - copy.owned;
  ASSERT_GT(ghosts, 0u);
  EXPECT_EQ(copy.heap_bytes(), copy.size() * bytes_per_grain + ghosts * bytes_per_ghost);
}

TEST(Memory, SimulationCountsStateListAndStepArrays) {
  auto sim = shaken_periodic_bed(1);
  sim->run(20);
  const auto& list = sim->neighbors();
  const state::ParticleState& s = sim->state();
  // Capacities may exceed sizes, never fall short of them: the list holds at least each entry's
  // neighbour index and history and each grain's position at the build; the engine, besides the
  // state and the list, at least the drift velocity and spin of every grain and ghost and a slot
  // index per entry.
  const std::size_t history = sizeof(contact::ContactHistory);
  EXPECT_GE(list.heap_bytes(), list.entries() * (4 + history) + s.owned * 24);
  EXPECT_GE(sim->heap_bytes(),
            s.heap_bytes() + list.heap_bytes() + s.size() * 2 * 24 + list.entries() * 4);
}

}  // namespace
}  // namespace regolith::testing
