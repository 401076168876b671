#pragma once

// A function marked REGOLITH_VECTOR_CLONES is compiled for AVX-512 (x86-64-v4), AVX2 (v3) and
// the baseline, and the loader picks the widest the processor has: 8, 4 or 2 doubles per
// instruction from one portable binary. Floating-point contraction is off in every build
// (CMakeLists.txt), so each clone performs the same roundings and gives the same bits.
//
// Not for a function whose generic-vector code compares (a mask from <, <=, ==, ..., as the
// flat loops' screens do): GCC 12 compiles such a comparison in a target_clones clone lane by
// lane (eight scalar compares and inserts for one vector compare), and the same in any helper
// compiled for the baseline and inlined into it. Such a function is defined in a file of its
// own that core/vector_versions.inc includes once per instruction set, each copy under
// REGOLITH_VECTOR_VERSION (a target attribute): compiled in its own target from the start, its
// comparisons are one instruction each. A helper it calls must not compare (flat::select and
// flat::byte_mask are bitwise for that reason).
//
// Neither a clone nor a version calls a function compiled for the baseline: its scalar helpers
// are always inlined. On some paths to such a call (and to the return after it) GCC 12 left out
// the vzeroupper that clears the vector registers' upper halves, and the baseline code that ran
// next, in SSE encodings that merge into those registers, ran several times slower: the lune's
// shell gravity went from 2 % to 12 % of a step behind a wall loop that called its scalar tail.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define REGOLITH_VECTOR_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define REGOLITH_VECTOR_CLONES
#endif
