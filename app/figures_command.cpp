#include "figures_command.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>

#include "install_paths.hpp"

namespace regolith::app {

[[noreturn]] void exec_python_module(const std::string& module,
                                     const std::vector<std::string>& forwarded) {
  const std::string python = REGOLITH_PYTHON_EXECUTABLE;
  if (python.empty()) {
    fmt::print(stderr, "regolith: error: this build has no Python module (REGOLITH_PYTHON=OFF)\n");
    std::exit(2);
  }
  // The package beside this binary comes first; a PYTHONPATH the user set stays behind it.
  const std::filesystem::path package = python_package_dir();
  if (package.empty()) {
    fmt::print(stderr, "regolith: error: no regolith Python package beside {} (looked in "
                       "../lib/regolith/python and ../python)\n",
               executable_dir().string());
    std::exit(2);
  }
  std::string path = package.string();
  if (const char* user = std::getenv("PYTHONPATH"); user && *user) path += fmt::format(":{}", user);
  ::setenv("PYTHONPATH", path.c_str(), 1);
  // The package finds the same data as this binary.
  if (const auto data = find_data_dir(); !data.empty()) ::setenv("REGOLITH_DATA", data.c_str(), 0);
  ::setenv("MPLBACKEND", "Agg", 0);

  std::vector<std::string> args{python, "-m", module};
  args.insert(args.end(), forwarded.begin(), forwarded.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(python.c_str(), argv.data());
  fmt::print(stderr, "regolith: error: cannot run {}: {}\n", python, std::strerror(errno));
  std::exit(2);
}

void add_figures_command(CLI::App& app) {
  CLI::App* figures = app.add_subcommand(
      "figures",
      "Write the theory's figures (phase diagram, failure spin, LCDB survey) as PNG and PDF; "
      "options go to the figure maker (regolith figures --help lists them)");
  figures->allow_extras();
  figures->prefix_command();
  figures->set_help_flag();
  figures->callback([figures] { exec_python_module("regolith.figures", figures->remaining()); });
}

}  // namespace regolith::app
