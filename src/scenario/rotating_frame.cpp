#include "scenario/rotating_frame.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::scenario {

SpinSchedule SpinSchedule::constant(double omega) {
  return {[omega](double) { return omega; }, [](double) { return 0.0; }};
}

RotatingFrameField::RotatingFrameField(RotatingFrameOptions options, SpinSchedule spin)
    : options_(options), spin_(std::move(spin)) {
  require_positive("reference_radius", options_.reference_radius, "m");
}

void RotatingFrameField::add_forces(const sim::ParticleState& s, double time,
                                    dynamics::GrainRange grains, std::vector<Vec3>& force) const {
  const double omega = spin_.rate(time);
  const double omega_rate = spin_.acceleration(time);
  for (std::size_t i = grains.begin; i < grains.end; ++i) {
    if (s.fixed[i]) continue;
    const auto f = frame_forces(s.mass[i], s.position[i], s.velocity[i], omega, omega_rate,
                                options_.reference_radius);
    // Summed here, then added once: three read-modify-writes of force[i] in a row each waited
    // on the last (the loop's costliest instructions in a profile of the lune).
    Vec3 total{};
    if (options_.centrifugal) total += f.centrifugal;
    if (options_.coriolis) total += f.coriolis;
    if (options_.euler) total += f.euler;
    force[i] += total;
  }
}

double RotatingFrameField::potential_energy(const sim::ParticleState& s, double time) const {
  if (!options_.centrifugal) return 0.0;
  const double omega = spin_.rate(time);
  double u = 0.0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (s.fixed[i]) continue;
    const double c = sin_cos(s.position[i].x / options_.reference_radius).cos;  // as the forces'
    const double r = options_.reference_radius + s.position[i].z;
    u -= 0.5 * s.mass[i] * r * r * omega * omega * c * c;
  }
  return u;
}

std::string RotatingFrameField::describe() const {
  return fmt::format("rotating frame (R = {} m): centrifugal {}, Coriolis {}, Euler {}",
                     options_.reference_radius, options_.centrifugal ? "on" : "off",
                     options_.coriolis ? "on" : "off", options_.euler ? "on" : "off");
}

}  // namespace regolith::scenario
