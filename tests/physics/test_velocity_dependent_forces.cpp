#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/external_field.hpp"
#include "two_grains.hpp"

namespace regolith::testing {
namespace {

// Velocity-dependent fields see the integrator's predicted end-of-step velocity. These tests
// show the resulting accuracy on fields with exact solutions, as the order of convergence in dt.

/// Linear drag, f = -c m v: v(t) = v0 exp(-c t).
class LinearDrag final : public dynamics::ExternalField {
 public:
  explicit LinearDrag(double rate) : rate_(rate) {}
  void add_forces(const state::ParticleState& s, double, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override {
    for (std::size_t i = grains.begin; i < grains.end; ++i)
      force[i] -= rate_ * s.mass[i] * s.velocity[i];
  }
  double potential_energy(const state::ParticleState&, double) const override { return 0.0; }
  std::string describe() const override { return "linear drag"; }

 private:
  double rate_;
};

/// Coriolis force in a frame spinning at omega about z, f = -2 m omega x v: the velocity turns
/// at rate 2 omega with constant speed (inertial oscillation).
class Coriolis final : public dynamics::ExternalField {
 public:
  explicit Coriolis(double omega) : omega_{0.0, 0.0, omega} {}
  void add_forces(const state::ParticleState& s, double, dynamics::GrainRange grains,
                  std::vector<Vec3>& force) const override {
    for (std::size_t i = grains.begin; i < grains.end; ++i)
      force[i] -= 2.0 * s.mass[i] * cross(omega_, s.velocity[i]);
  }
  double potential_energy(const state::ParticleState&, double) const override { return 0.0; }
  std::string describe() const override { return "Coriolis"; }

 private:
  Vec3 omega_;
};

template <class Field>
double error_after(double dt, double duration, double parameter, Vec3 (*exact)(double, double)) {
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields;
  fields.push_back(std::make_unique<Field>(parameter));
  auto sim = make_simulation({{{0, 0, 0}, {1.0, 0.0, 0.0}, {}, 0.01}}, elastic_hertz(), dt,
                             std::move(fields));
  sim->run(static_cast<std::size_t>(std::llround(duration / dt)));
  return norm(sim->state().velocity[0] - exact(sim->time(), parameter));
}

Vec3 drag_exact(double t, double c) { return {std::exp(-c * t), 0.0, 0.0}; }
Vec3 coriolis_exact(double t, double w) { return {std::cos(2 * w * t), -std::sin(2 * w * t), 0.0}; }

TEST(VelocityDependentForces, DragConvergesAtSecondOrder) {
  const double coarse = error_after<LinearDrag>(0.02, 2.0, 1.0, drag_exact);
  const double fine = error_after<LinearDrag>(0.01, 2.0, 1.0, drag_exact);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.15);
  EXPECT_LT(fine, 1e-4);
}

TEST(VelocityDependentForces, CoriolisConvergesAtSecondOrderAndKeepsTheSpeed) {
  const double coarse = error_after<Coriolis>(0.02, 3.0, 1.0, coriolis_exact);
  const double fine = error_after<Coriolis>(0.01, 3.0, 1.0, coriolis_exact);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.15);
  EXPECT_LT(fine, 1e-3);
}

}  // namespace
}  // namespace regolith::testing
