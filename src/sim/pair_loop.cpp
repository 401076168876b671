#include "sim/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>

#include <fmt/format.h>
#include <omp.h>

#include "contact/batch_gather.hpp"
#include "contact/contact_batch.hpp"
#include "core/prefetch.hpp"
#include "sim/touch_search.hpp"
#include "sim/wall_contacts.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

// Simulation's force pass: the neighbour list's rebuild and cross-block slots, the pair loop
// over the blocks with its vector batches, the walls and fields of a finished block, the tallies.

namespace regolith::sim {

void Simulation::rebuild_neighbors() {
  prepare_rebuild();
  neighbors_.rebuild(state_);
}

void Simulation::prepare_rebuild() {
  if (periodic_) {
    wrap_positions();
    make_ghosts();
  }
  drift_velocity_.resize(state_.size());
  drift_angular_velocity_.resize(state_.size());
  index_ghosts();  // (no ghosts: every grain's range is empty)
}

void Simulation::index_cross_entries() {
  // Which list entries reach outside their row's block (a grain of another block, or a ghost):
  // each gets a slot. A target's slots are consecutive, in entry order: the reduction after the
  // pair loop then reads them in one sweep and adds them in one fixed order, and the pair loop's
  // scattered writes are the cheap side (a store does not wait; a load in a sum does).
  const state::ParticleState& s = state_;
  const std::size_t entries = neighbors_.entries();
  const std::size_t blocks = block_count();
  cross_slot_.assign(entries, contact::no_slot);
  cross_offsets_.assign(s.size() + 1, 0);
  // The blocks whose pairs write to each block's grains, directly, in slots, or in their
  // ghosts' slots (at least the block itself): each (target, writer) once, writers in order.
  std::vector<std::uint32_t> block_of(s.owned);
  for (std::size_t b = 0; b < blocks; ++b)
    std::fill(block_of.begin() + static_cast<std::ptrdiff_t>(block_begin(b)),
              block_of.begin() + static_cast<std::ptrdiff_t>(block_end(b)),
              static_cast<std::uint32_t>(b));
  struct Write {
    std::uint32_t target, writer;
  };
  std::vector<Write> writes;
  std::vector<std::uint32_t> last_writer(blocks, ~0u);  // the last writer listed, per target
  auto add_write = [&](std::uint32_t target, std::uint32_t writer) {
    if (last_writer[target] == writer) return;
    last_writer[target] = writer;
    writes.push_back({target, writer});
  };
  for (std::size_t b = 0; b < blocks; ++b) {
    add_write(static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b));
    const std::size_t begin = block_begin(b);
    const std::size_t end = block_end(b);
    for (std::size_t i = begin; i < end; ++i) {
      for (std::size_t e = neighbors_.begin(i); e < neighbors_.end(i); ++e) {
        const std::size_t j = neighbors_.neighbor(e);
        if (j >= begin && j < end) continue;  // (a ghost's index is past every block's)
        cross_slot_[e] = 0;                   // numbered below
        ++cross_offsets_[j + 1];
        const std::size_t owner = j < s.owned ? j : s.ghost_owner[j - s.owned];
        add_write(block_of[owner], static_cast<std::uint32_t>(b));
      }
    }
  }
  // Grouped by target, by a counting sort (stable: each target's writers stay in order).
  writer_offsets_.assign(blocks + 1, 0);
  for (const Write& w : writes) ++writer_offsets_[w.target + 1];
  for (std::size_t b = 0; b < blocks; ++b) writer_offsets_[b + 1] += writer_offsets_[b];
  writers_.resize(writes.size());
  std::vector<std::uint32_t> next(writer_offsets_.begin(), writer_offsets_.end() - 1);
  for (const Write& w : writes) writers_[next[w.target]++] = w.writer;
  if (block_done_.size() != blocks)  // (atomics cannot be resized in place, only replaced)
    block_done_ = std::vector<std::atomic<std::uint64_t>>(blocks);  // all 0: no pass yet
  for (std::size_t g = 0; g < s.size(); ++g) cross_offsets_[g + 1] += cross_offsets_[g];
  const std::uint32_t slots = cross_offsets_.back();
  std::vector<std::uint32_t> fill(cross_offsets_.begin(), cross_offsets_.end() - 1);
  for (std::size_t e = 0; e < entries; ++e) {
    if (cross_slot_[e] != contact::no_slot) cross_slot_[e] = fill[neighbors_.neighbor(e)]++;
  }
  // Zero from here on: the pair loop writes the touching pairs' slots, and the reduction clears
  // each slot as it reads it, ready for the next step.
  cross_force_.assign(slots, Vec3{});
  cross_torque_.assign(slots, Vec3{});
  indexed_build_ = neighbors_.builds();
}

