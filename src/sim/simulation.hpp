#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "contact/contact_law.hpp"
#include "contact/contact_parameters.hpp"
#include "contact/contact_tally.hpp"
#include "contact/law_registry.hpp"
#include "dynamics/external_field.hpp"
#include "dynamics/wall.hpp"
#include "neighbor/neighbor_list.hpp"
#include "sim/energy_ledger.hpp"
#include "sim/free_cores.hpp"
#include "sim/leapfrog.hpp"
#include "state/particle_state.hpp"

// One DEM simulation: it owns the grains, the contact law, the neighbour list, the walls and the
// external fields, and advances them with velocity Verlet:
//   v(t + dt/2) = v(t) + a(t) dt/2;  x(t + dt) = x(t) + v(t + dt/2) dt
//   forces at x(t + dt) with the predicted velocity v* = v(t + dt/2) + a(t) dt/2
//   v(t + dt) = v(t + dt/2) + a(t + dt) dt/2
// (the same for spins with torques). The prediction makes the dashpots, Coriolis and drag
// second-order accurate; velocity-independent forces are plain (symplectic) Verlet.

namespace regolith::sim {

struct SimulationOptions {
  double time_step = 0.0;         ///< [s], > 0
  double skin = 0.0;              ///< [m] Verlet skin; 0: 10 % of the mean grain diameter
  double overlap_warning = 0.01;  ///< warn once when an overlap exceeds this fraction of a radius
  /// Periodic axes (x, y, z) and the box they wrap around [m]: a grain leaving through one face
  /// re-enters through the other, and grains near a face touch ghost images of those near the
  /// opposite one. Each periodic length must exceed twice the interaction range.
  std::array<bool, 3> periodic{false, false, false};
  Vec3 box_lo;
  Vec3 box_hi;
  /// Time the phases of each step (for the benchmark's breakdown; a clock read per phase).
  bool time_phases = false;
  /// OpenMP threads for the step (0: one per 2000 grains, at most the runtime's default,
  /// OMP_NUM_THREADS or the cores). The result does not depend on it: a run gives the same bits
  /// on any number of threads.
  int threads = 0;
  /// With threads 0 and OMP_NUM_THREADS unset: every second or so of wall clock the team is
  /// re-sized to the cores that other processes leave free (sim/free_cores.hpp), between 1 and
  /// that default, so that a run sharing the machine with a busy program is never slower than
  /// on one thread. The bits do not change (see threads).
  bool adapt_threads = true;
  /// Every this many steps (counted from step 0) the owned grains are re-ordered along a Morton
  /// curve of neighbour-sized cells (sim/spatial_order.hpp), so that grains near in space are
  /// near in memory and each thread's share is a compact patch; 0: never (indices stay as
  /// given). At fixed step counts, not at list rebuilds, so a resumed run re-orders at the same
  /// steps as an uninterrupted one and gives the same bits. Refer to grains by id, not by index,
  /// when it is on. The engine's own default keeps indices (a library caller that addresses
  /// grains by index stays valid); every command-line driver passes default_reorder_interval.
  std::size_t reorder_interval = 0;
};

/// The drivers' re-ordering interval [steps]: the first sort at step 0, when the grains are
/// loaded (so a bed's speed does not depend on the order its file lists them in), then often
/// enough that flowing grains stay near their neighbours in memory; a sort costs about one list
/// rebuild, so every 1000 steps adds about 0.1 % to a step.
inline constexpr std::size_t default_reorder_interval = 1000;

/// Wall-clock seconds spent in each phase of the steps taken with time_phases on.
struct PhaseTimes {
  double integration = 0.0;  ///< the first kick and the drift, with the list check and ghost moves
  double neighbors = 0.0;    ///< wrapping, making ghosts, list rebuilds
  double pair_forces = 0.0;  ///< the contact law over the list
  double walls_and_fields = 0.0;  ///< other blocks' and ghosts' shares, walls, fields, last kick
  double total() const { return integration + neighbors + pair_forces + walls_and_fields; }
};

/// Fixed grains are kinematically prescribed: contacts and fields do not move them; they keep
/// the velocity they were given (zero for a rough floor) and carry no kinetic energy in the ledger.
struct SimulationSetup {
  state::ParticleState grains;
  contact::ContactParameters contact;
  contact::WallParameters wall;
  /// Grain materials by index (state::ParticleState::material). Empty: one material, the contact's
  /// youngs_modulus and poisson_ratio.
  std::vector<contact::GrainMaterial> materials;
  std::vector<std::unique_ptr<dynamics::Wall>> walls;
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields;
  SimulationOptions options;
};

/// Everything that evolves in a run: enough to continue it bit for bit (with the same setup).
struct Snapshot {
  state::ParticleState grains;  ///< including the forces and torques of the last step
  double time = 0.0;
  std::uint64_t steps = 0;
  EnergyLedger dissipated;
  contact::ContactTally tally;
  double max_overlap_ratio = 0.0;
  bool overlap_warned = false;
  std::vector<neighbor::NeighborList::StoredHistory> histories;
};

class Simulation {
 public:
  explicit Simulation(SimulationSetup setup);
  // The compiled contact law points at this object's parameters: no copies or moves.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances by one time step.
  void step();
  /// Advances by `steps` time steps.
  void run(std::size_t steps);

