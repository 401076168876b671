#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace regolith::app {

/// Registers `regolith theory <subcommand>`: the analytic failure theory at the user's edge
/// (degrees in, degrees out; spin as the non-dimensional Omega).
void add_theory_commands(CLI::App& app, const std::string& default_catalog);

/// Parses "start:stop:step" (inclusive of stop within rounding) or "a,b,c" into degrees.
/// Throws InputError naming `option`.
std::vector<double> parse_latitude_list(const std::string& text, const std::string& option);

}  // namespace regolith::app
