#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// A small RFC 4180 reader: comma-separated fields, double quotes around fields that hold commas
// or quotes ("" inside a quoted field is one quote). Lines starting with '#' are comments.
// Records spanning several lines are not supported (no catalog here has them).

namespace regolith::io {

/// A whole field read as a finite number ("1e-3", "-2.5"), or nullopt for anything else: empty,
/// trailing characters, "nan", "inf", out of range.
std::optional<double> parse_finite_number(const std::string& text);

class CsvReader {
 public:
  /// `source` names the input in error messages (a file path).
  CsvReader(std::istream& in, std::string source);

  /// Reads the header line; throws InputError when the input is empty.
  const std::vector<std::string>& read_header();

  /// Next record, or nullopt at the end. Throws InputError on an unterminated quote or a field
  /// count that differs from the header's, naming source and line.
  std::optional<std::vector<std::string>> next();

  /// Index of a header column, or nullopt.
  std::optional<std::size_t> column(std::string_view name) const;

  std::size_t line_number() const { return line_number_; }
  const std::string& source() const { return source_; }

 private:
  std::vector<std::string> split(const std::string& line) const;
  bool next_data_line(std::string& line);

  std::istream& in_;
  std::string source_;
  std::size_t line_number_ = 0;
  std::vector<std::string> header_;
};

}  // namespace regolith::io
