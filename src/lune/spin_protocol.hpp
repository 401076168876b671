#pragma once

#include <memory>

#include "scenario/rotating_frame.hpp"

// The spin of a lune run: held at one Omega, or raised the paper's way, by a step every
// interval from a start to an end (fractions of the critical spin Omega_c), each step a linear ramp
// of `ramp` seconds (a jump would make the Euler force a delta). Past the end, an optional second
// phase goes on raising in finer steps (beyond_step every beyond_interval up to beyond_end): a bed
// whose real strength differs from the theory's input fails there, or early, and the run finds
// its own failure spin instead of stopping at the theory's. The driver can freeze the spin
// where it is (the paper stops raising it once an uppermost-layer grain has risen one diameter).
// Time is counted from the run's start.

namespace regolith::lune {

struct SpinProtocol {
  bool spin_up = false;
  double hold = 0.0;        ///< Omega when held
  double critical = 1.0;    ///< Omega_c
  double start = 0.9;       ///< first level, in Omega_c
  double step = 0.1;        ///< raise per interval, in Omega_c
  double end = 1.0;         ///< last level, in Omega_c
  double interval = 100.0;  ///< [s]
  double ramp = 1.0;        ///< [s], < interval
  double beyond_step = 0.0;      ///< raise per interval past `end`, in Omega_c; 0: none
  double beyond_interval = 0.0;  ///< [s]
  double beyond_end = 0.0;       ///< last level of that phase, in Omega_c

  /// Omega at run time t, with the spin frozen at `frozen_at` (< 0: not frozen).
  double spin(double t, double frozen_at = -1.0) const;
  /// dOmega/dt [1/s] at t.
  double spin_rate(double t, double frozen_at = -1.0) const;
  /// Whether the protocol still raises the spin after t (false once at its last level).
  bool raising(double t) const;

  void validate() const;
};

/// A live schedule in rad/s for the rotating frame: omega = spin_unit * Omega(t - run_start),
/// frozen where `freeze` is told.
class LiveSpin {
 public:
  LiveSpin(SpinProtocol protocol, double spin_unit, double run_start, double frozen_at);
  scenario::SpinSchedule schedule() const;
  void freeze(double time) { state_->frozen_at = time - state_->run_start; }
  double frozen_at() const { return state_->frozen_at; }  ///< run time, < 0: not frozen
  double spin(double time) const {
    return state_->protocol.spin(time - state_->run_start, state_->frozen_at);
  }

 private:
  struct State {
    SpinProtocol protocol;
    double spin_unit;
    double run_start;
    double frozen_at;
  };
  std::shared_ptr<State> state_;
};

}  // namespace regolith::lune