  double time() const { return time_; }
  double time_step() const { return options_.time_step; }
  std::size_t steps_taken() const { return steps_; }
  /// How many times the grains have been re-ordered (SimulationOptions::reorder_interval).
  std::size_t reorders() const { return reorders_; }
  /// The team's size now, and how often SimulationOptions::adapt_threads has changed it.
  int threads() const { return threads_; }
  /// Whether the team follows the free cores (SimulationOptions::adapt_threads, and neither a
  /// thread count nor OMP_NUM_THREADS given).
  bool adapts_threads() const { return adapting_; }
  std::size_t team_changes() const { return team_changes_; }
  const state::ParticleState& state() const { return state_; }
  state::ParticleState& mutable_state() { return state_; }
  const contact::ContactTally& last_tally() const { return tally_; }
  EnergyLedger energy() const;
  const neighbor::NeighborList& neighbors() const { return neighbors_; }
  /// Bytes the engine holds on the heap for its grains: their state, the neighbour list with
  /// its contact histories, and the step's per-grain and per-pair arrays.
  std::size_t heap_bytes() const;
  /// Largest overlap / radius seen so far in the run.
  double max_overlap_ratio() const { return max_overlap_ratio_; }
  const PhaseTimes& phase_times() const { return phase_times_; }
  /// Warnings raised during the run (e.g. overlaps beyond the threshold), each once.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The evolving state, for checkpoints.
  Snapshot snapshot() const;
  /// Continues from a snapshot taken of a simulation with the same setup. Throws InputError
  /// if the grains do not match this setup (count or ids).
  void restore(const Snapshot& snapshot);
  /// Continues from a snapshot of a different setup of the same grains (a new stage of a
  /// protocol: other fields, walls or time step, grains changed by the protocol): time, step
  /// count, ledger and contact histories carry over and the forces are evaluated anew. The
  /// mechanical energy the previous setup had at the snapshot, `mechanical_energy_before`, is
  /// compared with the new one and the jump booked as supplied, so the ledger's total stays
  /// continuous; without it nothing is booked (a ledger that starts here).
  void continue_from(const Snapshot& snapshot, double mechanical_energy_before);
  void continue_from(const Snapshot& snapshot);

  /// After the caller changed the grains' state (e.g. re-randomised their velocities), books
  /// the change in mechanical energy (kinetic + stored) from `mechanical_energy_before` as
  /// supplied.
  void book_supplied(double mechanical_energy_before);

