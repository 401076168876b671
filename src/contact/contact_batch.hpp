#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>

#include "contact/contact_history.hpp"
#include "contact/contact_law.hpp"
#include "contact/contact_tally.hpp"
#include "contact/hertz.hpp"
#include "core/vec3.hpp"
#include "core/vector_clones.hpp"

// A batch of touching pairs laid out column by column, for the contact law to run on several
// pairs per instruction. The law is a long dependent chain (7 square roots and 7 divisions per
// pair without cohesion, as GCC 12 compiles it): one pair at a time, the core waits on it; over a
// batch of independent pairs in columns the compiler turns the loop into vector instructions and
// the latency into throughput.
// The pair loop fills a batch (gather, contact/batch_gather.hpp), evaluates it, then adds its
// forces in the order the pairs were gathered (scatter), so every force sums in the same order
// as one pair at a time would, whatever the vector width; the batch's tallies are summed in a
// fixed order of their own (add_tallies).

// The batch loop is compiled for each instruction set (core/vector_clones.hpp): 8, 4 or 2 pairs
// per instruction, the same bits in every clone.

namespace regolith::contact {

struct ContactBatch {
  static constexpr int capacity = 64;  // ~30 KB: the batch stays in the L1 cache
  /// Room past capacity in the columns the touch search fills (sim/touch_search.hpp): it may
  /// find a few pairs more than fit, which the next batch then starts with.
  static constexpr int overshoot = 8;
  int size = 0;
  /// k_n [N/m^1.5] of every pair when the contact law gives one; then every pair's
  /// effective_modulus is 0. Otherwise 0, and k_n comes from each pair's E* and R*.
  double given_stiffness = 0.0;

  // Inputs: the pair's geometry (written by the touch search, sim/touch_search.hpp, with room
  // for its overshoot) and velocities (see PairKinematics), gathered from the grains.
  alignas(64) double offset_x[capacity + overshoot], offset_y[capacity + overshoot],
      offset_z[capacity + overshoot];  ///< x_j - x_i
  alignas(64) double distance2[capacity + overshoot];
  alignas(64) double radius_i[capacity + overshoot], radius_j[capacity + overshoot];
  alignas(64) double inverse_mass_i[capacity], inverse_mass_j[capacity];
  alignas(64) double effective_modulus[capacity + overshoot];
  alignas(64) double velocity_x[capacity], velocity_y[capacity],
      velocity_z[capacity];  ///< v_i - v_j
  alignas(64) double spin_i_x[capacity], spin_i_y[capacity], spin_i_z[capacity];
  alignas(64) double spin_j_x[capacity], spin_j_y[capacity], spin_j_z[capacity];
  alignas(64) double drift_x[capacity], drift_y[capacity],
      drift_z[capacity];  ///< mid-step v_i - v_j
  alignas(64) double drift_spin_i_x[capacity], drift_spin_i_y[capacity], drift_spin_i_z[capacity];
  alignas(64) double drift_spin_j_x[capacity], drift_spin_j_y[capacity], drift_spin_j_z[capacity];
  // The contact history, read and written back in place.
  alignas(64) double tangential_x[capacity], tangential_y[capacity], tangential_z[capacity];
  alignas(64) double rolling_x[capacity], rolling_y[capacity], rolling_z[capacity];
  alignas(64) double normal_damping_power[capacity], tangential_damping_power[capacity];
  /// JKR's slice of the history, its contact radius: gathered, evaluated and scattered only
  /// where the law is JKR (keeps_contact_radius).
  alignas(64) double contact_radius[capacity];
  bool keeps_contact_radius = false;
  // Outputs: the forces and this pair's part of the tally.
  alignas(64) double force_x[capacity], force_y[capacity], force_z[capacity];  ///< on i
  alignas(64) double torque_i_x[capacity], torque_i_y[capacity], torque_i_z[capacity];
  alignas(64) double torque_j_x[capacity], torque_j_y[capacity], torque_j_z[capacity];
  alignas(64) double hertz_energy[capacity], cohesion_energy[capacity];
  alignas(64) double tangential_energy[capacity], rolling_energy[capacity];
  alignas(64) double normal_damping[capacity], tangential_damping[capacity];
  alignas(64) double sliding[capacity], rolling_slip[capacity], overlap_ratio[capacity];
  /// JKR's hysteresis losses of the batch, summed pair by pair in order (its loop writes it).
  double adhesion_hysteresis = 0.0;
  // Where each pair came from: its neighbour-list entry and grains, for the scatter.
  std::uint32_t entry[capacity + overshoot], grain_i[capacity + overshoot],
      grain_j[capacity + overshoot];

