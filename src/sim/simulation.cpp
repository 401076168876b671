#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>
#include <omp.h>

#include "contact/hertz.hpp"
#include "contact/jkr_adhesion.hpp"
#include "core/heap_bytes.hpp"
#include "core/input_error.hpp"
#include "sim/spatial_order.hpp"

// Simulation: the compiled law's choice, construction, the team's size, the grain order and the
// step with its energy ledger. The force pass is in pair_loop.cpp, the periodic images in
// periodic_images.cpp, snapshots and restoring in simulation_snapshot.cpp.

namespace regolith::sim {

namespace {

double default_skin(const state::ParticleState& state) {
  double sum = 0.0;
  for (std::size_t i = 0; i < state.owned; ++i) sum += 2.0 * state.radius[i];
  return state.owned > 0 ? 0.1 * sum / static_cast<double>(state.owned) : 1e-3;
}

}  // namespace

namespace {

template <class Parameters>
const Parameters& validated(const Parameters& p) {
  p.validate();
  return p;
}

}  // namespace

Simulation::Simulation(SimulationSetup setup)
    : state_(std::move(setup.grains)),
      contact_(validated(setup.contact)),
      wall_(validated(setup.wall)),
      walls_(std::move(setup.walls)),
      fields_(std::move(setup.fields)),
      options_(setup.options),
      law_(contact::make_law(contact_)),
      neighbors_(options_.skin > 0.0 ? options_.skin : default_skin(state_)) {
  require_positive("time_step", options_.time_step, "s");
  for (const auto& wall : walls_) {
    if (wall->faces() < 1 || wall->faces() > dynamics::Wall::max_faces)
      throw std::invalid_argument(fmt::format("{} has {} faces: a wall has 1 to {}",
                                              wall->describe(), wall->faces(),
                                              dynamics::Wall::max_faces));
  }
  if (options_.threads < 0) {
    throw InputError(
        fmt::format("threads = {}: must be 0 (one per 2000 grains) or positive", options_.threads));
  }
  // By default a thread per 2000 grains, up to the OpenMP default: a small scene gains nothing
  // from a second thread and loses much when the cores are shared (its threads wait on each
  // other at every step).
  threads_ = options_.threads > 0
                 ? options_.threads
                 : std::clamp(static_cast<int>(state_.owned / 2000), 1, omp_get_max_threads());
  most_threads_ = threads_;
  // OMP_NUM_THREADS is how a user of the command line asks for a team: kept as asked.
  const char* asked = std::getenv("OMP_NUM_THREADS");
  adapting_ = options_.threads == 0 && options_.adapt_threads && most_threads_ > 1 &&
              (asked == nullptr || *asked == '\0');
  if (adapting_) {
    cpus_ = allowed_cpu_list();
    ticks_ = read_cpu_ticks(cpus_);
    adapting_ = ticks_.has_value();  // no counters to read: the team stays as it is
    next_team_look_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  }
  options_.skin = neighbors_.skin();
  std::vector<contact::GrainMaterial> materials = setup.materials;
  if (materials.empty()) materials.push_back({contact_.youngs_modulus, contact_.poisson_ratio});
  material_count_ = materials.size();
  for (std::size_t m = 0; m < material_count_; ++m) {
    require_positive(fmt::format("materials[{}].youngs_modulus", m), materials[m].youngs_modulus,
                     "Pa");
    require_closed_interval(fmt::format("materials[{}].poisson_ratio", m),
                            materials[m].poisson_ratio, 0.0, 0.4999999);
  }
  for (std::size_t i = 0; i < state_.size(); ++i) {
    if (state_.material[i] >= material_count_) {
      throw InputError(fmt::format("grain {}: material index {} is not among the {} materials",
                                   state_.id[i], state_.material[i], material_count_));
    }
  }
  for (const auto& a : materials) {
    for (const auto& b : materials) {
      e_star_.push_back(contact::effective_modulus(a.youngs_modulus, a.poisson_ratio,
                                                   b.youngs_modulus, b.poisson_ratio));
    }
    e_star_wall_.push_back(contact::effective_modulus(a.youngs_modulus, a.poisson_ratio,
                                                      wall_.youngs_modulus, wall_.poisson_ratio));
  }
  set_jkr_reach();
  // Ghosts (none yet) would carry their owner's mid-step velocities; until then they drift with
  // their current ones.
  periodic_ = options_.periodic[0] || options_.periodic[1] || options_.periodic[2];
  if (periodic_) {
    const double range = interaction_range();
    const char* axes[] = {"x", "y", "z"};
    const double lo[] = {options_.box_lo.x, options_.box_lo.y, options_.box_lo.z};
    const double hi[] = {options_.box_hi.x, options_.box_hi.y, options_.box_hi.z};
    for (int a = 0; a < 3; ++a) {
      if (options_.periodic[a] && !(hi[a] - lo[a] > 2.0 * range)) {
        throw InputError(fmt::format(
            "periodic {} length {} m: must exceed twice the interaction range (2 x {} m)", axes[a],
            format_number(hi[a] - lo[a]), format_number(range)));
      }
    }
  }
  state_.clear_ghosts();
  rebuild_neighbors();
  compute_forces();
}

std::size_t Simulation::heap_bytes() const {
  return state_.heap_bytes() + neighbors_.heap_bytes() +
         regolith::heap_bytes(e_star_, e_star_wall_, drift_velocity_, drift_angular_velocity_,
                              cross_slot_, cross_offsets_, cross_force_, cross_torque_,
                              ghost_offsets_, ghosts_by_owner_, block_tallies_, block_moves_,
                              writer_offsets_, writers_, block_done_);
}

double Simulation::interaction_range() const {
  double r_max = 0.0;
  for (std::size_t i = 0; i < state_.owned; ++i) r_max = std::max(r_max, state_.radius[i]);
  return 2.0 * r_max + neighbors_.skin();
}

void Simulation::set_jkr_reach() {
  if (!contact_.jkr()) return;
  neighbors_.keep_contact_radii();
  // The rupture distance grows with R* and falls with E*: the largest R* and the softest pair
  // bound every pair's (E* from a given k_n falls with R*, so the bound holds for it too).
  double r_max = 0.0;
  for (std::size_t i = 0; i < state_.owned; ++i) r_max = std::max(r_max, state_.radius[i]);
  const double r_eff = 0.5 * r_max;
  const double e_min = contact_.normal_stiffness > 0.0
                           ? 0.75 * contact_.normal_stiffness / std::sqrt(r_eff)
                           : *std::min_element(e_star_.begin(), e_star_.end());
  const double rupture =
      contact::jkr_separation(r_eff, contact::jkr_length(contact_.surface_energy, e_min));
  // The margin covers rounding: the law makes the exact test for each pair.
  jkr_reach_ = 1.01 * rupture;
  // A contact in tension must stay on the list across its rebuilds, which keep pairs within
  // r_i + r_j + skin.
  if (!(jkr_reach_ < neighbors_.skin())) {
    throw InputError(fmt::format(
        "JKR adhesion: contacts hold in tension up to {} m past touching, more than the "
        "neighbour skin ({} m): set run.skin above {} m",
        format_number(rupture), format_number(neighbors_.skin()), format_number(jkr_reach_)));
  }
}

double Simulation::jkr_stored_energy(std::size_t entry) const {
  const std::size_t i = neighbors_.rows()[entry];
  const std::size_t j = neighbors_.neighbor(entry);
  const double r_eff = state_.radius[i] * state_.radius[j] / (state_.radius[i] + state_.radius[j]);
  // E* as the law finds it, from k_n (contact/contact_law.hpp), so the energy is the one it
  // counted, to the bit.
  const double kn =
      contact_.normal_stiffness > 0.0
          ? contact_.normal_stiffness
          : contact::hertz_stiffness(
                e_star_[state_.material[i] * material_count_ + state_.material[j]], r_eff);
  const double e_star = 0.75 * kn / std::sqrt(r_eff);
  const double c = contact::jkr_length(contact_.surface_energy, e_star);
  const double a = neighbors_.contact_radii()[entry];
  return contact::jkr_hertz_energy(a, r_eff, e_star) +
         contact::jkr_adhesion_energy(a, r_eff, e_star, c);
}

void Simulation::start_phase_clock() {
  if (options_.time_phases) phase_mark_ = std::chrono::steady_clock::now();
}

void Simulation::lap(double& bucket) {
  if (!options_.time_phases) return;
  const auto now = std::chrono::steady_clock::now();
  bucket += std::chrono::duration<double>(now - phase_mark_).count();
  phase_mark_ = now;
}

void Simulation::reorder_grains() {
  state_.clear_ghosts();  // remade with the forced rebuild below
  state_.permute(morton_order(state_, interaction_range()));
  ++reorders_;
}

sim::LeapfrogColumns Simulation::leapfrog_columns() {
  state::ParticleState& s = state_;
  return {s.position.data(),
          s.velocity.data(),
          s.angular_velocity.data(),
          drift_velocity_.data(),
          drift_angular_velocity_.data(),
          s.force.data(),
          s.torque.data(),
          s.inverse_mass.data(),
          s.inverse_inertia.data()};
}

bool Simulation::drift_block(std::size_t begin, std::size_t end, bool check_moves,
                             bool write_ahead) {
  // Wrapping as soon as a grain crosses a face (not only at list builds) keeps the trajectory
  // independent of when the list happens to be rebuilt, so a resumed run matches bit for bit:
  // a grain out of the box asks for a rebuild, which wraps it.
  // (A thread's first blocks are neighbours of the previous thread's last ones, read there in
  // the pair loop: write_ahead asks for their lines, in every block since the schedule decides
  // which blocks those are.)
  return sim::drift(leapfrog_columns(), begin, end, options_.time_step, move_limits(check_moves),
                    write_ahead);
}

MoveLimits Simulation::move_limits(bool check_moves) const {
  MoveLimits limits;
  for (int a = 0; a < 3; ++a) limits.periodic[a] = options_.periodic[a];
  limits.box_lo = options_.box_lo;
  limits.box_hi = options_.box_hi;
  if (check_moves) {
    limits.positions_at_build = neighbors_.positions_at_build();
    limits.max_move2 = neighbors_.max_move2();
  }
  return limits;
}

// A look at the clock every 32 steps (a few milliseconds of steps), at the counters 0.1 s after
// the start and then once a second: the team follows a busy neighbour within a second or two,
// at no measurable cost.
void Simulation::size_team() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_team_look_) return;
  // Too short a window (under 20 ticks of the CPUs together): look again soon, from the same
  // start.
  next_team_look_ = now + std::chrono::milliseconds(100);
  const auto ticks = read_cpu_ticks(cpus_);
  if (!ticks) return;
  const auto free = free_cores_between(*ticks_, *ticks, cpus_.size());
  if (!free) return;
  next_team_look_ = now + std::chrono::seconds(1);
  ticks_ = ticks;
  const int team = team_for_free_cores(*free, most_threads_);
  if (team != threads_) ++team_changes_;
  threads_ = team;
}

