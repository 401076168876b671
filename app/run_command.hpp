#pragma once

#include <CLI/CLI.hpp>

namespace regolith::app {

/// Registers `regolith run SCENE.toml --out DIR`: runs a DEM scene and writes its outputs.
void add_run_command(CLI::App& app);

}  // namespace regolith::app
