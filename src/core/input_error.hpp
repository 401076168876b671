#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

// Bad input is reported with the name of the offending parameter (as the caller knows it: a CLI
// option, a config key, a catalog row), the value, and the allowed range.

namespace regolith {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Throws InputError unless lo < value < hi. `unit` is appended to the range text (may be empty).
void require_open_interval(std::string_view name, double value, double lo, double hi,
                           std::string_view unit = "");
/// Throws InputError unless lo <= value <= hi.
void require_closed_interval(std::string_view name, double value, double lo, double hi,
                             std::string_view unit = "");
/// Throws InputError unless value > 0 (and finite).
void require_positive(std::string_view name, double value, std::string_view unit = "");
/// Throws InputError unless value >= 0 (and finite).
void require_non_negative(std::string_view name, double value, std::string_view unit = "");

/// Formats a double compactly for messages (up to 10 significant digits).
std::string format_number(double value);

}  // namespace regolith
