#include "core/input_error.hpp"

#include <cmath>

#include <fmt/format.h>

namespace regolith {

namespace {

std::string unit_suffix(std::string_view unit) {
  return unit.empty() ? std::string() : fmt::format(" {}", unit);
}

[[noreturn]] void fail(std::string_view name, double value, std::string_view range) {
  throw InputError(fmt::format("{} = {}: must be {}", name, format_number(value), range));
}

}  // namespace

std::string format_number(double value) { return fmt::format("{:.10g}", value); }

void require_open_interval(std::string_view name, double value, double lo, double hi,
                           std::string_view unit) {
  if (!(value > lo && value < hi)) {
    fail(name, value,
         fmt::format("in ({}, {}){}", format_number(lo), format_number(hi), unit_suffix(unit)));
  }
}

void require_closed_interval(std::string_view name, double value, double lo, double hi,
                             std::string_view unit) {
  if (!(value >= lo && value <= hi)) {
    fail(name, value,
         fmt::format("in [{}, {}]{}", format_number(lo), format_number(hi), unit_suffix(unit)));
  }
}

void require_positive(std::string_view name, double value, std::string_view unit) {
  if (!(value > 0.0 && std::isfinite(value))) {
    fail(name, value,
         fmt::format("positive and finite{}", unit.empty() ? "" : fmt::format(" [{}]", unit)));
  }
}

void require_non_negative(std::string_view name, double value, std::string_view unit) {
  if (!(value >= 0.0 && std::isfinite(value))) {
    fail(name, value,
         fmt::format("non-negative and finite{}", unit.empty() ? "" : fmt::format(" [{}]", unit)));
  }
}

}  // namespace regolith
