#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/vec3.hpp"

// Per-grain loops over Vec3 columns, eight grains at a time: a column's 24 doubles for eight
// consecutive grains are three vectors (x0 y0 z0 x1 ... z7), and a per-grain scalar (a mass, a
// flag) is spread over its grain's three components by a shuffle. GCC's generic vectors: the
// same source becomes AVX-512, AVX2 or SSE2 code in the clones of a REGOLITH_VECTOR_CLONES
// function, or in the versions of one that compares (core/vector_clones.hpp; no helper here
// compares). Every helper is always inlined, so no call passes a vector by value (hence
// -Wno-psabi in CMakeLists.txt: GCC's note on such calls' ABI concerns none).

namespace regolith::flat {

using Double8 = double __attribute__((vector_size(64)));
using Mask8 = std::int64_t __attribute__((vector_size(64)));  ///< a comparison's lanes: 0 or -1

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

inline constexpr std::size_t group = 8;  ///< grains per step of a flat loop

/// The 24 doubles of eight consecutive grains' vectors, or a per-grain quantity spread to match.
struct Flat {
  Double8 part[3];
};
struct FlatMask {
  Mask8 part[3];
};

[[gnu::always_inline]] inline Double8 load8(const double* p) {
  Double8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline Flat load(const Vec3* a) {
  const auto* p = reinterpret_cast<const double*>(a);
  return {{load8(p), load8(p + 8), load8(p + 16)}};
}

/// Writes part k of a Flat back to the eight grains' vectors from a.
[[gnu::always_inline]] inline void store(Vec3* a, int k, Double8 v) {
  std::memcpy(reinterpret_cast<double*>(a) + 8 * k, &v, sizeof v);
}

/// Eight grains' scalars (a vector), each repeated for its grain's three components.
template <class V>
[[gnu::always_inline]] inline auto spread(V m) {
  struct {
    V part[3];
  } f{{__builtin_shufflevector(m, m, 0, 0, 0, 1, 1, 1, 2, 2),
       __builtin_shufflevector(m, m, 2, 3, 3, 3, 4, 4, 4, 5),
       __builtin_shufflevector(m, m, 5, 5, 6, 6, 6, 7, 7, 7)}};
  return f;
}

/// spread of eight consecutive doubles.
[[gnu::always_inline]] inline Flat spread(const double* s) {
  const auto f = spread(load8(s));
  return {{f.part[0], f.part[1], f.part[2]}};
}

/// Eight one-byte flags as lanes: -1 where the byte is non-zero, 0 where it is zero. (Bitwise:
/// the sign of b | -b, b in [0, 255], is set exactly where b is not zero. A comparison here
/// would be compiled lane by lane in a clone, core/vector_clones.hpp.)
[[gnu::always_inline]] inline Mask8 byte_mask(const std::uint8_t* bytes) {
  std::uint64_t word;
  std::memcpy(&word, bytes, sizeof word);
  const Mask8 shift = {0, 8, 16, 24, 32, 40, 48, 56};
  const Mask8 lanes = ((Mask8{} + static_cast<std::int64_t>(word)) >> shift) & 0xFF;
  return (lanes | -lanes) >> 63;
}

/// The same spread over the grains' three components.
[[gnu::always_inline]] inline FlatMask spread_mask(Mask8 m) {
  const auto f = spread(m);
  return {{f.part[0], f.part[1], f.part[2]}};
}

/// A Vec3's components laid end to end eight times: part k, lane l holds axis (8k + l) % 3.
[[gnu::always_inline]] inline Flat repeated(const Vec3& v) {
  const double axis[] = {v.x, v.y, v.z};
  Flat f;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 8; ++l) f.part[k][l] = axis[(8 * k + l) % 3];
  return f;
}

/// The eight grains' x, y and z components of a Flat, each as one vector.
struct Components {
  Double8 x, y, z;
};
[[gnu::always_inline]] inline Components components(const Flat& f) {
  const Double8 &a = f.part[0], &b = f.part[1], &c = f.part[2];
  // Grain g's x is element 3g of a, b, c laid end to end (0-7 in a, 8-15 in b, 16-23 in c):
  // first the five or six in a and b, then the rest from c.
  const Double8 x = __builtin_shufflevector(a, b, 0, 3, 6, 9, 12, 15, 0, 0);
  const Double8 y = __builtin_shufflevector(a, b, 1, 4, 7, 10, 13, 0, 0, 0);
  const Double8 z = __builtin_shufflevector(a, b, 2, 5, 8, 11, 14, 0, 0, 0);
  return {__builtin_shufflevector(x, c, 0, 1, 2, 3, 4, 5, 10, 13),
          __builtin_shufflevector(y, c, 0, 1, 2, 3, 4, 8, 11, 14),
          __builtin_shufflevector(z, c, 0, 1, 2, 3, 4, 9, 12, 15)};
}

/// The inverse of components: eight grains' x, y and z back into their vectors' order.
[[gnu::always_inline]] inline Flat interleave(const Components& c) {
  // Part 0 is x0 y0 z0 x1 y1 z1 x2 y2, part 1 z2 x3 y3 z3 x4 y4 z4 x5, part 2 y5 z5 x6 y6 z6 x7
  // y7 z7: the x and y of each, then the z put in (lanes not yet placed are any: 0).
  const Double8 xy0 = __builtin_shufflevector(c.x, c.y, 0, 8, 0, 1, 9, 0, 2, 10);
  const Double8 xy1 = __builtin_shufflevector(c.x, c.y, 0, 3, 11, 0, 4, 12, 0, 5);
  const Double8 xy2 = __builtin_shufflevector(c.x, c.y, 13, 0, 6, 14, 0, 7, 15, 0);
  return {{__builtin_shufflevector(xy0, c.z, 0, 1, 8, 3, 4, 9, 6, 7),
           __builtin_shufflevector(xy1, c.z, 10, 1, 2, 11, 4, 5, 12, 7),
           __builtin_shufflevector(xy2, c.z, 0, 13, 2, 3, 14, 5, 6, 15)}};
}

/// Whether every lane of m (each 0 or -1) is set. (The lanes' AND, without a short cut: GCC
/// reduces it in a few vector instructions; `all = all && m[l]` stored the mask and tested it a
/// lane at a time in a loop.)
[[gnu::always_inline]] inline bool all_set(Mask8 m) {
  std::int64_t all = -1;
  for (std::size_t l = 0; l < group; ++l) all &= m[l];
  return all != 0;
}

/// Whether any lane of m (each 0 or -1) is set.
[[gnu::always_inline]] inline bool any_set(Mask8 m) {
  std::int64_t any = 0;
  for (std::size_t l = 0; l < group; ++l) any |= m[l];
  return any != 0;
}

/// The square root of each lane (one vector instruction: the build does not set errno).
[[gnu::always_inline]] inline Double8 square_root(Double8 x) {
  for (std::size_t l = 0; l < group; ++l) x[l] = std::sqrt(x[l]);
  return x;
}

/// Lanes of `a` where `m` is set, of `b` elsewhere: their bits, picked by the mask's. (Bitwise,
/// where `m ? a : b` in a helper inlined into a clone became a branch per lane.)
[[gnu::always_inline]] inline Double8 select(Mask8 m, Double8 a, Double8 b) {
  return reinterpret_cast<Double8>((reinterpret_cast<Mask8>(a) & m) |
                                   (reinterpret_cast<Mask8>(b) & ~m));
}

}  // namespace regolith::flat
