#include "bare_kernel.hpp"

#include <cmath>

#include "contact/hertz.hpp"

namespace regolith::bench {

ContactList touching_pairs(const sim::Simulation& simulation, const contact::ContactParameters& p) {
  const sim::ParticleState& s = simulation.state();
  const auto& list = simulation.neighbors();
  ContactList out;
  for (std::size_t i = 0; i < s.owned; ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      const Vec3 d = s.position[j] - s.position[i];
      const double range = s.radius[i] + s.radius[j];
      const double dist = norm(d);
      if (dist >= range) continue;
      contact::PairKinematics k;
      k.normal = d / dist;
      k.overlap = range - dist;
      k.radius_i = s.radius[i];
      k.radius_j = s.radius[j];
      k.effective_radius = s.radius[i] * s.radius[j] / range;
      k.inverse_mass_i = s.inverse_mass[i];
      k.inverse_mass_j = s.inverse_mass[j];
      k.velocity_i = k.drift_velocity_i = s.velocity[i];
      k.velocity_j = k.drift_velocity_j = s.velocity[j];
      k.angular_velocity_i = k.drift_angular_velocity_i = s.angular_velocity[i];
      k.angular_velocity_j = k.drift_angular_velocity_j = s.angular_velocity[j];
      k.normal_stiffness =
          contact::hertz_stiffness(contact::effective_modulus(p.youngs_modulus, p.poisson_ratio,
                                                              p.youngs_modulus, p.poisson_ratio),
                                   k.effective_radius);
      out.pairs.push_back(k);
      out.histories.push_back(list.history(e));
    }
  }
  return out;
}

ContactList bed_contacts(const sim::ParticleState& bed, const BedBox& box) {
  auto sim = make_bed_simulation(bed, box, false, 1);
  sim->run(10);
  return touching_pairs(*sim, bed_contact());
}

double kernel_pass(const BedLaw& law, ContactList& contacts, double dt,
                   contact::ContactTally& tally) {
  double checksum = 0.0;
  for (std::size_t c = 0; c < contacts.pairs.size(); ++c) {
    const auto f = law.evaluate(contacts.pairs[c], contacts.histories[c], dt, tally);
    checksum += f.force_on_i.z + f.torque_on_i.x + f.torque_on_j.y;
  }
  return checksum;
}

}  // namespace regolith::bench
