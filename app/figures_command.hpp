#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace regolith::app {

/// Registers `regolith figures --out DIR [...]`, which runs the Python figure maker
/// (python/regolith/figures.py) with Debian's interpreter and this build's module.
void add_figures_command(CLI::App& app);

/// Replaces this process by `python -m MODULE ARGS...` (Debian's interpreter, this build's
/// package first on PYTHONPATH); exits with 2 when the build has no Python.
[[noreturn]] void exec_python_module(const std::string& module,
                                     const std::vector<std::string>& args);

}  // namespace regolith::app
