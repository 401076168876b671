#include "io/record_format.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::io {

namespace {

std::string number_text(double value, int digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{:.{}g}", value, digits);
}

// Text of a scalar cell; `digits` is the precision of floating-point numbers.
std::string cell_text(const Record& value, int digits, std::string_view null_text) {
  switch (value.type()) {
    case Record::value_t::null:
      return std::string(null_text);
    case Record::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case Record::value_t::string:
      return value.get<std::string>();
    case Record::value_t::number_float:
      return number_text(value.get<double>(), digits);
    case Record::value_t::number_integer:
    case Record::value_t::number_unsigned:
      return value.dump();
    default: {
      // Arrays of numbers (a latitude band) read better with the same precision as the cells.
      if (value.is_array() &&
          std::all_of(value.begin(), value.end(), [](const Record& v) { return v.is_number(); })) {
        std::vector<std::string> parts;
        for (const auto& v : value) parts.push_back(cell_text(v, digits, null_text));
        return fmt::format("[{}]", fmt::join(parts, ", "));
      }
      return value.dump();
    }
  }
}

std::string csv_escape(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) {
    if (ch == '"') quoted += '"';
    quoted += ch;
  }
  return quoted + '"';
}

std::vector<std::string> keys_of(const Record& object) {
  std::vector<std::string> keys;
  for (const auto& item : object.items()) keys.push_back(item.key());
  return keys;
}

Record as_rows(const Record& record) {
  return record.is_array() ? record : Record::array({record});
}

std::string render_csv(const Record& record) {
  const Record rows = as_rows(record);
  if (rows.empty()) return "";
  const auto keys = keys_of(rows.front());
  std::string out = fmt::format("{}\n", fmt::join(keys, ","));
  for (const auto& row : rows) {
    std::vector<std::string> cells;
    for (const auto& key : keys) {
      cells.push_back(csv_escape(row.contains(key) ? cell_text(row[key], 12, "") : ""));
    }
    out += fmt::format("{}\n", fmt::join(cells, ","));
  }
  return out;
}

std::string render_table(const Record& record) {
  constexpr int digits = 6;
  if (record.is_object()) {
    std::size_t width = 0;
    for (const auto& item : record.items()) width = std::max(width, item.key().size());
    std::string out;
    for (const auto& item : record.items()) {
      out += fmt::format("{:<{}}  {}\n", item.key(), width, cell_text(item.value(), digits, "-"));
    }
    return out;
  }
  if (record.empty()) return "(no rows)\n";
  const auto keys = keys_of(record.front());
  std::vector<std::vector<std::string>> cells;
  std::vector<std::size_t> widths;
  for (const auto& key : keys) widths.push_back(key.size());
  for (const auto& row : record) {
    auto& line = cells.emplace_back();
    for (std::size_t k = 0; k < keys.size(); ++k) {
      line.push_back(row.contains(keys[k]) ? cell_text(row[keys[k]], digits, "-") : "-");
      widths[k] = std::max(widths[k], line.back().size());
    }
  }
  auto format_line = [&](const std::vector<std::string>& line) {
    std::string text;
    for (std::size_t k = 0; k < line.size(); ++k) {
      text += fmt::format("{}{:>{}}", k == 0 ? "" : "  ", line[k], widths[k]);
    }
    return text + "\n";
  };
  std::string out = format_line(keys);
  for (const auto& line : cells) out += format_line(line);
  return out;
}

}  // namespace

OutputFormat parse_output_format(std::string_view text) {
  if (text == "table") return OutputFormat::table;
  if (text == "csv") return OutputFormat::csv;
  if (text == "json") return OutputFormat::json;
  throw InputError(fmt::format("--format = '{}': must be one of table, csv, json", text));
}

std::string render(const Record& record, OutputFormat format) {
  switch (format) {
    case OutputFormat::json:
      return record.dump(2) + "\n";
    case OutputFormat::csv:
      return render_csv(record);
    case OutputFormat::table:
      return render_table(record);
  }
  return {};
}

}  // namespace regolith::io
