#pragma once

#include <string>

// What built this binary, for provenance (run.json, `regolith --version --verbose`).

namespace regolith {

extern const char* const build_git_commit;  ///< the source tree's commit at build time
extern const bool build_git_dirty;          ///< whether tracked files had uncommitted changes

struct BuildInfo {
  std::string version;     ///< the project's version (CMake's PROJECT_VERSION)
  std::string git_commit;  ///< with " (uncommitted changes)" when the tree was dirty
  std::string compiler;    ///< id and version, e.g. "GNU 12.2.0"
  std::string build_type;  ///< Release, RelWithDebInfo, ...
  std::string flags;       ///< the C++ flags of that build type
};
BuildInfo build_info();

/// The instruction-set version the loader picks for the engine's vector code on this
/// processor: "x86-64-v4" (AVX-512), "x86-64-v3" (AVX2, FMA) or "baseline" (core/vector_clones.hpp).
std::string engine_vector_version();

/// The processor's model name (/proc/cpuinfo), "" when unknown.
std::string processor_name();

}  // namespace regolith