namespace {
// In a loop that waits on another thread: tells the core so (and a sibling thread gets the
// issue slots).
inline void cpu_relax() {
#if defined(__x86_64__)
  _mm_pause();
#endif
}

// Grains above which the pair loop asks for its rows ahead (13 MB at the engine's 670 bytes
// per grain): between the 5000-grain bed (3.3 MB), which the caches hold, and the 5e4-grain
// one (34 MB), whose pair loop cost twice as much per grain without the asks.
constexpr std::size_t rows_in_cache = 20000;
constexpr std::size_t ask_rows = 8;    // eight 24-byte vectors: three cache lines
constexpr std::size_t ask_ahead = 96;  // [rows]
// [rows] past the row asked for: a neighbour this far on is asked for with its row, not later.
constexpr std::size_t far_neighbor = ask_ahead / 2;
}  // namespace

template <class Law>
void Simulation::pair_forces(const Law& law, bool closing_kick) {
  state::ParticleState& s = state_;
  const double dt = options_.time_step;
  const bool given_kn = contact_.normal_stiffness > 0.0;
  const std::size_t blocks = block_count();
  // Each block of rows writes only its own grains' forces; what a pair does to a grain outside
  // the block is kept in that pair's slot and added below. Blocks do not depend on the thread
  // count, so neither does any sum: the same bits on one thread or many.
  // Within a block the touching pairs are gathered into batches for the contact law
  // (contact/contact_batch.hpp, filled by contact/batch_gather.hpp) and their results added
  // back in list order.
  contact::ContactBatch batch;  // on this thread's stack
  batch.given_stiffness = given_kn ? contact_.normal_stiffness : 0.0;
  // A law that never reads the masses (the constant dashpot) gets none gathered; its batch's
  // mass columns hold zeros, which it reads into an effective mass that it drops.
  if constexpr (!Law::uses_mass) batch.zero_masses();
  batch.keeps_contact_radius = contact_.jkr();
  const contact::GrainColumns grains{s.position.data(),
                                     s.velocity.data(),
                                     s.angular_velocity.data(),
                                     drift_velocity_.data(),
                                     drift_angular_velocity_.data(),
                                     s.radius.data(),
                                     Law::uses_mass ? s.inverse_mass.data() : nullptr,
                                     neighbors_.histories(),
                                     neighbors_.contact_radii()};
  auto evaluate_and_scatter = [&](contact::ContactTally& block_tally) {
    if (batch.size == 0) return;
    contact::gather_kinematics(batch, grains);  // the geometry came with the search
    contact::evaluate_batch(law, batch, dt);
    contact::add_tallies(batch, block_tally);
    contact::scatter_histories(batch, neighbors_.histories(), neighbors_.contact_radii());
    contact::scatter_forces(batch, s.force.data(), s.torque.data(), cross_slot_.data(),
                            cross_force_.data(), cross_torque_.data());
    batch.size = 0;
    batch.adhesion_hysteresis = 0.0;
  };
  // A bed larger than the caches has its rows' columns and histories come from memory, in a
  // dozen streams the hardware's prefetcher does not keep ahead of: they are asked for
  // ask_ahead rows on, ask_rows rows (three lines of each vector column) at a time. A bed that
  // the caches hold gains nothing from the asks and pays for them, hence rows_in_cache (the
  // figures on the benchmark's beds: bench/history.md).
  const bool read_ahead = s.owned > rows_in_cache;
  auto ask_ahead_of = [&](std::size_t i) {
    if (i + ask_ahead + ask_rows > s.owned) return;
    const std::size_t k = i + ask_ahead;
    for (const Vec3* column : {s.position.data(), s.velocity.data(), s.angular_velocity.data(),
                               drift_velocity_.data(), drift_angular_velocity_.data()})
      prefetch_range_for_read(column + k, ask_rows * sizeof(Vec3));
    prefetch_range_for_read(&s.radius[k], ask_rows * sizeof(double));
    prefetch_range_for_read(&s.inverse_mass[k], ask_rows * sizeof(double));
    const std::size_t e = neighbors_.begin(k);
    const std::size_t e_end = neighbors_.begin(k + ask_rows);
    prefetch_range_for_read(neighbors_.histories() + e,
                            (e_end - e) * sizeof(contact::ContactHistory));
    if (const double* radii = neighbors_.contact_radii())  // JKR's slice of the history
      prefetch_range_for_read(radii + e, (e_end - e) * sizeof(double));
    // A neighbour more than far_neighbor rows on (in Morton order a sixth of the entries, some
    // thousands of rows on) is not among the rows asked for by the time its row comes: its
    // columns are asked for now, a line each, and the row table's next line with them.
    for (std::size_t f = e; f < e_end; ++f) {
      const std::size_t j = neighbors_.neighbor(f);
      if (j < k + far_neighbor) continue;
      for (const Vec3* column : {s.position.data(), s.velocity.data(), s.angular_velocity.data(),
                                 drift_velocity_.data(), drift_angular_velocity_.data()})
        prefetch_for_read(column + j);
      prefetch_for_read(&s.radius[j]);
      if constexpr (Law::uses_mass) prefetch_for_read(&s.inverse_mass[j]);
      prefetch_for_write(&s.force[j]);
      prefetch_for_write(&s.torque[j]);
    }
    prefetch_for_read(neighbors_.offsets() + std::min(k + ask_ahead, s.owned));
  };
  // (Two fixed grains are never listed together: NeighborList leaves such pairs out.)
  const sim::TouchColumns touch_columns{
      s.size(),          s.position.data(),          s.radius.data(), neighbors_.neighbors(),
      neighbors_.rows(), neighbors_.history_flags(), jkr_reach_};
  sim::EndedCandidate ended[sim::touch_search_span];
  static_assert(contact::ContactBatch::overshoot >= sim::touch_search_overshoot);
  // A pair found apart whose flag was set: the contact, if there was one, has ended, and what
  // its springs still held is lost. (Most pairs apart were not touching before either: their
  // flag says so, and their history's cache line is not read at all.)
  auto end_contact = [&](std::uint32_t entry, contact::ContactTally& tally) {
    contact::ContactHistory& history = neighbors_.history(entry);
    if (double* radii = neighbors_.contact_radii(); radii != nullptr && radii[entry] > 0.0) {
      tally.adhesion_hysteresis += jkr_stored_energy(entry);
      radii[entry] = 0.0;
    }
    if (history == contact::ContactHistory{}) return;
    tally.sliding += 0.5 * contact_.tangential_stiffness * norm2(history.tangential);
    tally.rolling_slip += 0.5 * contact_.rolling_stiffness * norm2(history.rolling);
    history = {};
  };
  // Entries [begin, stop) searched for the touching pairs (sim/touch_search.hpp) straight into
  // the batch, which runs whenever it is full.
  auto search_into_batch = [&](std::size_t begin, std::size_t stop, contact::ContactTally& tally) {
    for (std::size_t e = begin; e < stop;) {
      const int before = batch.size;
      const sim::TouchSearchResult found = sim::search_touching(
          touch_columns, e, stop, contact::ContactBatch::capacity - before,
          {batch.entry + before, batch.grain_i + before, batch.grain_j + before,
           batch.offset_x + before, batch.offset_y + before, batch.offset_z + before,
           batch.distance2 + before, batch.radius_i + before, batch.radius_j + before, ended});
      const int total = before + found.touching;
      for (int c = before; c < total; ++c)
        batch.effective_modulus[c] = given_kn
                                         ? 0.0
                                         : e_star_[s.material[batch.grain_i[c]] * material_count_ +
                                                   s.material[batch.grain_j[c]]];
      // The ended contacts before the pair that fills the batch, the batch, then the rest:
      // the tally's sums in the order of one pair at a time.
      int k = 0;
      if (total >= contact::ContactBatch::capacity) {
        for (; k < found.candidates && before + static_cast<int>(ended[k].touching_before) <
                                           contact::ContactBatch::capacity;
             ++k)
          end_contact(ended[k].entry, tally);
        batch.size = contact::ContactBatch::capacity;
        evaluate_and_scatter(tally);
        batch.size = total - contact::ContactBatch::capacity;
        const int first = contact::ContactBatch::capacity;
        std::copy_n(batch.entry + first, batch.size, batch.entry);
        std::copy_n(batch.grain_i + first, batch.size, batch.grain_i);
        std::copy_n(batch.grain_j + first, batch.size, batch.grain_j);
        for (double* column : {batch.effective_modulus, batch.offset_x, batch.offset_y,
                               batch.offset_z, batch.distance2, batch.radius_i, batch.radius_j})
          std::copy_n(column + first, batch.size, column);
      } else {
        batch.size = total;
      }
      for (; k < found.candidates; ++k) end_contact(ended[k].entry, tally);
      e = found.next_entry;
    }
  };
  // A block is finished (finish_block) by its thread as soon as every block whose pairs write to
  // its grains is done, on whichever thread, while its grains are still in the cache: not in a
  // sweep after a barrier, which read them all again. No pair still to come reads what
  // finishing writes (the kick's velocities): a pair reads grain j only where it also writes to
  // it, and ghosts keep the velocities they were given.
  const std::uint64_t pass = pair_passes_;
  const bool clock_thread = omp_get_thread_num() == 0;     // (lap is for one thread)
  static thread_local std::vector<std::uint32_t> pending;  // this thread's done, not finished
  pending.clear();
  auto writers_done = [&](std::uint32_t p) {
    for (std::uint32_t k = writer_offsets_[p]; k < writer_offsets_[p + 1]; ++k)
      if (block_done_[writers_[k]].load(std::memory_order_acquire) != pass) return false;
    return true;
  };
  // Finishes the pending blocks that are ready, in order, and keeps the rest in order (in place:
  // std::stable_partition may allocate a buffer at every call).
  auto finish_ready = [&] {
    std::size_t kept = 0;
    bool finished_any = false;
    for (const std::uint32_t p : pending) {
      if (!writers_done(p)) {
        pending[kept++] = p;
        continue;
      }
      if (clock_thread && !finished_any) lap(phase_times_.pair_forces);
      finished_any = true;
      finish_block(p, closing_kick);
    }
    pending.resize(kept);
    if (clock_thread && finished_any) lap(phase_times_.walls_and_fields);
  };
#pragma omp for schedule(static) nowait
  for (std::size_t b = 0; b < blocks; ++b) {
    contact::ContactTally tally;  // on this thread's stack: no cache line shared with another
    // Every slot is zero here (the last reduction cleared it): only the touching pairs write.
    const std::size_t row_end = block_end(b);
    for (std::size_t i = block_begin(b); i < row_end; ++i) {
      s.force[i] = {};
      s.torque[i] = {};
    }
    // The block's entries, searched a span at a time: the asks ahead, one per ask_rows rows,
    // are made before the first entry of their row, as one row at a time made them.
    const std::size_t entries_end = neighbors_.begin(row_end);
    std::size_t e = neighbors_.begin(block_begin(b));
    std::size_t next_ask = (block_begin(b) + ask_rows - 1) / ask_rows * ask_rows;
    for (;;) {
      std::size_t stop = entries_end;
      if (read_ahead) {
        const std::size_t row = e < entries_end ? neighbors_.rows()[e] : row_end;
        for (; next_ask <= row && next_ask < row_end; next_ask += ask_rows) ask_ahead_of(next_ask);
        if (next_ask < row_end) stop = std::min(stop, neighbors_.begin(next_ask));
      }
      if (e >= entries_end) break;
      search_into_batch(e, stop, tally);
      e = stop;
    }
    evaluate_and_scatter(tally);
    block_tallies_[b] = tally;
    block_done_[b].store(pass, std::memory_order_release);
    pending.push_back(static_cast<std::uint32_t>(b));
    // (A block of the first rows waits for the last ones, whose rows list its ghosts: the
    // blocks after it need not wait with it.)
    finish_ready();
  }
  // The rest wait for blocks of the other threads, which wait for nothing: no deadlock.
  while (!pending.empty()) {
    if (!writers_done(pending.front())) cpu_relax();
    finish_ready();
  }
}

