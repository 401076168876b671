#include "sim/simulation.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

#include <fmt/format.h>

#include "core/input_error.hpp"

// Simulation's persistence: snapshots, restoring and continuing from them, removing grains.

namespace regolith::sim {

Snapshot Simulation::snapshot() const {
  Snapshot snapshot{state_,          time_,
                    steps_,          dissipated_,
                    tally_,          max_overlap_ratio_,
                    overlap_warned_, neighbors_.stored_histories(state_)};
  snapshot.grains.clear_ghosts();  // remade from the owned grains on restore
  return snapshot;
}

void Simulation::restore(const Snapshot& snapshot) {
  // The same grains, in any order (a run that re-orders them saves its own order).
  auto sorted_ids = [](const state::ParticleState& g) {
    std::vector<std::uint64_t> ids(g.id.begin(),
                                   g.id.begin() + static_cast<std::ptrdiff_t>(g.owned));
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  const bool same_grains = snapshot.grains.owned == state_.owned &&
                           snapshot.grains.size() == snapshot.grains.owned &&
                           sorted_ids(snapshot.grains) == sorted_ids(state_);
  if (!same_grains) {
    throw InputError(
        fmt::format("the checkpoint holds {} grains that do not match this scene's {} (ids differ)",
                    snapshot.grains.owned, state_.owned));
  }
  state_ = snapshot.grains;
  time_ = snapshot.time;
  steps_ = snapshot.steps;
  dissipated_ = snapshot.dissipated;
  tally_ = snapshot.tally;
  max_overlap_ratio_ = snapshot.max_overlap_ratio;
  overlap_warned_ = snapshot.overlap_warned;
  // The forces stored with the grains are those of the interrupted step (evaluated with its
  // predicted velocities); they must not be recomputed, or the continuation would differ.
  rebuild_neighbors();
  neighbors_.restore_histories(state_, snapshot.histories);
}

void Simulation::continue_from(const Snapshot& snapshot, double mechanical_energy_before) {
  continue_from(snapshot);
  book_supplied(mechanical_energy_before);
}

void Simulation::continue_from(const Snapshot& snapshot) {
  restore(snapshot);
  compute_forces();
}

void Simulation::book_supplied(double mechanical_energy_before) {
  dissipated_.supplied += energy().mechanical() - mechanical_energy_before;
}

state::ParticleState Simulation::remove_grains(const std::vector<std::uint8_t>& remove) {
  auto histories = neighbors_.stored_histories(state_);
  state_.clear_ghosts();
  state::ParticleState removed = state_.extract(remove);
  std::unordered_set<std::uint64_t> gone(removed.id.begin(), removed.id.end());
  std::erase_if(histories, [&](const auto& h) { return gone.count(h.id_a) || gone.count(h.id_b); });
  for (std::size_t i = 0; i < removed.owned; ++i) {
    if (removed.fixed[i]) continue;
    dissipated_.carried_off += 0.5 * removed.mass[i] * norm2(removed.velocity[i]) +
                               0.2 * removed.mass[i] * removed.radius[i] * removed.radius[i] *
                                   norm2(removed.angular_velocity[i]);
  }
  for (const auto& field : fields_)
    dissipated_.carried_off += field->potential_energy(removed, time_);
  rebuild_neighbors();
  neighbors_.restore_histories(state_, histories);
  return removed;
}

}  // namespace regolith::sim
