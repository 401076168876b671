#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

// The loop every driver runs: step the simulation, then do what is due, in the order it was
// added: actions on a schedule (every step, every n steps, when the simulated time reaches a
// mark) and checks that end the loop, as finished or stopped. What comes after a check that ends the loop is not done at that step, so a driver
// states its order once (write the energy row, look for lost grains, then decide whether the
// stage is over, then checkpoint) and every schedule keeps it.

namespace regolith::sim {

/// A check's verdict.
enum class LoopEnd {
  running,   ///< go on
  finished,  ///< the work is done (a stage's length, a settled bed)
  stopped,   ///< interrupted (a signal, a caller's request): the caller checkpoints
};

class RunLoop {
 public:
  /// How a step count is counted: the simulation's own (Simulation::steps_taken, which a
  /// checkpoint carries), or the steps this loop took.
  enum class Count { absolute, since_start };

  explicit RunLoop(Simulation& sim);

  /// `action` after every step.
  RunLoop& each_step(std::function<void()> action);
  /// `action` after every step whose count is a multiple of n (> 0).
  RunLoop& every_steps(std::uint64_t n, std::function<void()> action,
                       Count count = Count::absolute);
  /// `action` once the simulated time reaches `next` [s], which then (after the action) moves
  /// on by `interval` (> 0). `next` is the caller's, so a checkpoint can keep it.
  RunLoop& at_times(double& next, double interval, std::function<void()> action);
  /// A check after every step.
  RunLoop& check(std::function<LoopEnd()> check);
  /// A check after every step whose count is a multiple of n (> 0).
  RunLoop& check_every(std::uint64_t n, std::function<LoopEnd()> check,
                       Count count = Count::absolute);

  /// Steps until a check ends the loop or the simulation has taken `last_step` steps (that end
  /// is `finished`, after that step's whole order; none at all when it has already).
  LoopEnd run(std::uint64_t last_step = std::numeric_limits<std::uint64_t>::max());

  /// [s] of wall clock since run() began.
  double wall() const;
  /// The steps run() has taken.
  std::uint64_t steps() const { return steps_; }

 private:
  struct Hook {
    enum class Kind { step, step_count, time } kind;
    std::uint64_t n = 1;
    Count count = Count::absolute;
    double* next = nullptr;  ///< Kind::time
    double interval = 0.0;
    std::function<LoopEnd()> act;
  };
  RunLoop& add(Hook hook);
  bool due(const Hook& hook) const;

  Simulation& sim_;
  std::vector<Hook> hooks_;
  std::chrono::steady_clock::time_point start_;
  std::uint64_t first_step_ = 0;
  std::uint64_t steps_ = 0;
};

}  // namespace regolith::sim