// What the pairs did to block b's grains from outside it, then walls, then fields: each grain's
// force adds up in the same order (pairs, slots, walls, fields) on any thread count. Its forces
// are then complete, so a step's closing kick runs here too, while the block is in cache.
void Simulation::finish_block(std::size_t b, bool closing_kick) {
  state::ParticleState& s = state_;
  const double dt = options_.time_step;
  // A grain's own slots, then each of its ghosts' slots summed apart first, as if the ghost had
  // a force of its own that is then added to its owner.
  // Every slot has one target, so each is read once per step, and cleared then.
  auto add_slots = [&](std::size_t g, Vec3& force, Vec3& torque) {
    for (std::uint32_t m = cross_offsets_[g]; m < cross_offsets_[g + 1]; ++m) {
      force += cross_force_[m];
      torque += cross_torque_[m];
      cross_force_[m] = {};
      cross_torque_[m] = {};
    }
  };
  const std::size_t end = block_end(b);
  for (std::size_t i = block_begin(b); i < end; ++i) {
    Vec3 force = s.force[i];
    Vec3 torque = s.torque[i];
    add_slots(i, force, torque);
    for (std::uint32_t k = ghost_offsets_[i]; k < ghost_offsets_[i + 1]; ++k) {
      Vec3 ghost_force, ghost_torque;
      add_slots(ghosts_by_owner_[k], ghost_force, ghost_torque);
      force += ghost_force;
      torque += ghost_torque;
    }
    s.force[i] = force;
    s.torque[i] = torque;
  }
  contact::ContactTally tally;
  for (const auto& wall : walls_) add_wall_forces(*wall, block_begin(b), end, tally);
  for (const auto& field : fields_) field->add_forces(s, time_, {block_begin(b), end}, s.force);
  block_tallies_[b] += tally;  // the walls' entries of a pair tally are zero: no bit moves
  if (!closing_kick) return;
  // v(t+dt) = v(t+dt/2) + a(t+dt) dt/2, from the drift's velocity (not by correcting the
  // prediction v*: that would need a(t) kept per grain, 48 bytes more to write and read).
  sim::closing_kick(leapfrog_columns(), block_begin(b), end, dt);
}

