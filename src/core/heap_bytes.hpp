#pragma once

#include <cstddef>
#include <vector>

namespace regolith {

/// Bytes the vectors hold on the heap: their capacities, which is what they cost (a vector
/// grown by push_back may hold up to twice its size).
template <class... T>
std::size_t heap_bytes(const std::vector<T>&... vectors) {
  return ((vectors.capacity() * sizeof(T)) + ... + std::size_t{0});
}

}  // namespace regolith
