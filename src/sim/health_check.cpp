#include "sim/health_check.hpp"

#include <cmath>

#include <fmt/format.h>

namespace regolith::sim {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

std::optional<std::string> nonfinite_grain(const state::ParticleState& s) {
  for (std::size_t i = 0; i < s.owned; ++i) {
    const char* what = !finite(s.position[i])           ? "position"
                       : !finite(s.velocity[i])         ? "velocity"
                       : !finite(s.angular_velocity[i]) ? "angular velocity"
                                                        : nullptr;
    if (!what) continue;
    const Vec3& v = what[0] == 'p' ? s.position[i] : what[0] == 'v' ? s.velocity[i]
                                                                    : s.angular_velocity[i];
    return fmt::format("grain {} has a non-finite {} ({}, {}, {})", s.id[i], what, v.x, v.y, v.z);
  }
  return std::nullopt;
}

HealthCheck::HealthCheck(const state::ParticleState& state, const EnergyLedger& start, double speed,
                         double factor)
    : reference_total_(start.total()), factor_(factor) {
  double magnitudes = 0.0;
  for_each_ledger_entry(start, [&](const char*, double v) {
    if (std::isfinite(v)) magnitudes += std::abs(v);
  });
  double mobile_mass = 0.0;
  for (std::size_t i = 0; i < state.owned; ++i) {
    if (!state.fixed[i]) mobile_mass += state.mass[i];
  }
  scale_ = magnitudes + 0.5 * mobile_mass * speed * speed;
}

std::optional<std::string> HealthCheck::diagnose(const state::ParticleState& state,
                                                 const EnergyLedger& now) const {
  if (auto grain = nonfinite_grain(state)) return grain;
  std::optional<std::string> bad;
  for_each_ledger_entry(now, [&](const char* name, double v) {
    if (!bad && !std::isfinite(v)) bad = fmt::format("the energy ledger's {} is {}", name, v);
  });
  if (bad) return bad;
  const double rise = now.total() - reference_total_;
  if (scale_ > 0.0 && rise > factor_ * scale_) {
    return fmt::format(
        "the total energy rose by {:.4g} J with no source, {:.3g} times the energy scale the run "
        "started with ({:.4g} J): the integration has blown up (a time step too large for the "
        "contact stiffness, or grains that start deep inside each other)",
        rise, rise / scale_, scale_);
  }
  return std::nullopt;
}

void HealthCheck::require(const state::ParticleState& state, const EnergyLedger& now,
                          std::uint64_t step) const {
  if (auto diagnosis = diagnose(state, now)) {
    throw RunDiverged(fmt::format("the run diverged at step {}, t = {:.9g} s: {}", step, now.time,
                                  *diagnosis));
  }
}

}  // namespace regolith::sim
