#include "sim/touch_search.hpp"

#include <algorithm>
#include <cstdint>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define REGOLITH_TOUCH_AVX512 1
#endif

namespace regolith::sim {

namespace {

// Entries are looked at in groups of eight from `begin` (the vector's width), and a call stops
// only between groups: both searches stop at the same entry.
constexpr std::size_t group = 8;

// Reach: the touched_reach test (a compile-time choice: the plain test pays nothing for it).
template <bool Reach>
TouchSearchResult search_one_by_one(const TouchColumns& c, std::size_t begin, std::size_t end,
                                    int room, const TouchOutput& out) {
  const std::size_t last = std::min(end, begin + touch_search_span);
  int touching = 0;
  int candidates = 0;
  std::size_t e = begin;
  while (e < last && touching < room) {
    const std::size_t group_end = std::min(last, e + group);
    for (; e < group_end; ++e) {
      const std::uint32_t i = c.row[e];
      const std::uint32_t j = c.neighbor[e];
      const Vec3 d = c.position[j] - c.position[i];
      const double dist2 = norm2(d);
      const double range = c.radius[i] + c.radius[j];
      double reach = range;
      if constexpr (Reach) reach += c.history_flag[e] != 0 ? c.touched_reach : 0.0;
      if (dist2 >= reach * reach) {
        if (c.history_flag[e] != 0)
          out.candidates[candidates++] = {static_cast<std::uint32_t>(e),
                                          static_cast<std::uint32_t>(touching)};
        c.history_flag[e] = 0;
        continue;
      }
      c.history_flag[e] = 1;
      out.entry[touching] = static_cast<std::uint32_t>(e);
      out.grain_i[touching] = i;
      out.grain_j[touching] = j;
      out.offset_x[touching] = d.x;
      out.offset_y[touching] = d.y;
      out.offset_z[touching] = d.z;
      out.distance2[touching] = dist2;
      out.radius_i[touching] = c.radius[i];
      out.radius_j[touching] = c.radius[j];
      ++touching;
    }
  }
  return {e, touching, candidates};
}

}  // namespace

TouchSearchResult search_touching_one_by_one(const TouchColumns& c, std::size_t begin,
                                             std::size_t end, int room, const TouchOutput& out) {
  return c.touched_reach > 0.0 ? search_one_by_one<true>(c, begin, end, room, out)
                               : search_one_by_one<false>(c, begin, end, room, out);
}

#ifdef REGOLITH_TOUCH_AVX512

namespace {

// (The helpers below pass vectors by value; they are always inlined, so no call with the
// AVX-512 ABI exists: -Wno-psabi, CMakeLists.txt.)
// GCC 12 reports its own intrinsics' deliberately undefined pass-through operands
// (_mm512_undefined_*) as maybe uninitialized once they are inlined here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

// Element `index` (0-23) of a, b and d laid end to end, in each lane.
__attribute__((target("avx512f"), always_inline)) inline __m512d pick(__m512d a, __m512d b,
                                                                      __m512d d, __m512i index) {
  return _mm512_mask_blend_pd(_mm512_cmpge_epu64_mask(index, _mm512_set1_epi64(16)),
                              _mm512_permutex2var_pd(a, index, b), _mm512_permutexvar_pd(index, d));
}

// One side of eight pairs: a grain's position and radius in each lane.
struct PairSide {
  __m512d x, y, z, radius;
};

// Grain i's position and radius in each lane. The eight entries of a group lie in a few
// consecutive rows: where those span fewer than eight, the rows' positions are read with three
// loads and each lane's picked out by permutes (a gather costs a load per lane); otherwise, or
// where eight rows would run past the columns, they are gathered.
__attribute__((target("avx512f,avx512vl,avx512bw"), always_inline)) inline PairSide row_side(
    const TouchColumns& c, const double* x, __m256i i, __mmask8 valid, std::uint32_t first_row,
    std::uint32_t last_row) {
  if (last_row - first_row < 8 && first_row + std::size_t{8} <= c.grains) {
    const double* p = x + 3 * std::size_t{first_row};
    const __m512d a = _mm512_loadu_pd(p);
    const __m512d b = _mm512_loadu_pd(p + 8);
    const __m512d d = _mm512_loadu_pd(p + 16);
    const __m512i k = _mm512_cvtepu32_epi64(
        _mm256_sub_epi32(i, _mm256_set1_epi32(static_cast<int>(first_row))));  // 0-7
    const __m512i k3 = _mm512_add_epi64(_mm512_add_epi64(k, k), k);
    const __m512i one = _mm512_set1_epi64(1);
    const __m512i k3_1 = _mm512_add_epi64(k3, one);
    return {pick(a, b, d, k3), pick(a, b, d, k3_1), pick(a, b, d, _mm512_add_epi64(k3_1, one)),
            _mm512_permutexvar_pd(k, _mm512_loadu_pd(c.radius + first_row))};
  }
  const __m512d zero = _mm512_setzero_pd();
  const __m256i i3 = _mm256_add_epi32(_mm256_add_epi32(i, i), i);
  return {_mm512_mask_i32gather_pd(zero, valid, i3, x, 8),
          _mm512_mask_i32gather_pd(zero, valid, i3, x + 1, 8),
          _mm512_mask_i32gather_pd(zero, valid, i3, x + 2, 8),
          _mm512_mask_i32gather_pd(zero, valid, i, c.radius, 8)};
}

// Lanes first, first + 2, first + 4 and first + 6 (128 bits each) of the positions' doubles
// from `offset` on: (x, y) or (y, z) of four grains.
__attribute__((target("avx512f,avx512dq"), always_inline)) inline __m512d four_pairs(
    const double* x, const std::uint32_t* k, int first, int offset) {
  auto at = [&](int lane) { return x + 3 * std::size_t{k[lane]} + offset; };
  __m512d v = _mm512_castpd128_pd512(_mm_loadu_pd(at(first)));
  v = _mm512_insertf64x2(v, _mm_loadu_pd(at(first + 2)), 1);
  v = _mm512_insertf64x2(v, _mm_loadu_pd(at(first + 4)), 2);
  return _mm512_insertf64x2(v, _mm_loadu_pd(at(first + 6)), 3);
}

// Grain j's position and radius in each lane: the position from two 16-byte loads per lane,
// (x, y) and (y, z), put together by inserts and unpacks, the radius from eight loads (four
// gather instructions measured slower on this kind of CPU). A lane past
// the group's end has j = 0 and reads grain 0: its result is masked off.
__attribute__((target("avx512f,avx512dq"), always_inline)) inline PairSide neighbor_side(
    const double* x, const double* radius, __m256i j) {
  alignas(32) std::uint32_t k[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(k), j);
  const __m512d xy_even = four_pairs(x, k, 0, 0), xy_odd = four_pairs(x, k, 1, 0);
  const __m512d yz_even = four_pairs(x, k, 0, 1), yz_odd = four_pairs(x, k, 1, 1);
  return {_mm512_unpacklo_pd(xy_even, xy_odd), _mm512_unpackhi_pd(xy_even, xy_odd),
          _mm512_unpackhi_pd(yz_even, yz_odd),
          _mm512_setr_pd(radius[k[0]], radius[k[1]], radius[k[2]], radius[k[3]], radius[k[4]],
                         radius[k[5]], radius[k[6]], radius[k[7]])};
}

// Zen 4 runs a compress straight to memory as a long microcoded sequence; compressed in a
// register and stored whole, the lanes past the pairs written are scratch that the next store
// overwrites (hence touch_search_overshoot).
__attribute__((target("avx512f,avx512vl,avx512bw,avx512dq,popcnt"))) TouchSearchResult
search_avx512(const TouchColumns& c, std::size_t begin, std::size_t end, int room,
              const TouchOutput& out) {
  const std::size_t last = std::min(end, begin + touch_search_span);
  const auto* x = reinterpret_cast<const double*>(c.position);  // x, y, z of grain k at 3k
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m128i one = _mm_set1_epi8(1);
  int touching = 0;
  int candidates = 0;
  std::size_t e = begin;
  while (e < last && touching < room) {
    const std::size_t n = std::min(group, last - e);
    const auto valid = static_cast<__mmask8>(n == group ? 0xFF : (1u << n) - 1u);
    const __m256i j = _mm256_maskz_loadu_epi32(valid, c.neighbor + e);
    const __m256i i = _mm256_maskz_loadu_epi32(valid, c.row + e);
    const PairSide own = row_side(c, x, i, valid, c.row[e], c.row[e + n - 1]);
    // d = x_j - x_i and |d|^2 = (dx dx + dy dy) + dz dz, as norm2 sums it.
    const PairSide other = neighbor_side(x, c.radius, j);
    const __m512d dx = _mm512_sub_pd(other.x, own.x);
    const __m512d dy = _mm512_sub_pd(other.y, own.y);
    const __m512d dz = _mm512_sub_pd(other.z, own.z);
    const __m512d dist2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                        _mm512_mul_pd(dz, dz));
    const __m512d range = _mm512_add_pd(own.radius, other.radius);
    // Touching: not (|d|^2 >= range^2), so a NaN counts as touching, as one pair at a time.
    const __mmask8 touch =
        _mm512_mask_cmp_pd_mask(valid, dist2, _mm512_mul_pd(range, range), _CMP_NGE_UQ);
    const auto apart = static_cast<__mmask8>(valid & ~touch);
    const __m128i flags = _mm_maskz_loadu_epi8(valid, c.history_flag + e);
    auto flagged = static_cast<unsigned>(_mm_mask_test_epi8_mask(apart, flags, flags)) & 0xFFu;
    _mm_mask_storeu_epi8(c.history_flag + e, valid, _mm_maskz_mov_epi8(touch, one));
    while (flagged != 0) {  // rare: a contact may have ended
      const unsigned lane = static_cast<unsigned>(__builtin_ctz(flagged));
      const unsigned before =
          static_cast<unsigned>(__builtin_popcount(touch & ((1u << lane) - 1u)));
      out.candidates[candidates++] = {static_cast<std::uint32_t>(e + lane),
                                      static_cast<std::uint32_t>(touching) + before};
      flagged &= flagged - 1u;
    }
    const __m256i entries = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(e)), lanes);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.entry + touching),
                        _mm256_maskz_compress_epi32(touch, entries));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.grain_i + touching),
                        _mm256_maskz_compress_epi32(touch, i));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.grain_j + touching),
                        _mm256_maskz_compress_epi32(touch, j));
    _mm512_storeu_pd(out.offset_x + touching, _mm512_maskz_compress_pd(touch, dx));
    _mm512_storeu_pd(out.offset_y + touching, _mm512_maskz_compress_pd(touch, dy));
    _mm512_storeu_pd(out.offset_z + touching, _mm512_maskz_compress_pd(touch, dz));
    _mm512_storeu_pd(out.distance2 + touching, _mm512_maskz_compress_pd(touch, dist2));
    _mm512_storeu_pd(out.radius_i + touching, _mm512_maskz_compress_pd(touch, own.radius));
    _mm512_storeu_pd(out.radius_j + touching, _mm512_maskz_compress_pd(touch, other.radius));
    touching += __builtin_popcount(touch);
    e += n;
  }
  return {e, touching, candidates};
}

bool processor_has_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
         __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
}

const bool use_avx512 = processor_has_avx512();

}  // namespace

TouchSearchResult search_touching(const TouchColumns& c, std::size_t begin, std::size_t end,
                                  int room, const TouchOutput& out) {
  // row_side's gathers index the columns by 3 k in a signed 32-bit lane: beyond 2^31 / 3 grains
  // (some 700 GB of them) one entry at a time.
  constexpr std::size_t gatherable = (std::size_t{1} << 31) / 3;
  return use_avx512 && c.grains < gatherable && c.touched_reach == 0.0
             ? search_avx512(c, begin, end, room, out)
             : search_touching_one_by_one(c, begin, end, room, out);
}

bool touch_search_is_vectorised() { return use_avx512; }

#else

TouchSearchResult search_touching(const TouchColumns& c, std::size_t begin, std::size_t end,
                                  int room, const TouchOutput& out) {
  return search_touching_one_by_one(c, begin, end, room, out);
}

bool touch_search_is_vectorised() { return false; }

#endif

}  // namespace regolith::sim
