#include "install_paths.hpp"

#include <cstdlib>
#include <system_error>

namespace regolith::app {

namespace fs = std::filesystem;

fs::path executable_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path() : exe.parent_path();
}

fs::path find_data_dir() {
  std::error_code error;
  if (const char* env = std::getenv("REGOLITH_DATA"); env && *env)
    return fs::is_directory(env, error) ? fs::path(env) : fs::path();
  const fs::path beside = executable_dir() / ".." / "share" / "regolith" / "data";
  return fs::is_directory(beside, error) ? fs::weakly_canonical(beside, error) : fs::path();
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
