#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "contact/batch_gather.hpp"
#include "contact/contact_batch.hpp"
#include "core/random.hpp"

// gather_columns (contact/batch_gather.hpp) fills a batch four pairs at a time with shuffles;
// the pair loop used to fill it one pair at a time with ContactBatch::add. Both must give every
// input column the same bits, for any batch size (a partial last group of four included), so
// the engine's results do not depend on which fills the batch. gather_kinematics, the pair
// loop's, leaves the geometry to the touch search and must fill the rest the same.

namespace regolith::testing {
namespace {

Vec3 random_vector(RandomStream& random, double scale) {
  return {random.uniform(-scale, scale), random.uniform(-scale, scale),
          random.uniform(-scale, scale)};
}

struct Grains {
  std::vector<Vec3> position, velocity, spin, drift_velocity, drift_spin;
  std::vector<double> radius, inverse_mass;
  std::vector<contact::ContactHistory> history;

  contact::GrainColumns columns() const {
    return {position.data(),   velocity.data(), spin.data(),         drift_velocity.data(),
            drift_spin.data(), radius.data(),   inverse_mass.data(), history.data()};
  }
};

Grains random_grains(std::size_t n, std::size_t entries, std::uint64_t seed) {
  RandomStream random(seed);
  Grains g;
  for (std::size_t k = 0; k < n; ++k) {
    g.position.push_back(random_vector(random, 1.0));
    g.velocity.push_back(random_vector(random, 0.1));
    g.spin.push_back(random_vector(random, 5.0));
    g.drift_velocity.push_back(random_vector(random, 0.1));
    g.drift_spin.push_back(random_vector(random, 5.0));
    g.radius.push_back(random.uniform(0.01, 0.015));
    g.inverse_mass.push_back(k % 5 == 0 ? 0.0 : 1.0 / random.uniform(0.01, 0.05));
  }
  for (std::size_t e = 0; e < entries; ++e) {
    g.history.push_back({random_vector(random, 1e-4), random_vector(random, 1e-2),
                         random.uniform(-1e-3, 1e-3), random.uniform(0.0, 1e-3)});
  }
  return g;
}

// Every input column of a batch (a table, five columns a row).
// clang-format off
std::array<const double*, 35> inputs(const contact::ContactBatch& b) {
  return {b.offset_x,       b.offset_y,       b.offset_z,       b.distance2,      b.radius_i,
          b.radius_j,       b.inverse_mass_i, b.inverse_mass_j, b.effective_modulus,
          b.velocity_x,     b.velocity_y,     b.velocity_z,     b.spin_i_x,       b.spin_i_y,
          b.spin_i_z,       b.spin_j_x,       b.spin_j_y,       b.spin_j_z,       b.drift_x,
          b.drift_y,        b.drift_z,        b.drift_spin_i_x, b.drift_spin_i_y, b.drift_spin_i_z,
          b.drift_spin_j_x, b.drift_spin_j_y, b.drift_spin_j_z, b.tangential_x,   b.tangential_y,
          b.tangential_z,   b.rolling_x,      b.rolling_y,      b.rolling_z,
          b.normal_damping_power, b.tangential_damping_power};
}
// clang-format on

// Each input column of the first `size` pairs, as raw bytes.
bool same_inputs(const contact::ContactBatch& a, const contact::ContactBatch& b, int size) {
  const auto columns_a = inputs(a);
  const auto columns_b = inputs(b);
  const auto n = static_cast<std::size_t>(size);
  for (std::size_t k = 0; k < columns_a.size(); ++k) {
    if (std::memcmp(columns_a[k], columns_b[k], sizeof(double) * n) != 0) return false;
  }
  return std::memcmp(a.entry, b.entry, sizeof(std::uint32_t) * n) == 0 &&
         std::memcmp(a.grain_i, b.grain_i, sizeof(std::uint32_t) * n) == 0 &&
         std::memcmp(a.grain_j, b.grain_j, sizeof(std::uint32_t) * n) == 0;
}

TEST(BatchGather, FillsEveryColumnAsAddDoesForAnyBatchSize) {
  const std::size_t n = 300, entries = 900;
  const Grains g = random_grains(n, entries, 3);
  RandomStream random(11);
  for (const int size : {1, 2, 3, 4, 5, 7, 33, contact::ContactBatch::capacity}) {
    contact::ContactBatch one_by_one, gathered;
    for (int c = 0; c < size; ++c) {
      const std::size_t i = static_cast<std::size_t>(random.next() % n);
      const std::size_t j = static_cast<std::size_t>(random.next() % n);
      const std::size_t e = static_cast<std::size_t>(random.next() % entries);
      const double e_star = random.uniform(1e6, 1e7);
      const Vec3 d = g.position[j] - g.position[i];
      one_by_one.add(e, i, j, d, norm2(d), g.radius[i], g.radius[j], g.inverse_mass[i],
                     g.inverse_mass[j], e_star, g.velocity[i] - g.velocity[j], g.spin[i], g.spin[j],
                     g.drift_velocity[i] - g.drift_velocity[j], g.drift_spin[i], g.drift_spin[j],
                     g.history[e]);
      gathered.add_pair(e, i, j, e_star);
    }
    contact::gather_columns(gathered, g.columns());
    EXPECT_EQ(gathered.size, size);
    EXPECT_TRUE(same_inputs(one_by_one, gathered, size)) << size << " pairs";
    // The pair loop's gather: the geometry is the touch search's (here the one-by-one batch's),
    // and everything else as gather_columns gathers it.
    contact::ContactBatch kinematics;
    for (int c = 0; c < size; ++c) {
      kinematics.add_pair(one_by_one.entry[c], one_by_one.grain_i[c], one_by_one.grain_j[c],
                          one_by_one.effective_modulus[c]);
      kinematics.offset_x[c] = one_by_one.offset_x[c];
      kinematics.offset_y[c] = one_by_one.offset_y[c];
      kinematics.offset_z[c] = one_by_one.offset_z[c];
      kinematics.distance2[c] = one_by_one.distance2[c];
      kinematics.radius_i[c] = one_by_one.radius_i[c];
      kinematics.radius_j[c] = one_by_one.radius_j[c];
    }
    contact::gather_kinematics(kinematics, g.columns());
    EXPECT_TRUE(same_inputs(one_by_one, kinematics, size)) << size << " pairs, kinematics only";
  }
}

bool same_bits(const contact::ContactHistory& a, const contact::ContactHistory& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// scatter_histories writes four histories at a time from the columns: each batch pair's entry
// gets its column values, bit for bit; no other entry is written, and the padded lanes past
// size (which gather_columns filled with the last pair's old history) are not written back.
TEST(BatchGather, ScattersEachPairsHistoryToItsEntryAndNoOther) {
  const std::size_t n = 50, entries = 400;
  const Grains g = random_grains(n, entries, 5);
  RandomStream random(29);
  for (const int size : {1, 3, 4, 5, 31, contact::ContactBatch::capacity}) {
    contact::ContactBatch batch;
    std::vector<std::size_t> chosen;  // distinct entries, as a batch's are
    while (static_cast<int>(chosen.size()) < size) {
      const std::size_t e = static_cast<std::size_t>(random.next() % entries);
      if (std::find(chosen.begin(), chosen.end(), e) != chosen.end()) continue;
      chosen.push_back(e);
      batch.add_pair(e, random.next() % n, random.next() % n, 1e7);
    }
    contact::gather_columns(batch, g.columns());
    // What the contact law would do: every pair's history changed.
    for (int c = 0; c < size; ++c) {
      batch.set_history(c, {random_vector(random, 1e-4), random_vector(random, 1e-2),
                            random.uniform(-1e-3, 1e-3), random.uniform(0.0, 1e-3)});
    }
    std::vector<contact::ContactHistory> history = g.history;
    contact::scatter_histories(batch, history.data());
    for (std::size_t e = 0; e < entries; ++e) {
      const auto it = std::find(chosen.begin(), chosen.end(), e);
      const contact::ContactHistory expected =
          it == chosen.end() ? g.history[e] : batch.history(static_cast<int>(it - chosen.begin()));
      EXPECT_TRUE(same_bits(history[e], expected)) << size << " pairs, entry " << e;
    }
  }
}

// add_tallies sums in four interleaved partial sums instead of pair by pair: the same sums to
// rounding (a few ulps of the largest term over 64 terms), the same maximum and count exactly.
TEST(BatchGather, TalliesMatchThePairByPairSumsForAnyBatchSize) {
  RandomStream random(23);
  for (const int size : {1, 3, 4, 6, 29, contact::ContactBatch::capacity}) {
    contact::ContactBatch batch;
    batch.size = size;
    contact::ContactTally pair_by_pair;
    pair_by_pair.hertz_energy = 0.5;  // what the block held before this batch
    for (int c = 0; c < size; ++c) {
      contact::ContactTally t;
      t.hertz_energy = random.uniform(0.0, 1e-3);
      t.cohesion_energy = -random.uniform(0.0, 1e-4);
      t.tangential_energy = random.uniform(0.0, 1e-5);
      t.rolling_energy = random.uniform(0.0, 1e-6);
      t.normal_damping = random.uniform(-1e-6, 1e-6);
      t.tangential_damping = random.uniform(0.0, 1e-7);
      t.sliding = random.uniform() < 0.3 ? random.uniform(0.0, 1e-7) : 0.0;
      t.rolling_slip = random.uniform() < 0.3 ? random.uniform(0.0, 1e-8) : 0.0;
      t.max_overlap_ratio = random.uniform(0.0, 0.02);
      t.contacts = 1;
      batch.set_result(c, contact::PairForces{}, t);
      pair_by_pair += t;
    }
    contact::ContactTally vectorised;
    vectorised.hertz_energy = 0.5;
    contact::add_tallies(batch, vectorised);
    // Two orders of summing n terms differ by at most about 2 n eps sum|x| (each order's error
    // is below n eps sum|x|); n = 64 plus the starting value, and 4 n eps leaves a margin of 2.
    // Terms of one sign: sum|x| is |sum|, a relative bound. normal_damping has both signs:
    // sum|x| < 64 x 1e-6, an absolute bound.
    const double tolerance = 64 * 4 * std::numeric_limits<double>::epsilon();
    auto close = [&](double a, double b) { return std::abs(a - b) <= tolerance * std::abs(b); };
    EXPECT_TRUE(close(vectorised.hertz_energy, pair_by_pair.hertz_energy)) << size;
    EXPECT_TRUE(close(vectorised.cohesion_energy, pair_by_pair.cohesion_energy)) << size;
    EXPECT_TRUE(close(vectorised.tangential_energy, pair_by_pair.tangential_energy)) << size;
    EXPECT_TRUE(close(vectorised.rolling_energy, pair_by_pair.rolling_energy)) << size;
    EXPECT_NEAR(vectorised.normal_damping, pair_by_pair.normal_damping, 64 * 1e-6 * tolerance)
        << size;
    EXPECT_TRUE(close(vectorised.tangential_damping, pair_by_pair.tangential_damping)) << size;
    EXPECT_TRUE(close(vectorised.sliding, pair_by_pair.sliding)) << size;
    EXPECT_TRUE(close(vectorised.rolling_slip, pair_by_pair.rolling_slip)) << size;
    EXPECT_EQ(vectorised.max_overlap_ratio, pair_by_pair.max_overlap_ratio) << size;
    EXPECT_EQ(vectorised.contacts, pair_by_pair.contacts) << size;
  }
}

TEST(BatchGather, AddsEachPairsForcesToBothGrainsOrToItsSlotInListOrder) {
  // Rows in list order (the half list: j > i; a ghost's index is past every grain's), some
  // entries with a slot (their j in another block, or a ghost).
  const std::uint32_t rows[] = {0, 0, 1, 3, 3, 3, 4, 6};
  const std::uint32_t neighbors[] = {1, 2, 3, 4, 5, 9, 6, 7};
  const std::uint32_t slots[] = {contact::no_slot, 0, contact::no_slot, contact::no_slot, 1, 2,
                                 contact::no_slot, 3};
  constexpr int pairs = sizeof rows / sizeof rows[0];
  constexpr std::size_t grains = 10;
  RandomStream random(11);
  contact::ContactBatch batch;
  for (int c = 0; c < pairs; ++c) {
    batch.add_pair(c, rows[c], neighbors[c], 0.0);
    batch.set_result(
        c, {random_vector(random, 1.0), random_vector(random, 1e-2), random_vector(random, 1e-2)},
        {});
  }
  std::vector<Vec3> force(grains), torque(grains);
  for (std::size_t g = 0; g < grains; ++g) {
    force[g] = random_vector(random, 1.0);  // what the grains held before this batch
    torque[g] = random_vector(random, 1e-2);
  }
  // One pair at a time, in list order.
  std::vector<Vec3> want_force = force, want_torque = torque;
  std::vector<Vec3> want_slot_force(4, Vec3{-1, -1, -1}), want_slot_torque = want_slot_force;
  for (int c = 0; c < pairs; ++c) {
    want_force[rows[c]] += batch.force(c);
    want_torque[rows[c]] += batch.torque_i(c);
    if (slots[c] == contact::no_slot) {
      want_force[neighbors[c]] -= batch.force(c);
      want_torque[neighbors[c]] += batch.torque_j(c);
    } else {
      want_slot_force[slots[c]] = -batch.force(c);
      want_slot_torque[slots[c]] = batch.torque_j(c);
    }
  }
  std::vector<Vec3> slot_force(4, Vec3{-1, -1, -1}), slot_torque = slot_force;
  contact::scatter_forces(batch, force.data(), torque.data(), slots, slot_force.data(),
                          slot_torque.data());
  auto same = [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  for (std::size_t g = 0; g < grains; ++g) {
    EXPECT_TRUE(same(force[g], want_force[g])) << "grain " << g;
    EXPECT_TRUE(same(torque[g], want_torque[g])) << "grain " << g;
  }
  for (std::size_t m = 0; m < 4; ++m) {
    EXPECT_TRUE(same(slot_force[m], want_slot_force[m])) << "slot " << m;
    EXPECT_TRUE(same(slot_torque[m], want_slot_torque[m])) << "slot " << m;
  }
}

TEST(BatchGather, LeavesAnEmptyBatchAlone) {
  const Grains g = random_grains(4, 4, 5);
  contact::ContactBatch batch;
  contact::gather_columns(batch, g.columns());
  EXPECT_EQ(batch.size, 0);
}

}  // namespace
}  // namespace regolith::testing
