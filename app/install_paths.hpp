#pragma once

#include <filesystem>

// Where the binary finds what ships with it, at run time and relative to itself, so a build
// tree and an installed prefix (bin/, share/regolith/data, lib/regolith/python) both work and
// either can be moved: no source or build path is compiled in.

namespace regolith::app {

/// The folder of the running binary (/proc/self/exe).
std::filesystem::path executable_dir();

/// The shipped data (data/ of the source): $REGOLITH_DATA when set, else
/// EXE/../share/regolith/data (an installed prefix, and the build tree, where CMake links it);
/// empty when neither is a folder.
std::filesystem::path find_data_dir();

/// The folder holding the `regolith` Python package: EXE/../lib/regolith/python (installed) or
/// EXE/../python (the build tree); empty when neither exists.
std::filesystem::path python_package_dir();

}  // namespace regolith::app
