#include "io/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::io {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

TomlReader::TomlReader(const toml::table& table, std::string prefix, std::string source)
    : table_(&table), prefix_(std::move(prefix)), source_(std::move(source)) {}

std::string TomlReader::key_path(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : fmt::format("{}.{}", prefix_, key);
}

std::string TomlReader::where(std::string_view key) const {
  const toml::node* n = key.empty() ? static_cast<const toml::node*>(table_) : table_->get(key);
  if (n && n->source().begin.line > 0)
    return fmt::format("{}:{}: ", source_, n->source().begin.line);
  return fmt::format("{}: ", source_);
}

const toml::node* TomlReader::node(std::string_view key) {
  known_.emplace(key);
  return table_->get(key);
}

bool TomlReader::has(std::string_view key) const { return table_->contains(key); }

std::optional<double> TomlReader::optional_number(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (auto v = n->value<double>()) {
    if (!std::isfinite(*v)) {
      throw InputError(
          fmt::format("{}{} = {}: must be a finite number", where(key), key_path(key), *v));
    }
    return *v;
  }
  throw InputError(fmt::format("{}{}: must be a number", where(key), key_path(key)));
}

double TomlReader::number(std::string_view key, double fallback) {
  return optional_number(key).value_or(fallback);
}

double TomlReader::required_number(std::string_view key) {
  if (auto v = optional_number(key)) return *v;
  throw InputError(fmt::format("{}missing key {} (a number)", where(), key_path(key)));
}

bool TomlReader::boolean(std::string_view key, bool fallback) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (auto v = n->value<bool>()) return *v;
  throw InputError(fmt::format("{}{}: must be true or false", where(key), key_path(key)));
}

std::string TomlReader::string(std::string_view key, std::string fallback) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  if (auto v = n->value<std::string>()) return *v;
  throw InputError(fmt::format("{}{}: must be a string", where(key), key_path(key)));
}

std::string TomlReader::choice(std::string_view key, std::string fallback,
                               const std::vector<std::string>& choices) {
  std::string value = string(key, std::move(fallback));
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    throw InputError(fmt::format("{}{} = \"{}\": must be one of {}", where(key), key_path(key),
                                 value, fmt::join(choices, ", ")));
  }
  return value;
}

Vec3 TomlReader::vector(std::string_view key, Vec3 fallback) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  std::vector<double> values;
  if (a) {
    for (const auto& item : *a) {
      if (auto v = item.value<double>()) values.push_back(*v);
    }
  }
  if (!a || values.size() != 3 || a->size() != 3) {
    throw InputError(fmt::format("{}{}: must be an array of three numbers, e.g. [0.0, 0.0, -9.81]",
                                 where(key), key_path(key)));
  }
  for (double v : values) {
    if (!std::isfinite(v)) {
      throw InputError(fmt::format("{}{} = [{}, {}, {}]: every entry must be a finite number",
                                   where(key), key_path(key), values[0], values[1], values[2]));
    }
  }
  return {values[0], values[1], values[2]};
}

Vec3 TomlReader::required_vector(std::string_view key) {
  if (!has(key)) {
    throw InputError(
        fmt::format("{}missing key {} (an array of three numbers)", where(), key_path(key)));
  }
  return vector(key, {});
}

TomlReader TomlReader::table(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return TomlReader(empty_, key_path(key), source_);
  if (const toml::table* t = n->as_table()) return TomlReader(*t, key_path(key), source_);
  throw InputError(fmt::format("{}{}: must be a table", where(key), key_path(key)));
}

std::vector<TomlReader> TomlReader::array_of_tables(std::string_view key) {
  std::vector<TomlReader> out;
  const toml::node* n = node(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a)
    throw InputError(fmt::format("{}{}: must be an array of tables ([[{}]])", where(key),
                                 key_path(key), key_path(key)));
  std::size_t index = 0;
  for (const auto& item : *a) {
    const toml::table* t = item.as_table();
    if (!t) {
      throw InputError(fmt::format("{}{}[{}]: must be a table", where(key), key_path(key), index));
    }
    out.emplace_back(*t, fmt::format("{}[{}]", key_path(key), index), source_);
    ++index;
  }
  return out;
}

void TomlReader::finish() const {
  for (const auto& [key, value] : *table_) {
    const std::string_view name = key.str();
    if (known_.count(name)) continue;
    std::string suggestion;
    std::size_t best = 3;  // suggest only close matches
    for (const auto& k : known_) {
      const std::size_t d = edit_distance(name, k);
      if (d < best) {
        best = d;
        suggestion = k;
      }
    }
    const auto line = value.source().begin.line;
    throw InputError(fmt::format(
        "{}:{}: unknown key {}{}", source_, line, key_path(name),
        suggestion.empty() ? "" : fmt::format(" (did you mean {}?)", key_path(suggestion))));
  }
}

}  // namespace regolith::io
