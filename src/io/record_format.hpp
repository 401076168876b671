#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

// Every command builds its result as JSON (one object, or an array of objects with the same
// keys) and renders it in the format the user asked for. Keys are the interface: they carry the
// unit of each field (_deg, _rad_s, _h, _pa, ...).

namespace regolith::io {

using Record = nlohmann::ordered_json;

enum class OutputFormat { table, csv, json };

/// Throws InputError for anything but "table", "csv", "json".
OutputFormat parse_output_format(std::string_view text);

/// JSON: pretty-printed; non-finite numbers become null.
/// CSV: a header of the keys, one line per object; nested values as compact JSON; null empty.
/// Table: aligned columns for an array, "key  value" lines for one object; null as "-".
std::string render(const Record& record, OutputFormat format);

}  // namespace regolith::io
