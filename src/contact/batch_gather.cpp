#include "contact/batch_gather.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace regolith::contact {

namespace {

// GCC's generic vectors: the same source becomes AVX-512, AVX2 or SSE2 code in the clones of
// gather_columns, with no intrinsics and no processor test of our own. (The helpers pass
// vectors by value and are always inlined: -Wno-psabi, CMakeLists.txt.)
using Double2 = double __attribute__((vector_size(16)));
using Double4 = double __attribute__((vector_size(32)));

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(ContactHistory) == 8 * sizeof(double),
              "ContactHistory must be eight packed doubles");
static_assert(ContactBatch::capacity % 4 == 0, "the batch is filled four pairs at a time");

[[gnu::always_inline]] inline Double2 load2(const void* p) {
  Double2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline Double4 load4(const void* p) {
  Double4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline void store(double* column, int c, Double4 v) {
  std::memcpy(column + c, &v, sizeof v);
}

[[gnu::always_inline]] inline Double4 join(Double2 low, Double2 high) {
  return __builtin_shufflevector(low, high, 0, 1, 2, 3);
}

struct Columns {
  Double4 x, y, z;
};

// a[k[0]], ..., a[k[3]] as three columns. Each vector is read as (x, y) and (y, z), two loads
// that stay inside it.
[[gnu::always_inline]] inline Columns columns(const Vec3* a, const std::uint32_t* k) {
  const auto* p0 = reinterpret_cast<const char*>(a + k[0]);
  const auto* p1 = reinterpret_cast<const char*>(a + k[1]);
  const auto* p2 = reinterpret_cast<const char*>(a + k[2]);
  const auto* p3 = reinterpret_cast<const char*>(a + k[3]);
  constexpr std::size_t y = sizeof(double);
  const Double4 xy02 = join(load2(p0), load2(p2));  // x0 y0 x2 y2
  const Double4 xy13 = join(load2(p1), load2(p3));  // x1 y1 x3 y3
  const Double4 yz02 = join(load2(p0 + y), load2(p2 + y));
  const Double4 yz13 = join(load2(p1 + y), load2(p3 + y));
  return {__builtin_shufflevector(xy02, xy13, 0, 4, 2, 6),
          __builtin_shufflevector(xy02, xy13, 1, 5, 3, 7),
          __builtin_shufflevector(yz02, yz13, 1, 5, 3, 7)};
}

[[gnu::always_inline]] inline Double4 scalars(const double* a, const std::uint32_t* k) {
  return Double4{a[k[0]], a[k[1]], a[k[2]], a[k[3]]};
}

[[gnu::always_inline]] inline void store(double* x, double* y, double* z, int c, const Columns& v) {
  store(x, c, v.x);
  store(y, c, v.y);
  store(z, c, v.z);
}

// Rows r[0..3] of four doubles each as four columns.
[[gnu::always_inline]] inline void transpose(const Double4* r, Double4* out) {
  const Double4 even01 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6);
  const Double4 odd01 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
  const Double4 even23 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6);
  const Double4 odd23 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
  out[0] = __builtin_shufflevector(even01, even23, 0, 1, 4, 5);
  out[1] = __builtin_shufflevector(odd01, odd23, 0, 1, 4, 5);
  out[2] = __builtin_shufflevector(even01, even23, 2, 3, 6, 7);
  out[3] = __builtin_shufflevector(odd01, odd23, 2, 3, 6, 7);
}

