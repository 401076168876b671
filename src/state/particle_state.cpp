#include "state/particle_state.hpp"

#include <stdexcept>

#include "core/constants.hpp"
#include "core/heap_bytes.hpp"

namespace regolith::state {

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
  tag.push_back(0);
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
  tag.push_back(tag[owner]);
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
  tag.resize(owned);
}

namespace {

template <class T>
void split(std::vector<T>& kept, std::vector<T>& taken, const std::vector<std::uint8_t>& remove) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (remove[i]) {
      taken.push_back(kept[i]);
    } else {
      kept[k++] = kept[i];
    }
  }
  kept.resize(k);
}

}  // namespace

ParticleState ParticleState::extract(const std::vector<std::uint8_t>& remove) {
  if (owned != size()) throw std::logic_error("extract: clear the ghosts first");
  if (remove.size() != owned) throw std::logic_error("extract: one flag per owned grain");
  ParticleState out;
  split(id, out.id, remove);
  split(position, out.position, remove);
  split(velocity, out.velocity, remove);
  split(angular_velocity, out.angular_velocity, remove);
  split(force, out.force, remove);
  split(torque, out.torque, remove);
  split(radius, out.radius, remove);
  split(mass, out.mass, remove);
  split(inverse_mass, out.inverse_mass, remove);
  split(inverse_inertia, out.inverse_inertia, remove);
  split(fixed, out.fixed, remove);
  split(material, out.material, remove);
  split(tag, out.tag, remove);
  out.owned = out.id.size();
  owned = id.size();
  return out;
}

namespace {

template <class T>
void gather(std::vector<T>& column, const std::vector<std::uint32_t>& order,
            std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = column[order[k]];
  column.swap(scratch);
}

template <class T>
void gather(std::vector<T>& column, const std::vector<std::uint32_t>& order) {
  std::vector<T> scratch;
  gather(column, order, scratch);
}

}  // namespace

void ParticleState::permute(const std::vector<std::uint32_t>& order) {
  if (owned != size()) throw std::logic_error("permute: clear the ghosts first");
  if (order.size() != owned) throw std::logic_error("permute: one index per owned grain");
  std::vector<std::uint8_t> seen(owned, 0);
  for (const std::uint32_t k : order) {
    if (k >= owned || seen[k]++) throw std::logic_error("permute: not a permutation");
  }
  std::vector<Vec3> vectors;  // one scratch for the six vector columns
  gather(position, order, vectors);
  gather(velocity, order, vectors);
  gather(angular_velocity, order, vectors);
  gather(force, order, vectors);
  gather(torque, order, vectors);
  std::vector<double> scalars;
  gather(radius, order, scalars);
  gather(mass, order, scalars);
  gather(inverse_mass, order, scalars);
  gather(inverse_inertia, order, scalars);
  gather(id, order);
  gather(fixed, order);
  gather(material, order);
  gather(tag, order);
}

void ParticleState::set_fixed(std::size_t i, bool is_fixed) {
  fixed[i] = is_fixed ? 1 : 0;
  inverse_mass[i] = is_fixed ? 0.0 : 1.0 / mass[i];
  inverse_inertia[i] = is_fixed ? 0.0 : 1.0 / (0.4 * mass[i] * radius[i] * radius[i]);
  if (is_fixed) {
    velocity[i] = {};
    angular_velocity[i] = {};
  }
}

std::size_t ParticleState::heap_bytes() const {
  return regolith::heap_bytes(id, position, velocity, angular_velocity, force, torque, radius, mass,
                              inverse_mass, inverse_inertia, fixed, material, tag, ghost_owner,
                              ghost_shift);
}

}  // namespace regolith::state
