#include "io/lcdb_catalog.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "io/input_file.hpp"
#include "io/csv_reader.hpp"

namespace regolith::io {

namespace {

constexpr std::array<std::string_view, 8> quality_codes = {"1-", "1",  "1+", "2-",
                                                           "2",  "2+", "3-", "3"};

std::optional<double> parse_number(std::string_view text) {
  double value = 0.0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

bool is_wide_field_survey(std::string_view survey) { return survey == "SWF" || survey == "DWF"; }

}  // namespace

std::optional<QualityCode> QualityCode::try_parse(std::string_view code) {
  for (std::size_t i = 0; i < quality_codes.size(); ++i) {
    if (quality_codes[i] == code) return QualityCode(static_cast<int>(i));
  }
  return std::nullopt;
}

QualityCode QualityCode::parse(std::string_view code, std::string_view what) {
  if (auto parsed = try_parse(code)) return *parsed;
  throw InputError(fmt::format("{} = '{}': must be one of the LCDB quality codes {}", what, code,
                               fmt::join(quality_codes, " ")));
}

std::string QualityCode::text() const { return std::string(quality_codes[rank_]); }

CatalogSelection read_lcdb_catalog(const std::filesystem::path& path, const CatalogFilter& filter) {
  std::istringstream in(read_input_file(path, "--catalog", std::size_t{1} << 30));
  CsvReader reader(in, path.string());
  reader.read_header();

  auto required = [&](std::string_view name) {
    if (auto index = reader.column(name)) return *index;
    throw InputError(fmt::format("{}: the header has no '{}' column", path.string(), name));
  };
  const std::size_t diameter_col = required("diam_km");
  const std::size_t period_col = required("period_h");
  const auto optional_col = [&](std::string_view name) { return reader.column(name); };
  const auto number_col = optional_col("number");
  const auto name_col = optional_col("name");
  const auto desig_col = optional_col("desig");
  const auto family_col = optional_col("family");
  const auto flag_col = optional_col("period_flag");
  const auto quality_col = optional_col("U");
  const auto survey_col = optional_col("survey");
  const auto diam_source_col = optional_col("diam_source");

  CatalogSelection selection;
  while (auto row = reader.next()) {
    ++selection.rows;
    const auto& fields = *row;
    auto field = [&](const std::optional<std::size_t>& col) {
      return col ? fields[*col] : std::string();
    };
    auto positive_number = [&](std::size_t col, std::string_view name) -> std::optional<double> {
      const std::string& text = fields[col];
      if (text.empty()) return std::nullopt;
      const auto value = parse_number(text);
      if (!value || !(*value > 0.0)) {
        throw InputError(fmt::format("{}:{}: malformed row: {} = '{}' must be a positive number",
                                     path.string(), reader.line_number(), name, text));
      }
      return value;
    };

    const auto period = positive_number(period_col, "period_h");
    const auto diameter = positive_number(diameter_col, "diam_km");
    if (!period) {
      ++selection.skipped_no_period;
      continue;
    }
    if (!diameter) {
      ++selection.skipped_no_diameter;
      continue;
    }
    const std::string flag = field(flag_col);
    if (!filter.include_period_limits && !(flag.empty() || flag == "S")) {
      ++selection.skipped_period_limit;
      continue;
    }
    const std::string quality = field(quality_col);
    const auto code = QualityCode::try_parse(quality);
    if (!code || *code < filter.min_quality) {
      ++selection.skipped_quality;
      continue;
    }
    const std::string survey = field(survey_col);
    if (!filter.include_wide_field_surveys && is_wide_field_survey(survey)) {
      ++selection.skipped_survey;
      continue;
    }
    selection.entries.push_back({reader.line_number(), field(number_col), field(name_col),
                                 field(desig_col), field(family_col), *diameter,
                                 field(diam_source_col), *period, flag, quality, survey});
  }
  return selection;
}

}  // namespace regolith::io
