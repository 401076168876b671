#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

// Simulation's periodic images: wrapping grains into the box and the ghosts across its faces.

namespace regolith::sim {

void Simulation::wrap_positions() {
  state::ParticleState& s = state_;
  const double lo[] = {options_.box_lo.x, options_.box_lo.y, options_.box_lo.z};
  const double hi[] = {options_.box_hi.x, options_.box_hi.y, options_.box_hi.z};
  const MoveLimits limits = move_limits(false);
  for (std::size_t i = 0; i < s.owned; ++i) {
    if (!limits.outside_box(s.position[i])) continue;
    double* x[] = {&s.position[i].x, &s.position[i].y, &s.position[i].z};
    for (int a = 0; a < 3; ++a) {
      // An axis already inside the box gets floor(...) = 0: it is left as it is.
      if (!options_.periodic[a]) continue;
      const double length = hi[a] - lo[a];
      *x[a] -= length * std::floor((*x[a] - lo[a]) / length);
    }
  }
}

void Simulation::make_ghosts() {
  state::ParticleState& s = state_;
  s.clear_ghosts();
  const double lo[] = {options_.box_lo.x, options_.box_lo.y, options_.box_lo.z};
  const double hi[] = {options_.box_hi.x, options_.box_hi.y, options_.box_hi.z};
  const double margin = interaction_range();
  // (A box face along a closed axis may be at infinity: no product with its length there.)
  const auto shift = [&](int a, int k) { return k == 0 ? 0.0 : k * (hi[a] - lo[a]); };
  // Images shifted by -L, 0, +L along each periodic axis (not all zero) that fall within the
  // interaction margin of the box, made in the order of (sx, sy, sz) from -1 to 1.
  for (std::size_t i = 0; i < s.owned; ++i) {
    const double x[] = {s.position[i].x, s.position[i].y, s.position[i].z};
    // Per axis, whether the image shifted by -L, 0 or +L is within the margin (0 always is).
    bool within[3][3];
    bool any = false;
    for (int a = 0; a < 3; ++a) {
      const auto reaches = [&](double image) {
        return options_.periodic[a] && image > lo[a] - margin && image < hi[a] + margin;
      };
      within[a][0] = reaches(x[a] - (hi[a] - lo[a]));
      within[a][1] = true;
      within[a][2] = reaches(x[a] + (hi[a] - lo[a]));
      any = any || within[a][0] || within[a][2];
    }
    if (!any) continue;  // most grains: no face within reach
    for (int sx = -1; sx <= 1; ++sx) {
      if (!within[0][sx + 1]) continue;
      for (int sy = -1; sy <= 1; ++sy) {
        if (!within[1][sy + 1]) continue;
        for (int sz = -1; sz <= 1; ++sz) {
          if (!within[2][sz + 1] || (sx == 0 && sy == 0 && sz == 0)) continue;
          s.add_ghost(i, {shift(0, sx), shift(1, sy), shift(2, sz)});
        }
      }
    }
  }
  drift_velocity_.resize(s.size());
  drift_angular_velocity_.resize(s.size());
  update_ghosts();
}

void Simulation::move_ghost(std::size_t g) {
  state::ParticleState& s = state_;
  const std::size_t k = g - s.owned;
  const std::size_t owner = s.ghost_owner[k];
  s.position[g] = s.position[owner] + s.ghost_shift[k];
  s.velocity[g] = s.velocity[owner];
  s.angular_velocity[g] = s.angular_velocity[owner];
  drift_velocity_[g] = drift_velocity_[owner];
  drift_angular_velocity_[g] = drift_angular_velocity_[owner];
}

void Simulation::update_ghosts() {
  for (std::size_t g = state_.owned; g < state_.size(); ++g) move_ghost(g);
}

void Simulation::update_ghosts_of(std::size_t begin, std::size_t end) {
  for (std::size_t k = ghost_offsets_[begin]; k < ghost_offsets_[end]; ++k)
    move_ghost(ghosts_by_owner_[k]);
}

void Simulation::index_ghosts() {
  const state::ParticleState& s = state_;
  ghost_offsets_.assign(s.owned + 1, 0);
  for (std::size_t k = 0; k < s.ghost_owner.size(); ++k) ++ghost_offsets_[s.ghost_owner[k] + 1];
  for (std::size_t i = 0; i < s.owned; ++i) ghost_offsets_[i + 1] += ghost_offsets_[i];
  ghosts_by_owner_.resize(s.ghost_owner.size());
  std::vector<std::uint32_t> fill(ghost_offsets_.begin(), ghost_offsets_.end() - 1);
  for (std::size_t k = 0; k < s.ghost_owner.size(); ++k)
    ghosts_by_owner_[fill[s.ghost_owner[k]]++] = static_cast<std::uint32_t>(s.owned + k);
}

}  // namespace regolith::sim