  /// Removes the owned grains flagged in `remove` (one flag per owned grain) and returns them.
  /// Their kinetic and field energy is booked as carried off. Meant for grains that have left
  /// the bed (no contacts): forces of contacts they had are not undone.
  state::ParticleState remove_grains(const std::vector<std::uint8_t>& remove);

 private:
  /// Every compiled combination of the law's options (contact/law_registry.hpp).
  using LawVariant = contact::CompiledLaw;

  void compute_forces();
  /// Serial, before forces_in_team: the slots after a list rebuild.
  void prepare_forces();
  /// Whether prepare_forces has nothing to do (no slots to index), so that a team need not
  /// wait for it.
  bool forces_prepared_apart() const;
  /// After the team: the blocks' tallies summed in block order, and the overlap warning.
  void sum_tallies();
  /// closing_kick: also the step's last half kick, block by block as the forces are complete
  /// (step() only; the fields must then read no other block's velocities).
  void forces_in_team(bool closing_kick);
  void start_phase_clock();
  void lap(double& bucket);  // adds the time since the last lap to bucket (time_phases only)
  bool is_periodic() const { return periodic_; }
  /// [m] the largest pair's contact range plus the skin: the neighbour cell and ghost margin.
  double interaction_range() const;
  /// JKR adhesion: how far past touching the touch search looks for contacts in tension (the
  /// largest pair's rupture distance, with a margin), checked against the skin.
  void set_jkr_reach();
  /// JKR adhesion: [J] what the contact of list entry `entry` stored at its last step.
  double jkr_stored_energy(std::size_t entry) const;
  /// Wraps owned grains that left the periodic box back into it.
  void wrap_positions();
  /// The box's periodic faces and, with check_moves, the list's limit on a grain's move: what
  /// sends a drifted grain to a rebuild (sim/leapfrog.hpp).
  MoveLimits move_limits(bool check_moves) const;
  /// Makes the ghost images of the grains near the periodic faces.
  void make_ghosts();
  /// Moves ghost g with its owner.
  void move_ghost(std::size_t g);
  /// Moves the ghosts with their owners (between neighbour-list builds).
  void update_ghosts();
  /// Moves the ghosts of the owned grains [begin, end) (needs index_ghosts for these ghosts).
  void update_ghosts_of(std::size_t begin, std::size_t end);
  /// Which ghosts each owned grain has (ghost_offsets_, ghosts_by_owner_), after make_ghosts.
  void index_ghosts();
  /// Wraps, makes the ghosts and rebuilds the neighbour list, outside a parallel region. A
  /// team's step does it in two parts: prepare_rebuild (the wrap and the ghosts) on one thread,
  /// then NeighborList::rebuild on the whole team.
  void rebuild_neighbors();
  void prepare_rebuild();
  void reorder_grains();
  /// The step's first half kick, drift and velocity prediction for owned grains [begin, end);
  /// returns whether one of them left the periodic box or (check_moves) moved far enough to
  /// need a new list. write_ahead: ask for the rows' lines for writing (on two threads and
  /// more).
  bool drift_block(std::size_t begin, std::size_t end, bool check_moves, bool write_ahead);
  LeapfrogColumns leapfrog_columns();
  /// The pair loop, run by every thread of a team; each block is also finished (finish_block,
  /// with the closing kick or not) as soon as every block that writes to it is done.
  template <class Law>
  void pair_forces(const Law& law, bool closing_kick);
  /// After a list rebuild: the slots of the entries that reach outside their row's block.
  void index_cross_entries();
  void add_wall_forces(const dynamics::Wall& wall, std::size_t begin, std::size_t end,
                       contact::ContactTally& tally);
  /// Block b's slots, walls and fields, then (closing_kick) the step's last half kick.
  void finish_block(std::size_t b, bool closing_kick);

