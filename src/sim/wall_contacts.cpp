#include "sim/wall_contacts.hpp"

#include <algorithm>

#include "contact/hertz.hpp"
#include "core/flat_columns.hpp"
#include "core/vector_clones.hpp"

namespace regolith::sim {

namespace {

// The tally's sums, in locals: through a reference, every store to a force could be one to the
// tally, and each sum would wait on the last one's store.
struct WallSums {
  double energy, damping, max_ratio;
  std::size_t contacts;
};

// One grain, as the vector loop computes each lane: the loop's end.
[[gnu::always_inline]] inline void add_one(const WallContactColumns& c, std::size_t i,
                                           double distance, const Vec3& n, WallSums& sums) {
  const double xi = c.radius[i] - distance;
  if (xi <= 0.0 || c.fixed[i]) return;
  const double kn = c.given_stiffness > 0.0
                        ? c.given_stiffness
                        : contact::hertz_stiffness(c.wall_modulus[c.material[i]], c.radius[i]);
  const double rate = -dot(c.velocity[i], n);
  const double f_hertz = contact::hertz_force(xi, kn);
  const double f = std::max(0.0, f_hertz + c.damping * rate);
  c.force[i] += f * n;
  sums.energy += contact::hertz_energy(xi, kn);
  sums.damping += (f - f_hertz) * rate * c.time_step;
  sums.max_ratio = std::max(sums.max_ratio, xi / c.radius[i]);
  ++sums.contacts;
}

// wall_contacts_loop, in one version per instruction set.
#define REGOLITH_VECTOR_VERSIONED "sim/wall_contact_loop.inc"
#include "core/vector_versions.inc"

}  // namespace

void add_wall_contacts(const WallContactColumns& columns, std::size_t begin, std::size_t end,
                       const double* distance, const Vec3* normal, contact::ContactTally& tally) {
  WallSums sums{tally.wall_energy, tally.wall_damping, tally.max_overlap_ratio,
                tally.wall_contacts};
  wall_contacts_loop(columns, begin, end, distance, normal, sums);
  tally.wall_energy = sums.energy;
  tally.wall_damping = sums.damping;
  tally.max_overlap_ratio = sums.max_ratio;
  tally.wall_contacts = sums.contacts;
}

}  // namespace regolith::sim
