// LuneSideWall::signed_distances' loop (scenario/lune_geometry.cpp), included once per
// instruction set by core/vector_versions.inc: its screens compare, so it is not a clone
// (core/vector_clones.hpp).

REGOLITH_VECTOR_VERSION void side_wall_distances(const SideWallShape& w, const Vec3* x,
                                                 const double* radius, std::size_t n,
                                                 double* distance, Vec3* normal) {
  using namespace flat;
  std::size_t k = 0;
  for (; k + group <= n; k += group) {
    const Components p = components(load(x + k));
    const Double8 latitude = p.x / w.radius;
    const Mask8 in_range = (latitude <= sin_cos_series_range) & (latitude >= -sin_cos_series_range);
    if (!all_set(in_range)) {
      for (std::size_t g = k; g < k + group; ++g)
        one_wall_distance(w, x[g], radius[g], distance[g], normal[g]);
      continue;
    }
    const Double8 r = load8(radius + k);
    const WallReach<Double8> reach = wall_reach(w, latitude, p.y, p.z, r);
    const Mask8 apart = (reach.margin > 0.0) & (reach.margin * reach.margin >= reach.reach2);
    const Double8 zero{};
    if (all_set(apart)) {  // most groups: eight neighbours in space, away from the wall
      std::memcpy(distance + k, &r, sizeof r);
      for (int part = 0; part < 3; ++part) store(normal + k, part, zero);
      continue;
    }
    const auto [sin, cos] = sin_cos_series(latitude);
    const WallDistance<Double8> d = wall_distance(w, p.y, p.z, sin, cos);
    const Double8 kept = select(apart, r, d.distance);
    std::memcpy(distance + k, &kept, sizeof kept);
    const Flat n_flat =
        interleave({select(apart, zero, d.normal_x), select(apart, zero, d.normal_y),
                    select(apart, zero, d.normal_z)});
    for (int part = 0; part < 3; ++part) store(normal + k, part, n_flat.part[part]);
  }
  for (; k < n; ++k) one_wall_distance(w, x[k], radius[k], distance[k], normal[k]);
}
