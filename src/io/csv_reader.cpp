#include "io/csv_reader.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::io {

std::optional<double> parse_finite_number(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {  // no number at all, or out of range
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

CsvReader::CsvReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

bool CsvReader::next_data_line(std::string& line) {
  while (std::getline(in_, line)) {
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    return true;
  }
  return false;
}

const std::vector<std::string>& CsvReader::read_header() {
  std::string line;
  if (!next_data_line(line)) {
    throw InputError(fmt::format("{}: empty file, expected a CSV header line", source_));
  }
  header_ = split(line);
  return header_;
}

std::optional<std::vector<std::string>> CsvReader::next() {
  std::string line;
  if (!next_data_line(line)) return std::nullopt;
  auto fields = split(line);
  if (fields.size() != header_.size()) {
    throw InputError(fmt::format("{}:{}: malformed row: {} fields, the header has {}", source_,
                                 line_number_, fields.size(), header_.size()));
  }
  return fields;
}

std::optional<std::size_t> CsvReader::column(std::string_view name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header_.begin());
}

std::vector<std::string> CsvReader::split(const std::string& line) const {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        fields.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      fields.emplace_back();
    } else {
      fields.back() += ch;
    }
  }
  if (quoted) {
    throw InputError(
        fmt::format("{}:{}: malformed row: unterminated quote", source_, line_number_));
  }
  return fields;
}

}  // namespace regolith::io