  bool full() const { return size == capacity; }

  /// Zeros the mass columns once, for a law that reads no masses (ContactLaw::uses_mass): its
  /// pairs then gather none, and the effective mass it computes from them (1 / 0) goes unread.
  void zero_masses() {
    std::fill(std::begin(inverse_mass_i), std::end(inverse_mass_i), 0.0);
    std::fill(std::begin(inverse_mass_j), std::end(inverse_mass_j), 0.0);
  }

  /// Appends touching pair (entry, i, j) with its E* (0 when given_stiffness is set): the rest
  /// of its columns come from gather_columns (contact/batch_gather.hpp) before the batch runs.
  /// (The pair loop's touch search writes the entries and the geometry itself.)
  void add_pair(std::size_t list_entry, std::size_t i, std::size_t j, double e_star) {
    const int c = size++;
    entry[c] = static_cast<std::uint32_t>(list_entry);
    grain_i[c] = static_cast<std::uint32_t>(i);
    grain_j[c] = static_cast<std::uint32_t>(j);
    effective_modulus[c] = e_star;
  }

  /// Appends pair (entry, i, j): its offset and squared distance, the grains' radii, inverse masses
  /// and effective modulus, their velocities (end of step and mid step) and the contact's history.
  void add(std::size_t list_entry, std::size_t i, std::size_t j, const Vec3& offset, double dist2,
           double r_i, double r_j, double inv_m_i, double inv_m_j, double e_star,
           const Vec3& relative_velocity, const Vec3& spin_i, const Vec3& spin_j,
           const Vec3& relative_drift, const Vec3& drift_spin_i, const Vec3& drift_spin_j,
           const ContactHistory& history) {
    const int c = size++;
    entry[c] = static_cast<std::uint32_t>(list_entry);
    grain_i[c] = static_cast<std::uint32_t>(i);
    grain_j[c] = static_cast<std::uint32_t>(j);
    offset_x[c] = offset.x, offset_y[c] = offset.y, offset_z[c] = offset.z;
    distance2[c] = dist2;
    radius_i[c] = r_i, radius_j[c] = r_j;
    inverse_mass_i[c] = inv_m_i, inverse_mass_j[c] = inv_m_j;
    effective_modulus[c] = e_star;
    set(velocity_x, velocity_y, velocity_z, c, relative_velocity);
    set(spin_i_x, spin_i_y, spin_i_z, c, spin_i);
    set(spin_j_x, spin_j_y, spin_j_z, c, spin_j);
    set(drift_x, drift_y, drift_z, c, relative_drift);
    set(drift_spin_i_x, drift_spin_i_y, drift_spin_i_z, c, drift_spin_i);
    set(drift_spin_j_x, drift_spin_j_y, drift_spin_j_z, c, drift_spin_j);
    set_history(c, history);
  }

  /// Pair c as the contact law sees it: unit normal, overlap, R* and k_n from the gathered
  /// columns (inlined for the vector clones of evaluate_batch).
  [[gnu::always_inline]] PairKinematics kinematics(int c) const {
    const double dist = std::sqrt(distance2[c]);
    const double range = radius_i[c] + radius_j[c];
    PairKinematics k;
    k.normal = get(offset_x, offset_y, offset_z, c) * (1.0 / dist);
    k.overlap = range - dist;
    k.radius_i = radius_i[c];
    k.radius_j = radius_j[c];
    k.effective_radius = radius_i[c] * radius_j[c] / range;
    k.inverse_mass_i = inverse_mass_i[c];
    k.inverse_mass_j = inverse_mass_j[c];
    k.relative_velocity = get(velocity_x, velocity_y, velocity_z, c);
    k.angular_velocity_i = get(spin_i_x, spin_i_y, spin_i_z, c);
    k.angular_velocity_j = get(spin_j_x, spin_j_y, spin_j_z, c);
    k.relative_drift_velocity = get(drift_x, drift_y, drift_z, c);
    k.drift_angular_velocity_i = get(drift_spin_i_x, drift_spin_i_y, drift_spin_i_z, c);
    k.drift_angular_velocity_j = get(drift_spin_j_x, drift_spin_j_y, drift_spin_j_z, c);
    // One of the two terms is zero (see given_stiffness): a sum, where a select would leave a
    // branch around the load.
    k.normal_stiffness =
        given_stiffness + hertz_stiffness(effective_modulus[c], k.effective_radius);
    return k;
  }

