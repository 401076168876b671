#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "io/record_format.hpp"

// The --format and --output options every subcommand shares, and where its result goes.

namespace regolith::app {

struct OutputOptions {
  std::string format = "table";
  std::string output;  ///< empty: standard output

  void add_to(CLI::App& command);
  io::OutputFormat parsed_format() const;
};

/// Renders the record and writes it to --output (atomically) or standard output.
void emit(const io::Record& record, const OutputOptions& options);
/// Writes already-rendered text the same way.
void emit_text(const std::string& text, const OutputOptions& options);

}  // namespace regolith::app
