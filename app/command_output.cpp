#include "command_output.hpp"

#include <iostream>

#include "io/atomic_file.hpp"

namespace regolith::app {

void OutputOptions::add_to(CLI::App& command) {
  command.add_option("--format", format, "Output format: table (for people), csv or json")
      ->default_val("table");
  command.add_option("--output", output,
                     "Write to this file (atomically: a failed run leaves an earlier file intact) "
                     "instead of standard output")
      ->check(CLI::Validator(
          [](std::string& path) -> std::string {
            try {
              io::check_output_file(path, "--output");
            } catch (const std::exception& e) {
              return e.what();
            }
            return {};
          },
          "FILE"));
}

io::OutputFormat OutputOptions::parsed_format() const { return io::parse_output_format(format); }

void emit_text(const std::string& text, const OutputOptions& options) {
  if (options.output.empty()) {
    std::cout << text << std::flush;
  } else {
    io::write_file_atomically(options.output, text);
  }
}

void emit(const io::Record& record, const OutputOptions& options) {
  emit_text(io::render(record, options.parsed_format()), options);
}

}  // namespace regolith::app
