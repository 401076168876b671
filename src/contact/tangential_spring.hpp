#pragma once

#include <cmath>

#include "core/vec3.hpp"

// Tangential and rolling springs with a Coulomb-type limit (Cundall & Strack 1979; the paper's
// "Granular Mechanics Model"). A spring vector accumulated since the contact began is first
// rotated into the current tangent plane (keeping its length), then extended by the relative
// motion of this step; if the restoring force or torque exceeds its limit the spring is
// shortened so the force sits on the limit.

namespace regolith::contact {

/// num / den where `use`, else 1, never dividing by a den that `use` rules out: a select the
/// vectorised contact loop computes on every lane.
inline double ratio_or_one(bool use, double num, double den) {
  return use ? num / (use ? den : 1.0) : 1.0;
}

/// Rotates `spring` into the plane normal to the unit vector n, keeping its length. Free of
/// branches, so the batched contact loop runs it on several contacts at once: a spring already
/// in the plane (or not yet stretched) gives p == spring, after == before and a scale of exactly 1.
inline Vec3 project_keep_length(const Vec3& spring, const Vec3& n) {
  const double before = norm2(spring);
  const Vec3 p = spring - dot(spring, n) * n;
  const double after = norm2(p);
  return p * std::sqrt(ratio_or_one(after > 0.0, before, after));
}

/// 1 / k of a spring of stiffness k, or 0 for k = 0 (no spring at all).
inline double spring_compliance(double stiffness) {
  return stiffness > 0.0 ? 1.0 / stiffness : 0.0;
}

/// Updates `spring` by `increment` and sets `force` to -k spring + `damping` (the viscous part,
/// e.g. -gamma v_t), truncated to magnitude `limit`; a truncated spring is shortened to match.
/// Returns whether the limit was reached (gross sliding or rolling slip). Free of branches
/// (selects only), like project_keep_length.
inline bool limited_spring(Vec3& spring, const Vec3& increment, double stiffness,
                           const Vec3& damping, double limit, Vec3& force) {
  spring += increment;
  const Vec3 trial = -stiffness * spring + damping;
  const double magnitude = std::sqrt(norm2(trial));
  const bool limited = magnitude > limit;
  force = trial * ratio_or_one(limited, limit, magnitude);
  // Spring length consistent with the limited force; stiffness 0 means no spring at all. A
  // product by the compliance rather than three divisions by k: in the batch loop, whose
  // parameters are loop-invariant (contact/contact_batch.hpp), the compliance is computed once.
  const bool reset = limited && stiffness > 0.0;
  spring = select(reset, (damping - force) * spring_compliance(stiffness), spring);
  return limited;
}

}  // namespace regolith::contact
