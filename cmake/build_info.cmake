# Writes OUT (a C++ file) with the source tree's git commit and whether it had uncommitted
# changes, run at every build so a binary names the commit it was built from. The file is
# rewritten only when its text changes, so an unchanged tree rebuilds nothing.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse HEAD
  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed)
  set(commit "unknown (not built from a git checkout)")
  set(dirty "false")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    set(dirty "true")
  else()
    set(dirty "false")
  endif()
endif()
set(text "// Written by cmake/build_info.cmake at build time.
#include \"core/build_info.hpp\"
namespace regolith {
const char* const build_git_commit = \"${commit}\";
const bool build_git_dirty = ${dirty};
}  // namespace regolith
")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