  state::ParticleState state_;
  contact::ContactParameters contact_;
  contact::WallParameters wall_;
  std::vector<std::unique_ptr<dynamics::Wall>> walls_;
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields_;
  SimulationOptions options_;
  LawVariant law_;
  neighbor::NeighborList neighbors_;
  std::size_t material_count_;
  std::vector<double> e_star_;       ///< grain-grain effective modulus [Pa] by material pair
  std::vector<double> e_star_wall_;  ///< grain-wall effective modulus [Pa] by grain material
  double jkr_reach_ = 0.0;           ///< [m] (set_jkr_reach); 0 without JKR adhesion
  double time_ = 0.0;
  std::size_t steps_ = 0;
  contact::ContactTally tally_;
  EnergyLedger dissipated_;  ///< only the dissipated_*, carried_off and supplied fields are used
  double max_overlap_ratio_ = 0.0;
  bool overlap_warned_ = false;
  std::vector<std::string> warnings_;
  std::size_t reorders_ = 0;
  bool periodic_ = false;
  PhaseTimes phase_times_;
  std::chrono::steady_clock::time_point phase_mark_;
  std::vector<Vec3> drift_velocity_;  // v(t + dt/2) of the current step, for the springs
  std::vector<Vec3> drift_angular_velocity_;
  // Threads: rows are cut into fixed blocks (independent of the thread count) that each write
  // only their own grains; see pair_forces(). Every loop over grains walks these blocks, so each
  // thread gets the same contiguous share of the index range at every step: a grain's data stays in
  // one core's cache; the threads then scale as far as a share of indices is a region of space.
  // The blocks are of equal size (to a row) and, beyond one, even in number, about block_rows
  // each: two threads get equal shares (256-row blocks left 2560 and 2440 of 5000 rows).
  static constexpr std::size_t block_rows = 256;
  std::size_t block_count() const {
    const std::size_t blocks = (state_.owned + block_rows - 1) / block_rows;
    return blocks > 1 ? blocks + blocks % 2 : blocks;
  }
  /// First row of block b; block_begin(block_count()) is one past the last row. (b = 0 is
  /// answered apart: with no grains there are no blocks to divide by.)
  std::size_t block_begin(std::size_t b) const {
    return b == 0 ? 0 : b * state_.owned / block_count();
  }
  std::size_t block_end(std::size_t b) const { return block_begin(b + 1); }
  int threads_ = 1;
  /// SimulationOptions::adapt_threads: the largest team, the CPUs watched, their counters at
  /// the last look and when to look next.
  void size_team();
  int most_threads_ = 1;
  bool adapting_ = false;
  std::vector<int> cpus_;
  std::optional<CpuTicks> ticks_;
  std::chrono::steady_clock::time_point next_team_look_;
  std::size_t team_changes_ = 0;
  std::size_t indexed_build_ = 0;          ///< the list build the slots were made for
  std::vector<std::uint32_t> cross_slot_;  ///< per list entry: its slot, or contact::no_slot
  /// Per block (and one past), where its writers_ begin: the blocks whose pairs write to its
  /// grains (itself included), in order.
  std::vector<std::uint32_t> writer_offsets_, writers_;
  /// Per block: the last pair pass (pair_passes_) whose pairs of the block are all done.
  std::vector<std::atomic<std::uint64_t>> block_done_;
  std::uint64_t pair_passes_ = 0;  ///< pair loops begun (a pass number no block_done_ holds yet)
  std::vector<std::uint32_t> cross_offsets_;      ///< per grain (and one past): its first slot
  std::vector<Vec3> cross_force_, cross_torque_;  ///< per slot: force and torque on the target
  std::vector<std::uint32_t> ghost_offsets_;      ///< per owned grain: where its ghosts are listed
  std::vector<std::uint32_t> ghosts_by_owner_;    ///< ghost indices grouped by owner
  std::vector<contact::ContactTally> block_tallies_;  ///< per block: its pairs' and walls' tally
  // Per block of owned grains, during a step: whether one left the periodic box or moved more
  // than half the skin since the list was built (either asks for a rebuild).
  std::vector<unsigned char> block_moves_;
};

}  // namespace regolith::sim
