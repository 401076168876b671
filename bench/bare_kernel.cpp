#include "bare_kernel.hpp"

#include <algorithm>
#include <memory>

#include "contact/hertz.hpp"

namespace regolith::bench {

namespace {

// Calls visit(e, i, j, offset, dist2) for every touching pair of the simulation's list, in list
// order.
template <class Visit>
void for_each_touching_pair(const sim::Simulation& simulation, Visit&& visit) {
  const state::ParticleState& s = simulation.state();
  const auto& list = simulation.neighbors();
  for (std::size_t i = 0; i < s.owned; ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      const Vec3 d = s.position[j] - s.position[i];
      const double range = s.radius[i] + s.radius[j];
      const double dist2 = norm2(d);
      if (dist2 < range * range) visit(e, i, j, d, dist2);
    }
  }
}

double bed_modulus(const contact::ContactParameters& p) {
  return contact::effective_modulus(p.youngs_modulus, p.poisson_ratio, p.youngs_modulus,
                                    p.poisson_ratio);
}

// The settled bed after 10 steps of the workload: its list built, its contacts' springs loaded.
std::unique_ptr<sim::Simulation> stepped_bed(const state::ParticleState& bed, const BedBox& box) {
  auto sim = make_bed_simulation(bed, box, false, 1);
  sim->run(10);
  return sim;
}

ContactPass contact_pass_of(const sim::Simulation& simulation,
                            const contact::ContactParameters& p) {
  const state::ParticleState& s = simulation.state();
  const auto& list = simulation.neighbors();
  ContactPass out;
  out.position = s.position;
  out.velocity = s.velocity;
  out.angular_velocity = s.angular_velocity;
  out.radius = s.radius;
  out.inverse_mass = s.inverse_mass;
  out.history.assign(list.histories(), list.histories() + list.entries());
  out.cross_slot.assign(list.entries(), contact::no_slot);
  out.force.assign(s.size(), Vec3{});
  out.torque.assign(s.size(), Vec3{});
  out.effective_modulus = bed_modulus(p);
  for_each_touching_pair(simulation,
                         [&](std::size_t e, std::size_t i, std::size_t j, const Vec3&, double) {
                           out.entry.push_back(static_cast<std::uint32_t>(e));
                           out.grain_i.push_back(static_cast<std::uint32_t>(i));
                           out.grain_j.push_back(static_cast<std::uint32_t>(j));
                         });
  return out;
}

}  // namespace

ContactList touching_pairs(const sim::Simulation& simulation, const contact::ContactParameters& p) {
  const state::ParticleState& s = simulation.state();
  const auto& list = simulation.neighbors();
  const double e_star = bed_modulus(p);
  ContactList out;
  for_each_touching_pair(
      simulation, [&](std::size_t e, std::size_t i, std::size_t j, const Vec3& d, double dist2) {
        if (out.batches.empty() || out.batches.back().full()) out.batches.emplace_back();
        // The end-of-step velocities stand in for the mid-step ones: the same work.
        out.batches.back().add(e, i, j, d, dist2, s.radius[i], s.radius[j], s.inverse_mass[i],
                               s.inverse_mass[j], e_star, s.velocity[i] - s.velocity[j],
                               s.angular_velocity[i], s.angular_velocity[j],
                               s.velocity[i] - s.velocity[j], s.angular_velocity[i],
                               s.angular_velocity[j], list.history(e));
        ++out.contacts;
      });
  return out;
}

ContactPass bed_contact_pass(const state::ParticleState& bed, const BedBox& box) {
  return contact_pass_of(*stepped_bed(bed, box), bed_contact());
}

double contact_pass(const BedLaw& law, ContactPass& pass, double dt) {
  std::fill(pass.force.begin(), pass.force.end(), Vec3{});
  std::fill(pass.torque.begin(), pass.torque.end(), Vec3{});
  // The end-of-step velocities stand in for the mid-step ones: the same work. No masses for a
  // law that does not read them, as in the engine's pair loop.
  const bool masses = BedLaw::uses_mass;
  const contact::GrainColumns grains{pass.position.data(),
                                     pass.velocity.data(),
                                     pass.angular_velocity.data(),
                                     pass.velocity.data(),
                                     pass.angular_velocity.data(),
                                     pass.radius.data(),
                                     masses ? pass.inverse_mass.data() : nullptr,
                                     pass.history.data()};
  contact::ContactBatch batch;
  if (!masses) batch.zero_masses();
  contact::ContactTally tally;
  auto run_batch = [&] {
    contact::gather_columns(batch, grains);
    contact::evaluate_batch(law, batch, dt);
    contact::add_tallies(batch, tally);
    contact::scatter_histories(batch, pass.history.data());
    contact::scatter_forces(batch, pass.force.data(), pass.torque.data(), pass.cross_slot.data(),
                            nullptr, nullptr);
    batch.size = 0;
  };
  for (std::size_t c = 0; c < pass.entry.size(); ++c) {
    batch.add_pair(pass.entry[c], pass.grain_i[c], pass.grain_j[c], pass.effective_modulus);
    if (batch.full()) run_batch();
  }
  if (batch.size > 0) run_batch();
  // (The forces and histories stay in `pass`, which outlives the call: their stores are kept.)
  return tally.hertz_energy + tally.sliding;
}

ContactList bed_contacts(const state::ParticleState& bed, const BedBox& box) {
  return touching_pairs(*stepped_bed(bed, box), bed_contact());
}

double kernel_pass(const BedLaw& law, ContactList& contacts, double dt) {
  double checksum = 0.0;
  for (auto& batch : contacts.batches) {
    contact::evaluate_batch(law, batch, dt);
    for (int c = 0; c < batch.size; ++c) {
      checksum += batch.force_z[c] + batch.torque_i_x[c] + batch.torque_j_y[c];
    }
  }
  return checksum;
}

}  // namespace regolith::bench
