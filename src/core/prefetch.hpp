#pragma once

#include <cstddef>

// Asking for cache lines ahead of the loops that need them.
//
// Writing: a grain's lines are written by the thread that owns its block, but the other threads
// read some of them (a row's neighbours in the pair loop, the owners of ghosts): when the owner
// writes them next, each such line has to be taken back from another core first. A plain loop
// waits for those round trips one after another; asking for the lines some rows ahead, in the
// state for writing, overlaps them.
//
// Reading: on a bed larger than the caches a loop that reads a dozen columns at once gets
// ahead of the hardware's prefetcher, which then leaves it waiting on memory.

namespace regolith {

/// Asks for the cache line holding `p` in the state for writing (x86 PREFETCHW, a NOP on
/// processors without it; elsewhere the compiler's write prefetch). Never faults.
inline void prefetch_for_write(const void* p) {
#if defined(__x86_64__) || defined(__i386__)
  asm volatile("prefetchw %0" : : "m"(*static_cast<const char*>(p)));
#else
  __builtin_prefetch(p, 1);
#endif
}

/// Asks for the cache line holding `p`, to be read. Never faults.
inline void prefetch_for_read(const void* p) { __builtin_prefetch(p, 0, 3); }

/// Asks for the lines of [p, p + bytes), one ask per 64 bytes (a range that does not start on
/// a line leaves its last part to the range after it).
inline void prefetch_range_for_read(const void* p, std::size_t bytes) {
  for (std::size_t offset = 0; offset < bytes; offset += 64)
    prefetch_for_read(static_cast<const char*>(p) + offset);
}
inline void prefetch_range_for_write(const void* p, std::size_t bytes) {
  for (std::size_t offset = 0; offset < bytes; offset += 64)
    prefetch_for_write(static_cast<const char*>(p) + offset);
}

/// For a loop writing rows [begin, end) of arrays of T: called at each row, it asks at every
/// rows_per_ask-th row for the group of rows_per_ask rows (three 64-byte lines) `ahead` rows
/// on, and at `begin` for the first groups. Only whole groups before `end`: the rows after it
/// may be another thread's.
template <class T>
struct WriteAhead {
  static constexpr std::size_t line = 64;
  static_assert(3 * line % sizeof(T) == 0, "three lines must hold whole rows");
  static constexpr std::size_t rows_per_ask = 3 * line / sizeof(T);
  static constexpr std::size_t ahead = 2 * rows_per_ask;

  template <class... Array>
  static void at(std::size_t i, std::size_t begin, std::size_t end, Array*... columns) {
    if (i == begin) {
      for (std::size_t r = begin; r < begin + ahead && r + rows_per_ask <= end; r += rows_per_ask)
        ask(r, columns...);
    }
    if ((i - begin) % rows_per_ask == 0 && i + ahead + rows_per_ask <= end)
      ask(i + ahead, columns...);
  }

 private:
  template <class... Array>
  static void ask(std::size_t row, Array*... columns) {
    (prefetch_range_for_write(columns + row, rows_per_ask * sizeof(T)), ...);
  }
};

}  // namespace regolith
