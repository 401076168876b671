#include "sim/particle_state.hpp"

#include <stdexcept>

#include "core/constants.hpp"

namespace regolith::sim {

void ParticleState::add_grain(std::uint64_t grain_id, const Vec3& x, const Vec3& v, const Vec3& w,
                              double r, double density, bool is_fixed,
                              std::uint16_t material_index) {
  if (owned != size()) throw std::logic_error("add_grain: owned grains must precede ghosts");
  const double m = density * 4.0 / 3.0 * pi * r * r * r;
  id.push_back(grain_id);
  position.push_back(x);
  velocity.push_back(v);
  angular_velocity.push_back(w);
  force.push_back({});
  torque.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inverse_mass.push_back(is_fixed ? 0.0 : 1.0 / m);
  inverse_inertia.push_back(is_fixed ? 0.0 : 1.0 / (0.4 * m * r * r));
  fixed.push_back(is_fixed ? 1 : 0);
  material.push_back(material_index);
  ++owned;
}

void ParticleState::add_ghost(std::size_t owner, const Vec3& shift) {
  id.push_back(id[owner]);
  position.push_back(position[owner] + shift);
  velocity.push_back(velocity[owner]);
  angular_velocity.push_back(angular_velocity[owner]);
  force.push_back({});
  torque.push_back({});
  radius.push_back(radius[owner]);
  mass.push_back(mass[owner]);
  inverse_mass.push_back(inverse_mass[owner]);
  inverse_inertia.push_back(inverse_inertia[owner]);
  fixed.push_back(fixed[owner]);
  material.push_back(material[owner]);
  ghost_owner.push_back(static_cast<std::uint32_t>(owner));
  ghost_shift.push_back(shift);
}

void ParticleState::clear_ghosts() {
  ghost_owner.clear();
  ghost_shift.clear();
  id.resize(owned);
  position.resize(owned);
  velocity.resize(owned);
  angular_velocity.resize(owned);
  force.resize(owned);
  torque.resize(owned);
  radius.resize(owned);
  mass.resize(owned);
  inverse_mass.resize(owned);
  inverse_inertia.resize(owned);
  fixed.resize(owned);
  material.resize(owned);
}

}  // namespace regolith::sim
