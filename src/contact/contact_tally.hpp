#pragma once

#include <algorithm>
#include <cstddef>

// What the contact loop accumulates besides forces: stored elastic energy at this step and
// energy dissipated during it, by mechanism [J], plus contact statistics.

namespace regolith::contact {

struct ContactTally {
  double hertz_energy = 0.0;       ///< (2/5) k_n xi^(5/2) of grain-grain contacts
  double cohesion_energy = 0.0;    ///< -f_c xi: the cohesive pull is conservative while in contact
  double tangential_energy = 0.0;  ///< (1/2) k_t |s|^2
  double rolling_energy = 0.0;     ///< (1/2) k_r |phi|^2
  double normal_damping = 0.0;     ///< dissipated by the normal dashpots this step
  double tangential_damping = 0.0;
  double sliding = 0.0;            ///< Coulomb sliding (energy the friction limit removed)
  double rolling_slip = 0.0;       ///< rolling limit
  /// JKR adhesion: the stored energy lost where contacts formed or broke this step
  double adhesion_hysteresis = 0.0;
  double wall_energy = 0.0;        ///< Hertz energy of grain-wall contacts
  double wall_damping = 0.0;       ///< dissipated by the wall dashpots this step
  double max_overlap_ratio = 0.0;  ///< max xi / min(r_i, r_j)
  std::size_t contacts = 0;        ///< grain-grain contacts (xi > 0, or a JKR one in tension)
  std::size_t wall_contacts = 0;

  ContactTally& operator+=(const ContactTally& o) {
    hertz_energy += o.hertz_energy;
    cohesion_energy += o.cohesion_energy;
    tangential_energy += o.tangential_energy;
    rolling_energy += o.rolling_energy;
    normal_damping += o.normal_damping;
    tangential_damping += o.tangential_damping;
    sliding += o.sliding;
    rolling_slip += o.rolling_slip;
    adhesion_hysteresis += o.adhesion_hysteresis;
    wall_energy += o.wall_energy;
    wall_damping += o.wall_damping;
    max_overlap_ratio = std::max(max_overlap_ratio, o.max_overlap_ratio);
    contacts += o.contacts;
    wall_contacts += o.wall_contacts;
    return *this;
  }
};

}  // namespace regolith::contact