[[gnu::always_inline]] inline Columns minus(const Columns& a, const Columns& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

// Both gathers: with or without the geometry (offset, squared distance, radii).
template <bool Geometry>
[[gnu::always_inline]] inline void gather(ContactBatch& b, const GrainColumns& g) {
  if (b.size == 0) return;
  const int padded = (b.size + 3) / 4 * 4;
  for (int c = b.size; c < padded; ++c) {
    b.entry[c] = b.entry[b.size - 1];
    b.grain_i[c] = b.grain_i[b.size - 1];
    b.grain_j[c] = b.grain_j[b.size - 1];
  }
  for (int c = 0; c < padded; c += 4) {
    const std::uint32_t* i = b.grain_i + c;
    const std::uint32_t* j = b.grain_j + c;
    if constexpr (Geometry) {
      const Columns offset = minus(columns(g.position, j), columns(g.position, i));
      store(b.offset_x, b.offset_y, b.offset_z, c, offset);
      // norm2's order of operations: the touch test's squared distance, to the bit.
      store(b.distance2, c, offset.x * offset.x + offset.y * offset.y + offset.z * offset.z);
      store(b.radius_i, c, scalars(g.radius, i));
      store(b.radius_j, c, scalars(g.radius, j));
    }
    if (g.inverse_mass != nullptr) {
      store(b.inverse_mass_i, c, scalars(g.inverse_mass, i));
      store(b.inverse_mass_j, c, scalars(g.inverse_mass, j));
    }
    store(b.velocity_x, b.velocity_y, b.velocity_z, c,
          minus(columns(g.velocity, i), columns(g.velocity, j)));
    store(b.spin_i_x, b.spin_i_y, b.spin_i_z, c, columns(g.angular_velocity, i));
    store(b.spin_j_x, b.spin_j_y, b.spin_j_z, c, columns(g.angular_velocity, j));
    store(b.drift_x, b.drift_y, b.drift_z, c,
          minus(columns(g.drift_velocity, i), columns(g.drift_velocity, j)));
    store(b.drift_spin_i_x, b.drift_spin_i_y, b.drift_spin_i_z, c,
          columns(g.drift_angular_velocity, i));
    store(b.drift_spin_j_x, b.drift_spin_j_y, b.drift_spin_j_z, c,
          columns(g.drift_angular_velocity, j));
    // The four histories, two halves of four doubles each, transposed into the eight columns.
    Double4 low[4], high[4];
    for (int l = 0; l < 4; ++l) {
      const auto* h = reinterpret_cast<const char*>(g.history + b.entry[c + l]);
      low[l] = load4(h);                        // t_x t_y t_z r_x
      high[l] = load4(h + 4 * sizeof(double));  // r_y r_z p_n p_t
    }
    Double4 first[4], second[4];
    transpose(low, first);
    transpose(high, second);
    store(b.tangential_x, c, first[0]);
    store(b.tangential_y, c, first[1]);
    store(b.tangential_z, c, first[2]);
    store(b.rolling_x, c, first[3]);
    store(b.rolling_y, c, second[0]);
    store(b.rolling_z, c, second[1]);
    store(b.normal_damping_power, c, second[2]);
    store(b.tangential_damping_power, c, second[3]);
    if (g.contact_radius != nullptr) {
      for (int l = 0; l < 4; ++l) b.contact_radius[c + l] = g.contact_radius[b.entry[c + l]];
    }
  }
}

}  // namespace

REGOLITH_VECTOR_CLONES void gather_columns(ContactBatch& b, const GrainColumns& g) {
  gather<true>(b, g);
}

REGOLITH_VECTOR_CLONES void gather_kinematics(ContactBatch& b, const GrainColumns& g) {
  gather<false>(b, g);
}

REGOLITH_VECTOR_CLONES void scatter_histories(const ContactBatch& b, ContactHistory* history,
                                              double* contact_radius) {
  const int full = b.size / 4 * 4;
  for (int c = 0; c < full; c += 4) {
    // The eight columns of four pairs, transposed back into their four histories: a 4 x 4
    // transpose is its own inverse.
    const Double4 first[4] = {load4(b.tangential_x + c), load4(b.tangential_y + c),
                              load4(b.tangential_z + c), load4(b.rolling_x + c)};
    const Double4 second[4] = {load4(b.rolling_y + c), load4(b.rolling_z + c),
                               load4(b.normal_damping_power + c),
                               load4(b.tangential_damping_power + c)};
    Double4 low[4], high[4];
    transpose(first, low);
    transpose(second, high);
    for (int l = 0; l < 4; ++l) {
      auto* h = reinterpret_cast<char*>(history + b.entry[c + l]);
      std::memcpy(h, &low[l], sizeof low[l]);
      std::memcpy(h + 4 * sizeof(double), &high[l], sizeof high[l]);
    }
  }
  // Not the padded lanes: they hold the last pair's history as it was gathered.
  for (int c = full; c < b.size; ++c) history[b.entry[c]] = b.history(c);
  if (contact_radius != nullptr) {
    for (int c = 0; c < b.size; ++c) contact_radius[b.entry[c]] = b.contact_radius[c];
  }
}

