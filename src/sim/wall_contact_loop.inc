// add_wall_contacts' loop (sim/wall_contacts.cpp), included once per instruction set by
// core/vector_versions.inc: it compares, so it is not a clone (core/vector_clones.hpp).

REGOLITH_VECTOR_VERSION void wall_contacts_loop(const WallContactColumns& c, std::size_t begin,
                                                std::size_t end, const double* distance,
                                                const Vec3* normal, WallSums& sums) {
  using namespace flat;
  const Double8 zero{};
  const std::size_t rows = end - begin;
  std::size_t k = 0;
  for (; k + group <= rows; k += group) {
    const std::size_t i = begin + k;
    const Double8 r = load8(c.radius + i);
    const Double8 xi = r - load8(distance + k);
    const Mask8 touching = (xi > zero) & ~byte_mask(c.fixed + i);
    if (!any_set(touching)) continue;  // most groups: no grain of the eight at the wall
    Double8 kn = zero + c.given_stiffness;
    if (!(c.given_stiffness > 0.0)) {
      Double8 modulus;
      for (std::size_t l = 0; l < group; ++l) modulus[l] = c.wall_modulus[c.material[i + l]];
      kn = 4.0 / 3.0 * modulus * square_root(r);  // contact::hertz_stiffness
    }
    const Components n = components(load(normal + k));
    const Components v = components(load(c.velocity + i));
    const Double8 rate = -(v.x * n.x + v.y * n.y + v.z * n.z);
    // (Lanes apart take the root of an overlap <= 0: a NaN that no store or sum reads.)
    const Double8 root = square_root(xi);
    const Double8 f_hertz = kn * xi * root;  // contact::hertz_force
    const Double8 f_damped = f_hertz + c.damping * rate;
    const Double8 f = zero < f_damped ? f_damped : zero;  // std::max(0.0, f_damped)
    const Components push{n.x * f, n.y * f, n.z * f};
    const Double8 energy = 0.4 * kn * xi * xi * root;  // contact::hertz_energy
    const Double8 lost = (f - f_hertz) * rate * c.time_step;
    const Double8 ratio = xi / r;
    // The touching grains' forces and tallies added one by one: writing all eight grains'
    // forces (selected) and summing +0 for the grains apart, branch-free, measured slower: on
    // a bed most groups have no or one grain on a wall.
    for (std::size_t l = 0; l < group; ++l) {
      if (touching[l] == 0) continue;
      c.force[i + l] += Vec3{push.x[l], push.y[l], push.z[l]};
      sums.energy += energy[l];
      sums.damping += lost[l];
      sums.max_ratio = std::max(sums.max_ratio, ratio[l]);
      ++sums.contacts;
    }
  }
  for (; k < rows; ++k) add_one(c, begin + k, distance[k], normal[k], sums);
}
