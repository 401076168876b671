#include "state/particle_state.hpp"

#include <stdexcept>
#include <tuple>
#include <utility>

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
  // A copy of every column of the owner (push_back copes with its argument in the vector
  // itself), then the three a ghost holds of its own: its place and no force yet.
  for_each_column([owner](auto& column) { column.push_back(column[owner]); });
  position.back() += shift;
  force.back() = {};
  torque.back() = {};
  ghost_owner.push_back(static_cast<std::uint32_t>(owner));
  ghost_shift.push_back(shift);
}

void ParticleState::clear_ghosts() {
  ghost_owner.clear();
  ghost_shift.clear();
  for_each_column([this](auto& column) { column.resize(owned); });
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
  auto kept = columns();
  auto taken = out.columns();
  [&]<std::size_t... k>(std::index_sequence<k...>) {
    (split(std::get<k>(kept), std::get<k>(taken), remove), ...);
  }
  (std::make_index_sequence<std::tuple_size_v<decltype(kept)>>{});
  out.owned = out.id.size();
  owned = id.size();
  return out;
}

namespace {

template <class T>
void gather(std::vector<T>& column, const std::vector<std::uint32_t>& order) {
  std::vector<T> moved(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) moved[k] = column[order[k]];
  column.swap(moved);
}

}  // namespace

void ParticleState::permute(const std::vector<std::uint32_t>& order) {
  if (owned != size()) throw std::logic_error("permute: clear the ghosts first");
  if (order.size() != owned) throw std::logic_error("permute: one index per owned grain");
  std::vector<std::uint8_t> seen(owned, 0);
  for (const std::uint32_t k : order) {
    if (k >= owned || seen[k]++) throw std::logic_error("permute: not a permutation");
  }
  for_each_column([&order](auto& column) { gather(column, order); });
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
  return std::apply([](const auto&... column) { return regolith::heap_bytes(column...); },
                    columns()) +
         regolith::heap_bytes(ghost_owner, ghost_shift);
}

}  // namespace regolith::state
