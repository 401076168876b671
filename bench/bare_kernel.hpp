#pragma once

#include <cstddef>
#include <vector>

#include "bed_workload.hpp"
#include "contact/contact_batch.hpp"
#include "contact/contact_law.hpp"
#include "sim/simulation.hpp"

// The bare contact-force kernel: the workload's contact law evaluated over a bed's own contacts,
// with the inputs already gathered into batches (contact/contact_batch.hpp), no neighbour
// traversal and no force scattering. What a step costs beyond this is the price of the engine
// around the law.

namespace regolith::bench {

using BedLaw = contact::ContactLaw<contact::LinearDashpot, contact::LimitForce::total, false>;

struct ContactList {
  std::vector<contact::ContactBatch> batches;  ///< full batches, the last one partly
  std::size_t contacts = 0;
};

/// The touching pairs of the simulation's current state with their histories (grains of one
/// material, that of `p`), in list order.
ContactList touching_pairs(const sim::Simulation& simulation, const contact::ContactParameters& p);

/// The settled bed's touching pairs after 10 steps of the workload (bench/bed_workload.hpp).
ContactList bed_contacts(const sim::ParticleState& bed, const BedBox& box);

/// One pass of `law` over every pair (histories updated as in a step); returns a checksum of the
/// forces so the compiler cannot drop the work.
double kernel_pass(const BedLaw& law, ContactList& contacts, double dt);

}  // namespace regolith::bench
