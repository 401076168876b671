#pragma once

#include <CLI/CLI.hpp>

namespace regolith::app {

/// Registers `regolith shape info|failure MODEL ...` (docs/shapes.md).
void add_shape_commands(CLI::App& app);

}  // namespace regolith::app
