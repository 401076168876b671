#pragma once

#include <filesystem>
#include <map>
#include <string>

// The index of a folder of shape models (data/shapes/index.csv: one row per model, with at least
// the columns file, lcdb_number and n_facets; units km or m optional), read to find a catalog body's model.

namespace regolith::io {

struct IndexedShape {
  std::filesystem::path file;  ///< the model, inside the folder
  std::string body;            ///< the index's body name ("" when it has no body column)
  std::size_t facets = 0;
  double unit = 1000.0;  ///< metres per model length unit (the index's units column; km if none)
};

/// Each LCDB number's model; where a body has several (Itokawa at two resolutions), the one
/// with the most facets. Throws InputError naming the file and line for a missing folder, index
/// or column, a facet count that is not a whole number, or a model file that is not there.
std::map<std::string, IndexedShape> read_shape_index(const std::filesystem::path& folder);

}  // namespace regolith::io