void Simulation::step() {
  state::ParticleState& s = state_;
  const double dt = options_.time_step;
  if (adapting_ && steps_ % 32 == 0) size_team();
  start_phase_clock();
  // The contact histories follow the grains by id through the forced rebuild.
  const bool reorder =
      options_.reorder_interval > 0 && steps_ % options_.reorder_interval == 0 && s.owned > 0;
  if (reorder) reorder_grains();
  lap(phase_times_.neighbors);
  drift_velocity_.resize(s.size());
  drift_angular_velocity_.resize(s.size());
  const std::size_t blocks = block_count();
  // Whether the list can be kept is found by the drift loop, each block noting whether a grain
  // of it left the periodic box or moved too far.
  const bool check_moves = !reorder && neighbors_.built_for(s);
  block_moves_.resize(blocks);    // each block writes its own flag
  block_tallies_.resize(blocks);  // and its own tally, in the pair loop
  ++pair_passes_;
  const bool shared_rows = threads_ > 1;  // (on one thread the write asks would only cost)
  // Drag power at both ends of the step (trapezoid): the ledger stays second order, as the
  // trajectory is.
  double field_power = 0.0;
  double supplied_power = 0.0;
  for (const auto& field : fields_) {
    field_power += field->dissipated_power(s);
    supplied_power += field->supplied_power(s, time_);
  }
  // The clock and the walls move to the step's end now: nothing before the blocks' finishing
  // (walls and fields, at t + dt) reads them, and a team need not wait for it to be done.
  time_ += dt;
  for (const auto& wall : walls_) wall->set_time(time_);
  // A drag's power at the end is read from the predicted velocities, between the drift and the
  // first closing kick (at the finish of a block, by any thread): that needs a barrier.
  const bool power_after_drift = std::any_of(fields_.begin(), fields_.end(),
                                             [](const auto& field) { return field->dissipates(); });
  // One team for the whole step: its threads wait at the loops' barriers instead of being put
  // to sleep and woken for every loop.
#pragma omp parallel num_threads(threads_)
  {
#pragma omp for schedule(static)
    for (std::size_t b = 0; b < blocks; ++b) {
      const bool moves = drift_block(block_begin(b), block_end(b), check_moves, shared_rows);
      block_moves_[b] = moves ? 1 : 0;
      // The block's ghosts move with it, on its thread, from the owners it has just written:
      // no loop and barrier of their own, and on a narrow bed (images across y touching the
      // same stretch of x) the thread that reads the images in the pair loop is the one that
      // wrote them. (A rebuild remakes them; the work is then lost, nothing else. A ghost
      // moves with its owner by a fixed shift, so the owners' flags speak for it.)
      if (periodic_ && check_moves) update_ghosts_of(block_begin(b), block_end(b));
    }
    // The flags are read after the loop's barrier.
    const bool rebuild = !check_moves || std::any_of(block_moves_.begin(), block_moves_.end(),
                                                     [](unsigned char m) { return m != 0; });
    if (rebuild || !forces_prepared_apart() || power_after_drift) {
#pragma omp single
      {
        lap(phase_times_.integration);
        if (rebuild) prepare_rebuild();
      }
      // The team shares the search.
      if (rebuild) neighbors_.rebuild(s);
#pragma omp single
      {
        lap(phase_times_.neighbors);
        for (const auto& field : fields_) {
          field_power += field->dissipated_power(s);
          supplied_power += field->supplied_power(s, time_);
        }
        prepare_forces();
      }
    } else {
      // Otherwise the team goes on from the drift's barrier to the pair loop without another
      // (a barrier costs some 1.5 us on this kind of VM, 1 % of the 5000-grain bed's step on
      // two threads).
#pragma omp masked  // the thread that runs the phase clock in the pair loop
      lap(phase_times_.integration);
    }
    forces_in_team(true);  // with the closing kick
  }
  sum_tallies();
  lap(phase_times_.integration);
  dissipated_.dissipated_normal_damping += tally_.normal_damping;
  dissipated_.dissipated_tangential_damping += tally_.tangential_damping;
  dissipated_.dissipated_sliding += tally_.sliding;
  dissipated_.dissipated_rolling += tally_.rolling_slip;
  dissipated_.dissipated_adhesion += tally_.adhesion_hysteresis;
  dissipated_.dissipated_wall_damping += tally_.wall_damping;
  dissipated_.dissipated_field += 0.5 * field_power * dt;
  dissipated_.supplied += 0.5 * supplied_power * dt;
  ++steps_;
}

void Simulation::run(std::size_t steps) {
  for (std::size_t k = 0; k < steps; ++k) step();
}

EnergyLedger Simulation::energy() const {
  EnergyLedger ledger = dissipated_;
  ledger.time = time_;
  const state::ParticleState& s = state_;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (s.fixed[i]) continue;
    ledger.kinetic_translational += 0.5 * s.mass[i] * norm2(s.velocity[i]);
    ledger.kinetic_rotational +=
        0.5 * 0.4 * s.mass[i] * s.radius[i] * s.radius[i] * norm2(s.angular_velocity[i]);
  }
  ledger.hertz = tally_.hertz_energy;
  ledger.cohesion = tally_.cohesion_energy;
  ledger.tangential_spring = tally_.tangential_energy;
  ledger.rolling_spring = tally_.rolling_energy;
  ledger.wall_elastic = tally_.wall_energy;
  for (const auto& field : fields_) ledger.field_potential += field->potential_energy(s, time_);
  return ledger;
}

}  // namespace regolith::sim
