#pragma once

#include <CLI/CLI.hpp>

namespace regolith::app {

/// Registers `regolith figures --out DIR [...]`, which runs the Python figure maker
/// (python/regolith/figures.py) with Debian's interpreter and this build's module.
void add_figures_command(CLI::App& app);

}  // namespace regolith::app
