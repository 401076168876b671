#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "sim/energy_ledger.hpp"
#include "state/particle_state.hpp"

// A run that goes non-finite or blows up must stop with a diagnosis instead of writing garbage.
// Drivers ask before every output (and every few hundred steps); a failed check throws
// RunDiverged, which the command line turns into exit status 4, with the last good checkpoint
// kept.

namespace regolith::sim {

class RunDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What is wrong with the grains (the first grain whose position, velocity or spin is not
/// finite, by id), or nothing.
std::optional<std::string> nonfinite_grain(const state::ParticleState& state);

/// Watches a run's energy ledger: every entry must stay finite, and the total (conserved by the
/// physics, the protocol's own supply booked) must not rise by more than `factor` times the
/// energy scale the run started with. That scale is the sum of the ledger's magnitudes at the
/// start plus the kinetic energy of every grain at `speed` (the speed the time step was chosen
/// for), so a bed at rest has a scale too. A rise of ten times everything the run held is a
/// numerical blow-up (a time step far too large, grains created overlapping), not physics.
class HealthCheck {
 public:
  HealthCheck(const state::ParticleState& state, const EnergyLedger& start, double speed,
              double factor = 10.0);
  /// The check of a resumed run, from the start's total and scale it saved.
  HealthCheck(double reference_total, double scale, double factor = 10.0)
      : reference_total_(reference_total), scale_(scale), factor_(factor) {}

  /// The diagnosis, or nothing when the run is healthy.
  std::optional<std::string> diagnose(const state::ParticleState& state,
                                      const EnergyLedger& now) const;
  /// Throws RunDiverged("at step S, t = T s: DIAGNOSIS") when diagnose finds something.
  void require(const state::ParticleState& state, const EnergyLedger& now,
               std::uint64_t step) const;

  double scale() const { return scale_; }
  double reference_total() const { return reference_total_; }

 private:
  double reference_total_ = 0.0;
  double scale_ = 0.0;
  double factor_ = 10.0;
};

}  // namespace regolith::sim
