// Includes the file named by REGOLITH_VECTOR_VERSIONED once per instruction set, with
// REGOLITH_VECTOR_VERSION defined as the target attribute of that copy: its functions become
// versions of one function (GCC's function multiversioning), and the loader picks the widest the
// processor has, as for REGOLITH_VECTOR_CLONES (see core/vector_clones.hpp for why these are
// not clones). No include guard: meant to be included once per versioned file, as
//
//   #define REGOLITH_VECTOR_VERSIONED "sim/drift_loop.inc"
//   #include "core/vector_versions.inc"
#ifndef REGOLITH_VECTOR_VERSIONED
#error "define REGOLITH_VECTOR_VERSIONED as the file to include once per instruction set"
#endif

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define REGOLITH_VECTOR_VERSION __attribute__((target("arch=x86-64-v4")))
#include REGOLITH_VECTOR_VERSIONED
#undef REGOLITH_VECTOR_VERSION
#define REGOLITH_VECTOR_VERSION __attribute__((target("arch=x86-64-v3")))
#include REGOLITH_VECTOR_VERSIONED
#undef REGOLITH_VECTOR_VERSION
#define REGOLITH_VECTOR_VERSION __attribute__((target("default")))
#include REGOLITH_VECTOR_VERSIONED
#undef REGOLITH_VECTOR_VERSION
#else
#define REGOLITH_VECTOR_VERSION
#include REGOLITH_VECTOR_VERSIONED
#undef REGOLITH_VECTOR_VERSION
#endif

#undef REGOLITH_VECTOR_VERSIONED
