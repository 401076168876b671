#include "io/shape_index.hpp"

#include <fstream>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "io/csv_reader.hpp"

namespace regolith::io {

std::map<std::string, IndexedShape> read_shape_index(const std::filesystem::path& folder) {
  const std::filesystem::path index = folder / "index.csv";
  std::ifstream in(index);
  if (!in) throw InputError(fmt::format("{}: cannot open the shape models' index", index.string()));
  CsvReader csv(in, index.string());
  csv.read_header();
  const auto file = csv.column("file"), number = csv.column("lcdb_number"),
             facets = csv.column("n_facets"), body = csv.column("body"),
             units = csv.column("units");
  for (const auto& [name, col] : {std::pair{"file", file}, std::pair{"lcdb_number", number},
                                  std::pair{"n_facets", facets}})
    if (!col) throw InputError(fmt::format("{}: no '{}' column", index.string(), name));
  std::map<std::string, IndexedShape> out;
  while (const auto row = csv.next()) {
    const std::string& key = (*row)[*number];
    if (key.empty()) continue;  // a model of no catalogued body
    const auto count = parse_finite_number((*row)[*facets]);
    if (!count || *count < 4 || *count != static_cast<double>(static_cast<std::size_t>(*count)))
      throw InputError(fmt::format("{}:{}: n_facets = '{}' is not a facet count", index.string(),
                                   csv.line_number(), (*row)[*facets]));
    IndexedShape s{folder / (*row)[*file], body ? (*row)[*body] : "",
                   static_cast<std::size_t>(*count)};
    if (units) {
      const std::string& u = (*row)[*units];
      if (u == "m") s.unit = 1.0;
      else if (u != "km" && !u.empty())
        throw InputError(fmt::format("{}:{}: units = '{}': must be km or m", index.string(),
                                     csv.line_number(), u));
    }
    if (!std::filesystem::is_regular_file(s.file))
      throw InputError(fmt::format("{}:{}: model '{}' is not in the folder", index.string(),
                                   csv.line_number(), (*row)[*file]));
    auto [at, inserted] = out.emplace(key, s);
    if (!inserted && s.facets > at->second.facets) at->second = s;
  }
  return out;
}

}  // namespace regolith::io
