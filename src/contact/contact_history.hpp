#pragma once

#include "core/vec3.hpp"

namespace regolith::contact {

/// What a contact remembers between steps, from the step it began: the tangential spring
/// displacement [m] and the accumulated relative rolling rotation [rad], both kept in the
/// current tangent plane.
struct ContactHistory {
  Vec3 tangential;
  Vec3 rolling;
};

}  // namespace regolith::contact