// One wall on grains [begin, end) of a block: the distances of the whole block to each of its
// faces in one call (one virtual call per block, not two per grain and face), then the force on
// the grains that touch (sim/wall_contacts.hpp).
void Simulation::add_wall_forces(const dynamics::Wall& wall, std::size_t begin, std::size_t end,
                                 contact::ContactTally& tally) {
  state::ParticleState& s = state_;
  const std::size_t rows = end - begin;  // at most block_rows (see block_count)
  // Scratch the wall fills: a byte array, whose Vec3s are created implicitly (C++20), so that
  // 6 KB of normals are not zeroed per block first (Vec3's members have initialisers).
  double distance[dynamics::Wall::max_faces * block_rows];
  alignas(Vec3) std::byte normal_bytes[dynamics::Wall::max_faces * block_rows * sizeof(Vec3)];
  Vec3* const normal = std::launder(reinterpret_cast<Vec3*>(normal_bytes));
  wall.signed_distances(s.position.data() + begin, s.radius.data() + begin, rows, distance, normal);
  const sim::WallContactColumns columns{
      s.radius.data(),      s.velocity.data(),   s.fixed.data(),
      s.material.data(),    e_star_wall_.data(), wall_.normal_stiffness,
      wall_.normal_damping, options_.time_step,  s.force.data()};
  // Face by face, each over the whole block: the order of as many walls of one face.
  for (std::size_t f = 0; f < wall.faces(); ++f)
    sim::add_wall_contacts(columns, begin, end, distance + f * rows, normal + f * rows, tally);
}

