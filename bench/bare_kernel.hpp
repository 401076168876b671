#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bed_workload.hpp"
#include "contact/batch_gather.hpp"
#include "contact/contact_batch.hpp"
#include "contact/contact_law.hpp"
#include "sim/simulation.hpp"

// The bare contact-force kernel in two readings. kernel_pass: the workload's contact law over a
// bed's own contacts, with the inputs already gathered into batches (contact/contact_batch.hpp),
// no neighbour traversal and no force scattering; what a step costs beyond it is the price of
// the engine around the law. contact_pass: the same contacts gathered from the grains' columns
// and their forces added back onto the grains, what any code's force kernel over a contact list
// must do; what a step costs beyond it is the search of the neighbour list for the pairs that
// touch, the list's upkeep, the integration and the walls.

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
ContactList bed_contacts(const state::ParticleState& bed, const BedBox& box);

/// One pass of `law` over every pair (histories updated as in a step); returns a checksum of the
/// forces so the compiler cannot drop the work.
double kernel_pass(const BedLaw& law, ContactList& contacts, double dt);

/// The contact-force pass over a bed's contact list: the touching pairs in list order, each
/// gathered from the grains' columns, run through the law and added back onto the grains, as the
/// engine's pair loop does for them; no search among the list's pairs for those that touch, no
/// neighbour list, no integration, no walls. A second reading of "the bare kernel" beside
/// kernel_pass (the law alone on columns already gathered).
struct ContactPass {
  std::vector<Vec3> position, velocity, angular_velocity;  ///< the grains' columns, ghosts included
  std::vector<double> radius, inverse_mass;
  std::vector<contact::ContactHistory> history;  ///< by list entry
  std::vector<std::uint32_t> cross_slot;         ///< by list entry: every one contact::no_slot
  std::vector<std::uint32_t> entry, grain_i, grain_j;  ///< the touching pairs, in list order
  std::vector<Vec3> force, torque;
  double effective_modulus = 0.0;
};

/// The settled bed's contact pass after 10 steps of the workload (like bed_contacts).
ContactPass bed_contact_pass(const state::ParticleState& bed, const BedBox& box);

/// One contact-force pass (forces zeroed first, histories updated as in a step); returns a
/// checksum of its tally (the forces stay in `pass`).
double contact_pass(const BedLaw& law, ContactPass& pass, double dt);

}  // namespace regolith::bench
