#include "sim/run_loop.hpp"

#include <stdexcept>
#include <utility>

namespace regolith::sim {

namespace {

std::function<LoopEnd()> going_on(std::function<void()> action) {
  return [action = std::move(action)] {
    action();
    return LoopEnd::running;
  };
}

}  // namespace

RunLoop::RunLoop(Simulation& sim) : sim_(sim), start_(std::chrono::steady_clock::now()) {}

RunLoop& RunLoop::add(Hook hook) {
  if (hook.n == 0) throw std::invalid_argument("RunLoop: a schedule of every 0 steps");
  if (hook.kind == Hook::Kind::time && !(hook.interval > 0.0))
    throw std::invalid_argument("RunLoop: a time schedule needs an interval > 0");
  hooks_.push_back(std::move(hook));
  return *this;
}

RunLoop& RunLoop::each_step(std::function<void()> action) {
  return add({Hook::Kind::step, 1, Count::absolute, nullptr, 0.0, going_on(std::move(action))});
}

RunLoop& RunLoop::every_steps(std::uint64_t n, std::function<void()> action, Count count) {
  return add({Hook::Kind::step_count, n, count, nullptr, 0.0, going_on(std::move(action))});
}

RunLoop& RunLoop::at_times(double& next, double interval, std::function<void()> action) {
  return add({Hook::Kind::time, 1, Count::absolute, &next, interval, going_on(std::move(action))});
}

RunLoop& RunLoop::check(std::function<LoopEnd()> check) {
  return add({Hook::Kind::step, 1, Count::absolute, nullptr, 0.0, std::move(check)});
}

RunLoop& RunLoop::check_every(std::uint64_t n, std::function<LoopEnd()> check, Count count) {
  return add({Hook::Kind::step_count, n, count, nullptr, 0.0, std::move(check)});
}

bool RunLoop::due(const Hook& hook) const {
  switch (hook.kind) {
    case Hook::Kind::step:
      return true;
    case Hook::Kind::step_count: {
      const std::uint64_t step =
          hook.count == Count::absolute ? sim_.steps_taken() : sim_.steps_taken() - first_step_;
      return step % hook.n == 0;
    }
    case Hook::Kind::time:
      return sim_.time() >= *hook.next;
  }
  return false;
}

LoopEnd RunLoop::run(std::uint64_t last_step) {
  start_ = std::chrono::steady_clock::now();
  first_step_ = sim_.steps_taken();
  steps_ = 0;
  while (sim_.steps_taken() < last_step) {
    sim_.step();
    ++steps_;
    for (Hook& hook : hooks_) {
      if (!due(hook)) continue;
      const LoopEnd verdict = hook.act();
      if (hook.kind == Hook::Kind::time) *hook.next += hook.interval;
      if (verdict != LoopEnd::running) return verdict;
    }
  }
  return LoopEnd::finished;
}

double RunLoop::wall() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace regolith::sim
