#pragma once

// A function marked REGOLITH_VECTOR_CLONES is compiled for AVX-512 (x86-64-v4), AVX2 (v3) and
// the baseline, and the loader picks the widest the processor has: 8, 4 or 2 doubles per
// instruction from one portable binary. Floating-point contraction is off in every build
// (CMakeLists.txt), so each clone performs the same roundings and gives the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define REGOLITH_VECTOR_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define REGOLITH_VECTOR_CLONES
#endif