void scatter_forces(const ContactBatch& b, Vec3* force, Vec3* torque,
                    const std::uint32_t* cross_slot, Vec3* cross_force, Vec3* cross_torque) {
  if (b.size == 0) return;
  // No other pair of the batch touches grain i between its row's pairs (the half list's j
  // exceeds i), so its sums stay in registers, in the same order.
  std::uint32_t row = b.grain_i[0];
  Vec3 row_force = force[row];
  Vec3 row_torque = torque[row];
  for (int c = 0; c < b.size; ++c) {
    const std::uint32_t i = b.grain_i[c];
    const std::uint32_t j = b.grain_j[c];
    if (i != row) {
      force[row] = row_force;
      torque[row] = row_torque;
      row = i;
      row_force = force[i];
      row_torque = torque[i];
    }
    const Vec3 f = b.force(c);
    row_force += f;
    row_torque += b.torque_i(c);
    const std::uint32_t slot = cross_slot[b.entry[c]];
    if (slot == no_slot) {
      force[j] -= f;
      torque[j] += b.torque_j(c);
    } else {
      cross_force[slot] = -f;
      cross_torque[slot] = b.torque_j(c);
    }
  }
  force[row] = row_force;
  torque[row] = row_torque;
}

REGOLITH_VECTOR_CLONES void add_tallies(const ContactBatch& b, ContactTally& tally) {
  const double* const column[] = {b.hertz_energy,   b.cohesion_energy, b.tangential_energy,
                                  b.rolling_energy, b.normal_damping,  b.tangential_damping,
                                  b.sliding,        b.rolling_slip};
  constexpr int quantities = sizeof column / sizeof column[0];
  Double4 sum[quantities] = {};
  Double4 max_ratio = {};
  const int full = b.size / 4 * 4;
  for (int c = 0; c < full; c += 4) {
    for (int q = 0; q < quantities; ++q) sum[q] += load4(column[q] + c);
    const Double4 ratio = load4(b.overlap_ratio + c);
    max_ratio = max_ratio > ratio ? max_ratio : ratio;
  }
  for (int c = full; c < b.size; ++c) {
    for (int q = 0; q < quantities; ++q) sum[q][c - full] += column[q][c];
    max_ratio[c - full] = std::max(max_ratio[c - full], b.overlap_ratio[c]);
  }
  double* const total[quantities] = {
      &tally.hertz_energy,   &tally.cohesion_energy, &tally.tangential_energy,
      &tally.rolling_energy, &tally.normal_damping,  &tally.tangential_damping,
      &tally.sliding,        &tally.rolling_slip};
  for (int q = 0; q < quantities; ++q)
    *total[q] += (sum[q][0] + sum[q][1]) + (sum[q][2] + sum[q][3]);
  tally.max_overlap_ratio =
      std::max({tally.max_overlap_ratio, max_ratio[0], max_ratio[1], max_ratio[2], max_ratio[3]});
  if (!b.keeps_contact_radius) {
    tally.contacts += static_cast<std::size_t>(b.size);
    return;
  }
  // JKR: the batch also holds pairs within its reach that are not in contact; and the losses
  // of those that formed or broke, which its loop summed.
  for (int c = 0; c < b.size; ++c) tally.contacts += b.contact_radius[c] > 0.0 ? 1 : 0;
  tally.adhesion_hysteresis += b.adhesion_hysteresis;
}

}  // namespace regolith::contact