  [[gnu::always_inline]] ContactHistory history(int c) const {
    return {{tangential_x[c], tangential_y[c], tangential_z[c]},
            {rolling_x[c], rolling_y[c], rolling_z[c]},
            normal_damping_power[c],
            tangential_damping_power[c]};
  }
  [[gnu::always_inline]] void set_history(int c, const ContactHistory& h) {
    set(tangential_x, tangential_y, tangential_z, c, h.tangential);
    set(rolling_x, rolling_y, rolling_z, c, h.rolling);
    normal_damping_power[c] = h.normal_damping_power;
    tangential_damping_power[c] = h.tangential_damping_power;
  }

  /// Stores what the law gave for pair c: its forces and its own part of the tally (a tally
  /// that began at zero), but for JKR's hysteresis (the JKR loop stores that itself).
  [[gnu::always_inline]] void set_result(int c, const PairForces& f, const ContactTally& t) {
    set(force_x, force_y, force_z, c, f.force_on_i);
    set(torque_i_x, torque_i_y, torque_i_z, c, f.torque_on_i);
    set(torque_j_x, torque_j_y, torque_j_z, c, f.torque_on_j);
    hertz_energy[c] = t.hertz_energy;
    cohesion_energy[c] = t.cohesion_energy;
    tangential_energy[c] = t.tangential_energy;
    rolling_energy[c] = t.rolling_energy;
    normal_damping[c] = t.normal_damping;
    tangential_damping[c] = t.tangential_damping;
    sliding[c] = t.sliding;
    rolling_slip[c] = t.rolling_slip;
    overlap_ratio[c] = t.max_overlap_ratio;
  }

  Vec3 force(int c) const { return {force_x[c], force_y[c], force_z[c]}; }
  Vec3 torque_i(int c) const { return {torque_i_x[c], torque_i_y[c], torque_i_z[c]}; }
  Vec3 torque_j(int c) const { return {torque_j_x[c], torque_j_y[c], torque_j_z[c]}; }

  [[gnu::always_inline]] static void set(double* x, double* y, double* z, int c, const Vec3& v) {
    x[c] = v.x, y[c] = v.y, z[c] = v.z;
  }
  [[gnu::always_inline]] static Vec3 get(const double* x, const double* y, const double* z, int c) {
    return {x[c], y[c], z[c]};
  }
};

// The loop of evaluate_batch for one cohesion kernel. (Each its own function: with two loops in
// one, GCC 12 left the cohesive one scalar, "control flow in loop".)
template <CohesionKernel Cohesion, class Law>
REGOLITH_VECTOR_CLONES void evaluate_pairs(const Law& law_given, ContactBatch& b, double dt) {
  // The law's parameters copied into this frame: the compiler then knows that the loop's stores
  // leave them alone, and computes what depends on them only (the springs' compliances, two
  // divisions) once, not for every vector of pairs.
  const ContactParameters parameters = *law_given.parameters;
  Law law = law_given;
  law.parameters = &parameters;
  const int size = b.size;
  // Every column is its own array and pair c touches only element c: no pair depends on another.
#pragma GCC ivdep
  for (int c = 0; c < size; ++c) {
    const PairKinematics k = b.kinematics(c);
    ContactHistory h = b.history(c);
    ContactTally t;
    double contact_radius = 0.0;
    if constexpr (Cohesion == CohesionKernel::jkr) contact_radius = b.contact_radius[c];
    const PairForces f = law.template evaluate<Cohesion>(k, h, contact_radius, dt, t);
    b.set_history(c, h);
    b.set_result(c, f, t);
    if constexpr (Cohesion == CohesionKernel::jkr) {
      b.contact_radius[c] = contact_radius;
      b.adhesion_hysteresis += t.adhesion_hysteresis;
    }
  }
}

/// Runs `law` on every pair of the batch: forces, torques and tallies into the output columns,
/// histories updated in place. Each pair is computed exactly as ContactLaw::evaluate computes it
/// alone (the same operations in the same order), so the vector width changes no bit.
template <class Law>
void evaluate_batch(const Law& law, ContactBatch& b, double dt) {
  // A loop each rather than a select per pair: without cohesion the pull's division is dropped,
  // and only JKR solves for a contact radius.
  if (law.parameters->jkr())
    evaluate_pairs<CohesionKernel::jkr>(law, b, dt);
  else if (law.parameters->cohesive())
    evaluate_pairs<CohesionKernel::pull>(law, b, dt);
  else
    evaluate_pairs<CohesionKernel::none>(law, b, dt);
}

}  // namespace regolith::contact
