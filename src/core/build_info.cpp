#include "core/build_info.hpp"

#include <fstream>

namespace regolith {

BuildInfo build_info() {
  BuildInfo b;
  b.version = REGOLITH_BUILD_VERSION;
  b.git_commit = std::string(build_git_commit) + (build_git_dirty ? " (uncommitted changes)" : "");
  b.compiler = REGOLITH_BUILD_COMPILER;
  b.build_type = REGOLITH_BUILD_TYPE;
  b.flags = REGOLITH_BUILD_FLAGS;
  return b;
}

std::string engine_vector_version() {
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
  // The same test GCC's multiversioning resolver makes for each clone's arch= target.
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) return "x86-64-v4";
  if (__builtin_cpu_supports("x86-64-v3")) return "x86-64-v3";
#endif
  return "baseline";
}

std::string processor_name() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) break;
    std::string name = line.substr(colon + 1);
    name.erase(0, name.find_first_not_of(" \t"));
    return name;
  }
  return "";
}

}  // namespace regolith
