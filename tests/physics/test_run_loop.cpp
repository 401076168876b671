#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/run_loop.hpp"
#include "two_grains.hpp"

// The loop every driver runs (sim/run_loop.hpp): its schedules fire at the steps and times they
// name, in the order they were added; a check that ends the loop skips what follows it at that
// step; the steps themselves are the engine's own.

namespace regolith::testing {
namespace {

std::unique_ptr<sim::Simulation> falling_grain(double dt = 1e-3) {
  return make_simulation({{{0, 0, 1.0}, {}, {}, 0.01}}, elastic_hertz(), dt, earth_gravity());
}

TEST(RunLoop, SchedulesFireAtTheirStepsAndTimesInTheOrderAdded) {
  auto sim = falling_grain();
  sim->run(3);  // the absolute count starts at 3, the loop's own at 0
  std::vector<std::string> log;
  double next_time = 0.0105;  // [s]: the 11th step (t = 0.011) reaches it
  sim::RunLoop loop(*sim);
  loop.every_steps(5, [&] { log.push_back("abs5@" + std::to_string(sim->steps_taken())); })
      .every_steps(4, [&] { log.push_back("own4@" + std::to_string(sim->steps_taken())); },
                   sim::RunLoop::Count::since_start)
      .at_times(next_time, 0.005, [&] { log.push_back("t@" + std::to_string(sim->steps_taken())); });
  EXPECT_EQ(loop.run(16), sim::LoopEnd::finished);
  EXPECT_EQ(sim->steps_taken(), 16u);
  EXPECT_EQ(loop.steps(), 13u);
  const std::vector<std::string> expected{"abs5@5",  "own4@7",  "abs5@10", "own4@11", "t@11",
                                          "abs5@15", "own4@15", "t@16"};
  EXPECT_EQ(log, expected);
  EXPECT_DOUBLE_EQ(next_time, 0.0205);  // moved on after each action, by the interval
  // Nothing to do: the simulation is there already.
  EXPECT_EQ(loop.run(16), sim::LoopEnd::finished);
  EXPECT_EQ(sim->steps_taken(), 16u);
}

TEST(RunLoop, ACheckThatEndsTheLoopSkipsWhatFollowsItAtThatStep) {
  auto sim = falling_grain();
  int before = 0, after = 0;
  sim::RunLoop loop(*sim);
  loop.each_step([&] { ++before; })
      .check([&] {
        return sim->steps_taken() == 7 ? sim::LoopEnd::stopped : sim::LoopEnd::running;
      })
      .each_step([&] { ++after; });
  EXPECT_EQ(loop.run(), sim::LoopEnd::stopped);
  EXPECT_EQ(sim->steps_taken(), 7u);
  EXPECT_EQ(before, 7);
  EXPECT_EQ(after, 6);
  sim::RunLoop settle(*sim);
  settle.check_every(
      10, [&] { return sim->time() > 0.02 ? sim::LoopEnd::finished : sim::LoopEnd::running; },
      sim::RunLoop::Count::since_start);
  EXPECT_EQ(settle.run(), sim::LoopEnd::finished);
  EXPECT_EQ(sim->steps_taken(), 7u + 20u);  // checked at 10 and 20 steps of its own
}

TEST(RunLoop, StepsAsTheEngineDoes) {
  auto looped = falling_grain();
  auto plain = falling_grain();
  sim::RunLoop loop(*looped);
  loop.every_steps(3, [] {});
  loop.run(250);
  plain->run(250);
  EXPECT_EQ(looped->state().position[0], plain->state().position[0]);
  EXPECT_EQ(looped->state().velocity[0], plain->state().velocity[0]);
  EXPECT_EQ(looped->time(), plain->time());
}

TEST(RunLoop, RefusesAnEmptySchedule) {
  auto sim = falling_grain();
  sim::RunLoop loop(*sim);
  double next = 0.0;
  EXPECT_THROW(loop.every_steps(0, [] {}), std::invalid_argument);
  EXPECT_THROW(loop.at_times(next, 0.0, [] {}), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::testing
