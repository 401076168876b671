#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// Reads an asteroid spin catalog in the column layout of the Asteroid Lightcurve Database
// (Warner, Harris & Pravec 2009, Icarus 202, 134; PDS4 bundle urn:nasa:pds:ast-lightcurve-database
// V4.0) as shipped in data/lcdb/. Required columns: diam_km, period_h. Optional: number, name,
// desig, period_flag, U, survey, diam_source, family. Columns are found by header name.

namespace regolith::io {

/// LCDB period quality U: 1- < 1 < 1+ < 2- < 2 < 2+ < 3- < 3. The LCDB calls 2- and above
/// "useful for statistical studies".
class QualityCode {
 public:
  /// Throws InputError naming `what` for anything but the eight codes above.
  static QualityCode parse(std::string_view code, std::string_view what);
  /// Like parse, but nullopt for an empty or unknown code.
  static std::optional<QualityCode> try_parse(std::string_view code);

  int rank() const { return rank_; }
  std::string text() const;
  friend bool operator<(QualityCode a, QualityCode b) { return a.rank_ < b.rank_; }

 private:
  explicit QualityCode(int rank) : rank_(rank) {}
  int rank_;
};

struct CatalogFilter {
  QualityCode min_quality = QualityCode::parse("2-", "min_quality");
  bool include_period_limits = false;      ///< keep rows whose period is only a bound (> or <)
  bool include_wide_field_surveys = true;  ///< keep SWF/DWF survey-only periods (LCDB: caution)
};

struct CatalogEntry {
  std::size_t line;  ///< line in the source file
  std::string number;
  std::string name;
  std::string designation;
  std::string family;
  double diameter_km;
  std::string diameter_source;  ///< LCDB DiamSource; C = calculated from H and an albedo
  double period_h;
  std::string period_flag;
  std::string quality;
  std::string survey;
};

struct CatalogSelection {
  std::vector<CatalogEntry> entries;
  std::size_t rows = 0;
  std::size_t skipped_no_diameter = 0;
  std::size_t skipped_no_period = 0;
  std::size_t skipped_quality = 0;
  std::size_t skipped_period_limit = 0;
  std::size_t skipped_survey = 0;
};

/// Throws InputError naming the file and line for a malformed row (field count, a number that
/// does not parse, a period or diameter <= 0), or when a required column is missing.
CatalogSelection read_lcdb_catalog(const std::filesystem::path& path, const CatalogFilter& filter);

}  // namespace regolith::io
