#pragma once

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/vec3.hpp"

// Strict reading of a TOML table: every key read is marked, finish() rejects the rest with a
// suggestion, and every error names the file, line, full key, value and allowed form.

namespace regolith::io {

class TomlReader {
 public:
  /// `prefix` is the dotted path of this table ("" for the root), `source` the file name.
  TomlReader(const toml::table& table, std::string prefix, std::string source);

  double number(std::string_view key, double fallback);
  double required_number(std::string_view key);
  std::optional<double> optional_number(std::string_view key);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, std::string fallback);
  /// One of `choices`; the error lists them.
  std::string choice(std::string_view key, std::string fallback,
                     const std::vector<std::string>& choices);
  Vec3 vector(std::string_view key, Vec3 fallback);
  Vec3 required_vector(std::string_view key);
  bool has(std::string_view key) const;
  /// The raw node (or nullptr), marked as read: for keys of more than one type.
  const toml::node* raw(std::string_view key) { return node(key); }
  /// Dotted path of this table.
  const std::string& path() const { return prefix_; }
  /// Sub-table reader (empty table if absent).
  TomlReader table(std::string_view key);
  /// Readers for an array of tables ([[key]]).
  std::vector<TomlReader> array_of_tables(std::string_view key);

  /// Throws InputError for any key never read, suggesting the closest known one.
  void finish() const;

  std::string key_path(std::string_view key) const;
  /// "file:line: " for a key of this table (or of the table itself).
  std::string where(std::string_view key = {}) const;

 private:
  const toml::node* node(std::string_view key);

  const toml::table* table_;
  toml::table empty_;
  std::string prefix_;
  std::string source_;
  std::set<std::string, std::less<>> known_;
};

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace regolith::io
