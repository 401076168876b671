#include "dynamics/external_field.hpp"

#include <fmt/format.h>

#include "core/flat_columns.hpp"
#include "core/vector_clones.hpp"

namespace regolith::dynamics {

namespace {

// force[i] += m_i g on the free grains of [begin, end), eight at a time over the flat columns
// (core/flat_columns.hpp): written a grain at a time, the portable build kept it scalar. The same
// product and sum per component, so the same bits.
REGOLITH_VECTOR_CLONES void add_weights(const double* mass, const std::uint8_t* fixed,
                                        const Vec3& g, Vec3* force, std::size_t begin,
                                        std::size_t end) {
  using namespace flat;
  const Flat g_flat = repeated(g);
  std::size_t i = begin;
  for (; i + group <= end; i += group) {
    const Flat m = spread(mass + i);
    const FlatMask held = spread_mask(byte_mask(fixed + i));
    const Flat f = load(force + i);
    for (int k = 0; k < 3; ++k)
      store(force + i, k, select(held.part[k], f.part[k], f.part[k] + m.part[k] * g_flat.part[k]));
  }
  for (; i < end; ++i) {
    if (!fixed[i]) force[i] += mass[i] * g;
  }
}

}  // namespace

void UniformGravity::add_forces(const state::ParticleState& state, double /*time*/,
                                GrainRange grains, std::vector<Vec3>& force) const {
  add_weights(state.mass.data(), state.fixed.data(), g_, force.data(), grains.begin, grains.end);
}

double UniformGravity::potential_energy(const state::ParticleState& state, double /*time*/) const {
  double u = 0.0;
  for (std::size_t i = 0; i < state.owned; ++i) {
    if (!state.fixed[i]) u -= state.mass[i] * dot(g_, state.position[i]);
  }
  return u;
}

std::string UniformGravity::describe() const {
  return fmt::format("uniform gravity ({}, {}, {}) m/s^2", g_.x, g_.y, g_.z);
}

}  // namespace regolith::dynamics
