#pragma once

#include <CLI/CLI.hpp>

namespace regolith::app {

/// Registers `regolith reproduce --out DIR`: the paper's four regimes of Bond number on one
/// settled lune, spun up the paper's way, then a report (report.md) of onset latitude, spin and
/// mode against the theory.
void add_reproduce_command(CLI::App& app);

}  // namespace regolith::app
