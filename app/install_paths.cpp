#include "install_paths.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::app {

namespace fs = std::filesystem;

fs::path executable_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path() : exe.parent_path();
}

namespace {

fs::path installed_data() { return executable_dir() / ".." / "share" / "regolith" / "data"; }

}  // namespace

fs::path find_data_dir() {
  std::error_code error;
  if (const char* env = std::getenv("REGOLITH_DATA"); env && *env)
    return fs::is_directory(env, error) ? fs::path(env) : fs::path();
  const fs::path beside = installed_data();
  return fs::is_directory(beside, error) ? fs::weakly_canonical(beside, error) : fs::path();
}

fs::path data_dir() {
  fs::path found = find_data_dir();
  if (!found.empty()) return found;
  if (const char* env = std::getenv("REGOLITH_DATA"); env && *env)
    throw InputError(fmt::format("REGOLITH_DATA = '{}': not a folder", env));
  throw InputError(fmt::format(
      "cannot find regolith's data: looked in {} (set REGOLITH_DATA to the data folder)",
      installed_data().lexically_normal().string()));
}

fs::path python_package_dir() {
  std::error_code error;
  for (const fs::path& candidate : {executable_dir() / ".." / "lib" / "regolith" / "python",
                                    executable_dir() / ".." / "python"}) {
    if (fs::is_regular_file(candidate / "regolith" / "__init__.py", error))
      return fs::weakly_canonical(candidate, error);
  }
  return {};
}

}  // namespace regolith::app
