#pragma once

#include "core/vec3.hpp"

namespace regolith::contact {

/// What a contact remembers between steps, from the step it began: the tangential spring
/// displacement [m] and the accumulated relative rolling rotation [rad], both kept in the
/// current tangent plane; and the dashpots' power at the last step [W], so the energy ledger
/// integrates dissipation by the trapezoidal rule (second order, like the integrator).
/// JKR adhesion keeps one value more, its contact radius, in a slice of its own beside these
/// (NeighborList::contact_radii, present only with JKR): the laws without it move no more bytes.
struct ContactHistory {
  Vec3 tangential;
  Vec3 rolling;
  double normal_damping_power = 0.0;
  double tangential_damping_power = 0.0;

  bool operator==(const ContactHistory&) const = default;
};

}  // namespace regolith::contact
