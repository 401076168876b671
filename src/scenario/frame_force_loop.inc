// RotatingFrameField::add_forces' loop (scenario/rotating_frame.cpp), included once per
// instruction set by core/vector_versions.inc: its range test compares, so it is not a clone
// (core/vector_clones.hpp).

REGOLITH_VECTOR_VERSION void add_frame_forces(const FrameLoop& a, std::size_t begin,
                                              std::size_t end) {
  using namespace flat;
  std::size_t i = begin;
  for (; i + group <= end; i += group) {
    const Components x = components(load(a.position + i));
    const Double8 latitude = x.x / a.reference_radius;
    const Mask8 in_range = (latitude <= sin_cos_series_range) & (latitude >= -sin_cos_series_range);
    if (!all_set(in_range)) {
      for (std::size_t k = i; k < i + group; ++k) add_frame_force(a, k);
      continue;
    }
    const Components v = components(load(a.velocity + i));
    const auto [s, c] = sin_cos_series(latitude);
    const auto t = frame_total(a, load8(a.mass + i), x.z, v.x, v.y, v.z, s, c);
    const Flat total = interleave({t.x, t.y, t.z});
    const FlatMask held = spread_mask(byte_mask(a.fixed + i));
    const Flat f = load(a.force + i);
    for (int k = 0; k < 3; ++k)
      store(a.force + i, k, select(held.part[k], f.part[k], f.part[k] + total.part[k]));
  }
  for (; i < end; ++i) add_frame_force(a, i);
}
