#pragma once

#include <cstddef>
#include <cstdint>

#include "core/vec3.hpp"

// The first half of the pair loop: which of the neighbour list's pairs touch. One pair at a time,
// the loop branched on each pair's test, whose outcome is random for the quarter of the bed's
// pairs that do not touch, and a profile put a fifth of the step in this search. With AVX-512
// the search takes eight entries per instruction, across rows (each entry knows its row,
// NeighborList::rows): it loads grain j's position and radius, picks grain i's out of its
// rows' columns, compares, and writes the touching pairs out compressed, with no branch per
// pair. The test is the one a pair at a time makes (the same subtractions, the same sum for the
// squared distance, the same comparison, NaN counted as touching), so the same pairs touch, in
// the same order. What the test computed (the offset, the squared distance, the radii) goes
// into the batch with each touching pair, so the gather reads those columns no more.

namespace regolith::sim {

/// The columns the search reads, and the flags it keeps (NeighborList::history_flags: 1 after
/// an entry is found touching, 0 after it is found apart).
struct TouchColumns {
  std::size_t grains;  ///< the length of position and radius
  const Vec3* position;
  const double* radius;
  const std::uint32_t* neighbor;  ///< by entry: grain j
  const std::uint32_t* row;       ///< by entry: grain i
  std::uint8_t* history_flag;     ///< by entry
  /// [m] JKR adhesion: an entry whose flag is set counts as touching out to this much past
  /// r_i + r_j (a contact that may hold in tension; the law decides). 0: no such reach, and the
  /// test is the plain one.
  double touched_reach = 0.0;
};

/// An entry found apart whose flag was set: its contact may have just ended, and its history is
/// to be looked at. touching_before: the touching pairs this call wrote out before it.
struct EndedCandidate {
  std::uint32_t entry;
  std::uint32_t touching_before;
};

/// Where the touching pairs go: entry, grain i and grain j, and what the test computed for each,
/// as the contact law's batch takes it (contact/contact_batch.hpp): the offset x_j - x_i, its
/// squared length and both radii. One array each. A call may write up to
/// touch_search_overshoot pairs past `room` (and, with AVX-512, scratch past those).
struct TouchOutput {
  std::uint32_t* entry;
  std::uint32_t* grain_i;
  std::uint32_t* grain_j;
  double* offset_x;
  double* offset_y;
  double* offset_z;
  double* distance2;
  double* radius_i;
  double* radius_j;
  EndedCandidate* candidates;  ///< room for touch_search_span
};

/// Entries one call looks at, at most.
inline constexpr std::size_t touch_search_span = 256;
/// How far past `room` a call may write: the output arrays need this many elements beyond it.
inline constexpr int touch_search_overshoot = 8;

struct TouchSearchResult {
  std::size_t next_entry;  ///< the first entry not looked at
  int touching;            ///< pairs written out
  int candidates;          ///< ended candidates written out
};

/// Looks at entries from `begin` on, in order, up to `end` or touch_search_span of them, and
/// stops early once `room` or more touching pairs have been written (after the group of entries
/// that reached it: up to room + 7). Writes the touching pairs and the candidates in entry
/// order, and sets each looked-at entry's flag. The AVX-512 search where the processor has it
/// (and no touched_reach is asked for).
TouchSearchResult search_touching(const TouchColumns& columns, std::size_t begin, std::size_t end,
                                  int room, const TouchOutput& out);

/// The same, one entry at a time (any processor); the two give the same output.
TouchSearchResult search_touching_one_by_one(const TouchColumns& columns, std::size_t begin,
                                             std::size_t end, int room, const TouchOutput& out);

/// Whether search_touching uses AVX-512 on this processor.
bool touch_search_is_vectorised();

}  // namespace regolith::sim
