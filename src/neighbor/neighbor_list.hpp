#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "contact/contact_history.hpp"
#include "core/vec3.hpp"
#include "state/particle_state.hpp"

// Verlet neighbour list built from linked cells. Each owned grain i lists the grains j within
// r_i + r_j + skin: owned j > i and ghosts whose id exceeds i's (a half list: each pair once,
// its force on a ghost folded back onto the ghost's owner by the simulation), except pairs of two
// fixed grains (zero inverse mass), which exert no force on each other.
// The list is rebuilt when any grain has moved more than half the skin since the last build, so
// no pair can come into contact unseen. Contact histories live beside the list entries and are
// carried across rebuilds by grain-id pair. A rebuild inside an OpenMP team shares the cell
// search and the carry-over out by rows; the list is the same on any number of threads.

namespace regolith::neighbor {

class NeighborList {
 public:
  explicit NeighborList(double skin);

  /// Rebuilds when needed (or when forced); returns true if it rebuilt.
  bool update(const state::ParticleState& state, bool force_rebuild = false);
  /// Rebuilds, shared out over the OpenMP team that calls it: every thread of the team must call
  /// it, with the same state, and outside any worksharing construct. Called outside a parallel
  /// region it runs on the calling thread alone. The list does not depend on the team's size.
  void rebuild(const state::ParticleState& state);

  std::size_t grains() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t begin(std::size_t i) const { return offsets_[i]; }
  std::size_t end(std::size_t i) const { return offsets_[i + 1]; }
  /// Row i's entries start at offsets()[i] (grains() + 1 values).
  const std::size_t* offsets() const { return offsets_.data(); }
  std::uint32_t neighbor(std::size_t entry) const { return neighbors_[entry]; }
  /// By entry: its grain j (neighbor) and its row, grain i: the force loop's touch search reads
  /// entries eight at a time across rows (sim/touch_search.hpp).
  const std::uint32_t* neighbors() const { return neighbors_.data(); }
  const std::uint32_t* rows() const { return rows_.data(); }
  contact::ContactHistory& history(std::size_t entry) { return histories_[entry]; }
  const contact::ContactHistory& history(std::size_t entry) const { return histories_[entry]; }
  /// Every entry's history, by entry (for gathering a batch).
  const contact::ContactHistory* histories() const { return histories_.data(); }
  contact::ContactHistory* histories() { return histories_.data(); }
  /// By entry: 0 only where its history is known to be zero. A build and restore_histories set
  /// every entry's to 1; the force loop keeps them (1 for a pair it found touching, 0 once it has
  /// cleared an ended contact's history), so for a pair apart it reads a byte, not the history's
  /// 64. Whoever else writes a non-zero history must set its flag.
  std::uint8_t* history_flags() { return history_flags_.data(); }
  /// JKR adhesion's slice of the history, by entry: the contact radius [m], > 0 while the contact
  /// holds. Kept (carried across rebuilds, stored and restored with the histories) only once
  /// keep_contact_radii is called; null before.
  void keep_contact_radii() { keeps_contact_radii_ = true; }
  double* contact_radii() { return keeps_contact_radii_ ? contact_radii_.data() : nullptr; }
  const double* contact_radii() const {
    return keeps_contact_radii_ ? contact_radii_.data() : nullptr;
  }
  std::size_t entries() const { return neighbors_.size(); }
  std::size_t builds() const { return builds_; }
  double skin() const { return skin_; }
  /// Bytes the list, its histories and its scratch hold on the heap.
  std::size_t heap_bytes() const;

  /// True when some grain has moved more than half the skin since the last build.
  bool needs_rebuild(const state::ParticleState& state) const;
  /// Whether the list has been built for as many owned grains and ghosts as `state` has (if not,
  /// it must be rebuilt whatever the grains did).
  bool built_for(const state::ParticleState& state) const {
    return builds_ > 0 && state.owned == owned_at_build_ && state.size() == size_at_build_;
  }
  /// Whether grain i, now at x, has moved more than half the skin since the last build (needs
  /// built_for): needs_rebuild one grain at a time. (The drift tests the same limit through
  /// sim::MoveLimits, from max_move2 and positions_at_build.)
  bool moved_too_far(std::size_t i, const Vec3& x) const {
    return norm2(x - positions_at_build_[i]) > max_move2();
  }
  /// The squared distance from its position at the build beyond which a grain has moved too far.
  double max_move2() const { return 0.25 * skin_ * skin_; }
  /// By grain: where it was at the last build (owned grains).
  const Vec3* positions_at_build() const { return positions_at_build_.data(); }

  /// Non-zero contact histories keyed by (smaller id, larger id), for checkpoints and tests.
  struct StoredHistory {
    std::uint64_t id_a;
    std::uint64_t id_b;
    contact::ContactHistory history;  ///< as seen from the grain with id_a
    double contact_radius = 0.0;      ///< JKR's (keeps_contact_radii)
  };
  std::vector<StoredHistory> stored_histories(const state::ParticleState& state) const;
  /// Puts stored histories back on the current list entries (after a rebuild). A pair of two
  /// grains that are now both fixed is not on the list: its history is dropped. Throws
  /// std::invalid_argument if another stored pair is not on the list (it would have to be in
  /// contact).
  void restore_histories(const state::ParticleState& state,
                         const std::vector<StoredHistory>& stored);

 private:
  struct LastBuild {
    std::vector<std::size_t> offsets;
    std::vector<std::uint32_t> neighbors;
    std::vector<contact::ContactHistory> histories;
    std::vector<double> contact_radii;
  };
  // A grain as the cell search reads it, the grains in cell order: one stream instead of
  // three columns reached through an index.
  struct Candidate {
    double x, y, z;
    double reach;  ///< radius + skin [m]
  };
  void bin_grains(const state::ParticleState& state);
  void search_rows(const state::ParticleState& state, std::size_t begin, std::size_t end,
                   std::vector<std::uint32_t>& found);
  void find_last_rows(const state::ParticleState& state);
  void carry_histories(const state::ParticleState& state, std::size_t begin, std::size_t end);

  double skin_;
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> neighbors_;
  std::vector<std::uint32_t> rows_;
  std::vector<contact::ContactHistory> histories_;
  std::vector<std::uint8_t> history_flags_;
  bool keeps_contact_radii_ = false;
  std::vector<double> contact_radii_;
  std::vector<Vec3> positions_at_build_;
  std::vector<std::uint64_t> ids_at_build_;
  std::size_t owned_at_build_ = 0;
  std::size_t size_at_build_ = 0;
  std::size_t builds_ = 0;
  // Scratch reused across rebuilds.
  // The last build's list while its histories are carried over, then the buffers the next
  // build fills (kept, not freed: see rebuild()).
  LastBuild last_;
  std::vector<std::uint32_t> last_row_;           // each owned grain's row in the last list
  std::array<std::size_t, 3> cells_ = {0, 0, 0};  // along x, y, z
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> sorted_;
  std::vector<Candidate> candidates_;
  std::vector<std::vector<std::uint32_t>> found_;  // by thread: its rows' entries, in row order
  std::vector<std::size_t> first_row_;             // by thread, and one past the last
};

}  // namespace regolith::neighbor