void Simulation::compute_forces() {
  start_phase_clock();
  for (const auto& wall : walls_) wall->set_time(time_);
  block_tallies_.resize(block_count());
  ++pair_passes_;
#pragma omp parallel num_threads(threads_)
  {
#pragma omp single
    prepare_forces();
    forces_in_team(false);
  }
  sum_tallies();
}

void Simulation::prepare_forces() {
  if (indexed_build_ != neighbors_.builds()) index_cross_entries();
  // (block_tallies_ is sized before the team starts, and the pair loop sets every block's; the
  // walls are moved to the time before it too.)
}

bool Simulation::forces_prepared_apart() const { return indexed_build_ == neighbors_.builds(); }

// Run by every thread of a team: the loops are shared out (the same contiguous share of grains
// to a thread in each), the serial parts run on one thread between the loops' barriers. It
// meets no barrier: the team's end is one, and what follows (sum_tallies) runs after it.
void Simulation::forces_in_team(bool closing_kick) {
  std::visit([&](const auto& law) { pair_forces(law, closing_kick); }, law_);
}

void Simulation::sum_tallies() {
  tally_ = {};
  for (const auto& t : block_tallies_) tally_ += t;
  lap(phase_times_.walls_and_fields);
  max_overlap_ratio_ = std::max(max_overlap_ratio_, tally_.max_overlap_ratio);
  if (!overlap_warned_ && tally_.max_overlap_ratio > options_.overlap_warning) {
    overlap_warned_ = true;
    warnings_.push_back(fmt::format(
        "at t = {:.6g} s an overlap reached {:.3g} % of a grain radius (threshold {:.3g} %): "
        "the grains are soft for these impacts (raise the stiffness) or the time step is too "
        "large",
        time_, 100.0 * tally_.max_overlap_ratio, 100.0 * options_.overlap_warning));
  }
}

}  // namespace regolith::sim
