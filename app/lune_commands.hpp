#pragma once

#include <CLI/CLI.hpp>

namespace regolith::app {

/// Registers `regolith settle CONFIG --out DIR` (the paper's settling of a lune bed) and
/// `regolith simulate CONFIG --out DIR` (settle, or start from a settled bed, then run at spin),
/// both with `--resume DIR`; and `regolith calibrate CONFIG` (the grains' bulk friction angle).
void add_lune_commands(CLI::App& app);

}  // namespace regolith::app
