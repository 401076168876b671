#include "sphere/body_spin.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::sphere {

scenario::SpinSchedule spin_ramp(double omega0, double rate, double omega_max) {
  return {[=](double t) { return std::min(omega0 + rate * t, omega_max); },
          [=](double t) { return omega0 + rate * t < omega_max ? rate : 0.0; }};
}

BodySpinField::BodySpinField(const BodySpinOptions& options, scenario::SpinSchedule spin,
                             bool changes)
    : options_(options), spin_(std::move(spin)), changes_(changes) {
  const double length = norm(options_.axis);
  if (!(length > 0.0)) throw InputError("body spin: the axis must be a non-zero vector");
  options_.axis = (1.0 / length) * options_.axis;
}

Vec3 BodySpinField::from_axis(const Vec3& x) const {
  const Vec3 d = x - options_.centre;
  return d - dot(options_.axis, d) * options_.axis;
}

scenario::FrameForces BodySpinField::forces_at(double m, const Vec3& x, const Vec3& v,
                                               double omega, double rate) const {
  const Vec3& a = options_.axis;
  scenario::FrameForces f{};
  if (options_.centrifugal) f.centrifugal = (m * omega * omega) * from_axis(x);
  if (options_.coriolis) f.coriolis = (-2.0 * m * omega) * cross(a, v);
  if (options_.euler) f.euler = (-m * rate) * cross(a, x - options_.centre);
  return f;
}

scenario::FrameForces BodySpinField::forces(double m, const Vec3& x, const Vec3& v,
                                            double time) const {
  return forces_at(m, x, v, spin_.rate(time), spin_.acceleration(time));
}

void BodySpinField::add_forces(const state::ParticleState& s, double time,
                               dynamics::GrainRange grains, std::vector<Vec3>& force) const {
  const double omega = spin_.rate(time);
  const double rate = spin_.acceleration(time);
  for (std::size_t i = grains.begin; i < grains.end; ++i) {
    if (s.fixed[i]) continue;
    const auto f = forces_at(s.mass[i], s.position[i], s.velocity[i], omega, rate);
    force[i] += f.centrifugal + f.coriolis + f.euler;
  }
}

double BodySpinField::potential_energy(const state::ParticleState& s, double time) const {
  if (!options_.centrifugal) return 0.0;
  const double omega = spin_.rate(time);
  double u = 0.0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!s.fixed[i]) u -= 0.5 * s.mass[i] * omega * omega * norm2(from_axis(s.position[i]));
  }
  return u;
}

// d(kinetic + potential)/dt = dU/dt at fixed positions + the Euler force's work (Coriolis does
// none): what the spin-up gives the grains, booked as supplied.
double BodySpinField::supplied_power(const state::ParticleState& s, double time) const {
  const double rate = spin_.acceleration(time);
  if (rate == 0.0) return 0.0;
  const Vec3& a = options_.axis;
  const double omega = spin_.rate(time);
  double p = 0.0;
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (s.fixed[i]) continue;
    if (options_.centrifugal) p -= s.mass[i] * omega * rate * norm2(from_axis(s.position[i]));
    if (options_.euler) {
      p += dot(-s.mass[i] * rate * cross(a, s.position[i] - options_.centre), s.velocity[i]);
    }
  }
  return p;
}

std::string BodySpinField::describe() const {
  return fmt::format("body spin about ({}, {}, {}) through ({}, {}, {}) m: {} rad/s at t = 0{}{}{}",
                     options_.axis.x, options_.axis.y, options_.axis.z, options_.centre.x,
                     options_.centre.y, options_.centre.z, spin_.rate(0.0),
                     options_.centrifugal ? ", centrifugal" : "",
                     options_.coriolis ? ", Coriolis" : "", options_.euler ? ", Euler" : "");
}

}  // namespace regolith::sphere
