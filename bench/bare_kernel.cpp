#include "bare_kernel.hpp"

#include "contact/hertz.hpp"

namespace regolith::bench {

ContactList touching_pairs(const sim::Simulation& simulation, const contact::ContactParameters& p) {
  const sim::ParticleState& s = simulation.state();
  const auto& list = simulation.neighbors();
  const double e_star = contact::effective_modulus(p.youngs_modulus, p.poisson_ratio,
                                                   p.youngs_modulus, p.poisson_ratio);
  ContactList out;
  for (std::size_t i = 0; i < s.owned; ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      const Vec3 d = s.position[j] - s.position[i];
      const double range = s.radius[i] + s.radius[j];
      const double dist2 = norm2(d);
      if (dist2 >= range * range) continue;
      if (out.batches.empty() || out.batches.back().full()) out.batches.emplace_back();
      // The end-of-step velocities stand in for the mid-step ones: the same work.
      out.batches.back().add(e, i, j, d, dist2, s.radius[i], s.radius[j], s.inverse_mass[i],
                             s.inverse_mass[j], e_star, s.velocity[i] - s.velocity[j],
                             s.angular_velocity[i], s.angular_velocity[j],
                             s.velocity[i] - s.velocity[j], s.angular_velocity[i],
                             s.angular_velocity[j], list.history(e));
      ++out.contacts;
    }
  }
  return out;
}

ContactList bed_contacts(const sim::ParticleState& bed, const BedBox& box) {
  auto sim = make_bed_simulation(bed, box, false, 1);
  sim->run(10);
  return touching_pairs(*sim, bed_contact());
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
