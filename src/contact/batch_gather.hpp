#pragma once

#include <cstdint>

#include "contact/contact_batch.hpp"
#include "contact/contact_history.hpp"
#include "contact/contact_tally.hpp"
#include "core/vec3.hpp"

// Filling a batch's input columns from the grains, four pairs at a time. The pair loop first
// notes only which pairs touch (their list entry, grains and E*); this then reads each grain's
// vectors with two 16-byte loads and turns four of them into three column vectors with a few
// shuffles, so a vector takes one store where a pair at a time took one store per component.
// The values are the same as ContactBatch::add's, to the bit (the same subtractions and the same
// sum for the squared distance), so the results do not change. The batch's energy tallies are
// summed here too, four pairs per vector, and its results written back: the histories to their
// list entries, the forces and torques to the grains (or to slots).

namespace regolith::contact {

/// The engine's columns the pairs are gathered from: grains by index, histories by list entry.
struct GrainColumns {
  const Vec3* position;
  const Vec3* velocity;          ///< predicted end-of-step velocity
  const Vec3* angular_velocity;  ///< the same for the spin
  const Vec3* drift_velocity;    ///< mid-step velocity (the drift's)
  const Vec3* drift_angular_velocity;
  const double* radius;
  /// Null where the contact law does not read the masses (ContactLaw::uses_mass): the batch's
  /// inverse-mass columns are then left as they are.
  const double* inverse_mass;
  const ContactHistory* history;
  /// JKR's contact radii by list entry (NeighborList::contact_radii); null for any other law.
  const double* contact_radius = nullptr;
};

/// Fills every input column of the batch's pairs but effective_modulus from their entry, grain_i
/// and grain_j (see ContactBatch::add_pair). Lanes past `size`, up to the next multiple of four,
/// repeat the last pair: evaluate_batch never reads them.
void gather_columns(ContactBatch& batch, const GrainColumns& grains);

/// The same but for the geometry (offset, distance2, radius_i, radius_j), which the pair loop's
/// touch search has written already (sim/touch_search.hpp); those columns are left alone.
void gather_kinematics(ContactBatch& batch, const GrainColumns& grains);

/// Writes the batch's histories (updated by evaluate_batch) back to their list entries, four
/// pairs at a time: the same values as one pair at a time, in fewer instructions; and, unless
/// null, JKR's contact radii.
void scatter_histories(const ContactBatch& batch, ContactHistory* history,
                       double* contact_radius = nullptr);

/// A list entry whose pair adds its force to grain j directly (see scatter_forces).
inline constexpr std::uint32_t no_slot = 0xFFFFFFFFu;

/// Adds the batch's forces and torques to its grains in the order the pairs were gathered: on
/// grain i, and on grain j, or, where cross_slot[entry] is not no_slot, into that slot of
/// cross_force and cross_torque instead (a grain of another block, or a ghost). A
/// batch's pairs come in list order, so grain i's sum runs in registers until its row ends.
void scatter_forces(const ContactBatch& batch, Vec3* force, Vec3* torque,
                    const std::uint32_t* cross_slot, Vec3* cross_force, Vec3* cross_torque);

/// Adds the tally of the batch's pairs to `tally`, each quantity in four partial sums (pair c
/// into sum c % 4, one vector add per four pairs) combined as (s0 + s1) + (s2 + s3): a fixed
/// order for a given batch, and batches do not depend on the thread count.
void add_tallies(const ContactBatch& batch, ContactTally& tally);

}  // namespace regolith::contact
