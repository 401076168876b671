#pragma once

#include <cmath>

#include "core/vec3.hpp"

// Tangential and rolling springs with a Coulomb-type limit (Cundall & Strack 1979; the paper's
// "Granular Mechanics Model"). A spring vector accumulated since the contact began is first
// rotated into the current tangent plane (keeping its length), then extended by the relative
// motion of this step; if the restoring force or torque exceeds its limit the spring is
// shortened so the force sits on the limit.

namespace regolith::contact {

/// Rotates `spring` into the plane normal to the unit vector n, keeping its length.
inline Vec3 project_keep_length(const Vec3& spring, const Vec3& n) {
  const double along = dot(spring, n);
  if (along == 0.0) return spring;  // already in the plane (a spring not yet stretched, too)
  const double before = norm2(spring);
  Vec3 p = spring - along * n;
  const double after = norm2(p);
  if (after > 0.0) p *= std::sqrt(before / after);
  return p;
}

struct SpringResult {
  Vec3 force;    ///< restoring force (or torque) on the first body
  bool limited;  ///< the Coulomb-type limit was reached (gross sliding or rolling slip)
};

/// Updates `spring` by `increment` and returns -k spring + `damping` (the viscous part, e.g.
/// -gamma v_t), truncated to magnitude `limit`; a truncated spring is shortened to match.
inline SpringResult limited_spring(Vec3& spring, const Vec3& increment, double stiffness,
                                   const Vec3& damping, double limit) {
  spring += increment;
  Vec3 force = -stiffness * spring + damping;
  // Squared magnitudes first: a stuck contact, the common case, needs no square root.
  const double magnitude2 = norm2(force);
  if (magnitude2 <= limit * limit || magnitude2 == 0.0) return {force, false};
  const double magnitude = std::sqrt(magnitude2);
  if (magnitude <= limit) return {force, false};
  force *= limit / magnitude;
  // Spring length consistent with the limited force; stiffness 0 means no spring at all.
  if (stiffness > 0.0) spring = -(force - damping) / stiffness;
  return {force, true};
}

}  // namespace regolith::contact
