#include <gtest/gtest.h>

#include <limits>

#include "core/input_error.hpp"
#include "io/record_format.hpp"

namespace regolith::io {
namespace {

TEST(RecordFormat, CsvHasHeaderAndOneLinePerRow) {
  Record rows = Record::array();
  rows.push_back({{"latitude_deg", 0.0}, {"spin", 1.5}, {"mode", "fission"}});
  rows.push_back({{"latitude_deg", 90.0},
                  {"spin", std::numeric_limits<double>::infinity()},
                  {"mode", "none"}});
  EXPECT_EQ(render(rows, OutputFormat::csv),
            "latitude_deg,spin,mode\n0,1.5,fission\n90,inf,none\n");
}

TEST(RecordFormat, JsonWritesNonFiniteAsNull) {
  Record r{{"spin", std::numeric_limits<double>::infinity()}, {"bound", true}};
  const auto parsed = nlohmann::json::parse(render(r, OutputFormat::json));
  EXPECT_TRUE(parsed["spin"].is_null());
  EXPECT_TRUE(parsed["bound"].get<bool>());
}

TEST(RecordFormat, CsvQuotesFieldsWithCommas) {
  Record r{{"band", {0.0, 45.0}}, {"name", "Smith, J."}};
  EXPECT_EQ(render(r, OutputFormat::csv), "band,name\n\"[0, 45]\",\"Smith, J.\"\n");
}

TEST(RecordFormat, TableAlignsKeyValueLines) {
  Record r{{"bond", 1.0}, {"latitude_deg", nullptr}};
  EXPECT_EQ(render(r, OutputFormat::table), "bond          1\nlatitude_deg  -\n");
}

TEST(RecordFormat, ParsesOnlyKnownFormats) {
  EXPECT_EQ(parse_output_format("json"), OutputFormat::json);
  EXPECT_THROW(parse_output_format("xml"), InputError);
}

}  // namespace
}  // namespace regolith::io
