// The drift's loop (sim/leapfrog.cpp), included once per instruction set by
// core/vector_versions.inc: its screen compares, so it is not a clone (core/vector_clones.hpp).

REGOLITH_VECTOR_VERSION bool drift_grains(const LeapfrogColumns& c, std::size_t begin,
                                          std::size_t end, double dt, const MoveLimits& limits,
                                          bool write_ahead) {
  const double half = 0.5 * dt;
  // The vector loop only screens the grains, with tests that pass every grain the exact test
  // (MoveLimits::crossed) passes, and some more; where one of its grains fails them, the exact test
  // is run on each. A periodic axis's faces: inside where (x - lo)(hi - x) > 0 (false at x = lo,
  // which is inside, and for NaN); a closed axis's are at infinity. The distance moved: below the
  // limit where each squared component is below a third of it (the sum's two roundings leave
  // room to spare at 3.5).
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const Flat lo = repeated({limits.periodic[0] ? limits.box_lo.x : -infinity,
                            limits.periodic[1] ? limits.box_lo.y : -infinity,
                            limits.periodic[2] ? limits.box_lo.z : -infinity});
  const Flat hi = repeated({limits.periodic[0] ? limits.box_hi.x : infinity,
                            limits.periodic[1] ? limits.box_hi.y : infinity,
                            limits.periodic[2] ? limits.box_hi.z : infinity});
  const bool check_moved = limits.positions_at_build != nullptr;
  const Double8 component_bound = Double8{} + limits.max_move2 / 3.5;
  const Double8 zero{};
  Mask8 passed = ~Mask8{};  // lanes whose every grain so far passed the screen
  std::size_t i = begin;
  for (; i + group <= end; i += group) {
    if (write_ahead)
      WriteAhead<Vec3>::at(i, begin, end, c.position, c.velocity, c.angular_velocity,
                           c.drift_velocity, c.drift_angular_velocity);
    const Accelerations a = accelerations(c, i);
    const Flat x = load(c.position + i);
    const Flat v = load(c.velocity + i);
    const Flat w = load(c.angular_velocity + i);
    for (int k = 0; k < 3; ++k) {
      const Double8 accel = a.linear.part[k];
      const Double8 alpha = a.angular.part[k];
      const Double8 v_half = v.part[k] + half * accel;
      const Double8 w_half = w.part[k] + half * alpha;
      const Double8 p = x.part[k] + dt * v_half;
      store(c.position + i, k, p);
      store(c.drift_velocity + i, k, v_half);
      store(c.drift_angular_velocity + i, k, w_half);
      store(c.velocity + i, k, v_half + half * accel);
      store(c.angular_velocity + i, k, w_half + half * alpha);
      passed &= (p - lo.part[k]) * (hi.part[k] - p) > zero;
      if (check_moved) {
        const Double8 d = p - load(limits.positions_at_build + i).part[k];
        passed &= d * d < component_bound;
      }
    }
  }
  bool moves = false;
  for (std::size_t g = all_set(passed) ? i : begin; g < i && !moves; ++g)
    moves = limits.crossed(g, c.position[g]);
  for (; i < end; ++i) {
    if (write_ahead)
      WriteAhead<Vec3>::at(i, begin, end, c.position, c.velocity, c.angular_velocity,
                           c.drift_velocity, c.drift_angular_velocity);
    drift_one(c, i, dt);
    if (limits.crossed(i, c.position[i])) moves = true;
  }
  return moves;
}
