// LuneSideWall::signed_distances' loop (scenario/lune_geometry.cpp), included once per
// instruction set by core/vector_versions.inc: its screens compare, so it is not a clone
// (core/vector_clones.hpp). Face f (the wall of side sides[f]) of grain k at f * n + k.

REGOLITH_VECTOR_VERSION void side_wall_distances(const SideWallShape& w, const double* sides,
                                                 std::size_t faces, const Vec3* x,
                                                 const double* radius, std::size_t n,
                                                 double* distance, Vec3* normal) {
  using namespace flat;
  const Double8 zero{};
  std::size_t k = 0;
  for (; k + group <= n; k += group) {
    const Components p = components(load(x + k));
    const Double8 latitude = p.x / w.radius;
    const Mask8 in_range = (latitude <= sin_cos_series_range) & (latitude >= -sin_cos_series_range);
    if (!all_set(in_range)) {
      for (std::size_t f = 0; f < faces; ++f)
        for (std::size_t g = k; g < k + group; ++g)
          one_wall_distance(w, sides[f], x[g], radius[g], distance[f * n + g], normal[f * n + g]);
      continue;
    }
    const Double8 r = load8(radius + k);
    const WallReach<Double8> reach = wall_reach(w, latitude, p.z, r);
    Mask8 apart[dynamics::Wall::max_faces];
    bool all_apart = true;
    for (std::size_t f = 0; f < faces; ++f) {
      const Double8 margin = reach.width_lower - sides[f] * p.y;
      apart[f] = (margin > 0.0) & (margin * margin >= reach.reach2);
      all_apart = all_apart && all_set(apart[f]);
    }
    if (all_apart) {  // most groups: eight neighbours in space, away from the walls
      for (std::size_t f = 0; f < faces; ++f) {
        std::memcpy(distance + f * n + k, &r, sizeof r);
        for (int part = 0; part < 3; ++part) store(normal + f * n + k, part, zero);
      }
      continue;
    }
    const auto [sin, cos] = sin_cos_series(latitude);
    const SideWallFrame<Double8> frame = side_wall_frame(w, p.z, sin, cos);
    for (std::size_t f = 0; f < faces; ++f) {
      const WallDistance<Double8> d = face_distance(frame, sides[f], p.y);
      const Double8 kept = select(apart[f], r, d.distance);
      std::memcpy(distance + f * n + k, &kept, sizeof kept);
      const Flat n_flat =
          interleave({select(apart[f], zero, d.normal_x), select(apart[f], zero, d.normal_y),
                      select(apart[f], zero, d.normal_z)});
      for (int part = 0; part < 3; ++part) store(normal + f * n + k, part, n_flat.part[part]);
    }
  }
  for (std::size_t f = 0; f < faces; ++f)
    for (std::size_t g = k; g < n; ++g)
      one_wall_distance(w, sides[f], x[g], radius[g], distance[f * n + g], normal[f * n + g]);
}
