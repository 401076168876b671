#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/input_error.hpp"
#include "io/lcdb_catalog.hpp"

namespace regolith::io {
namespace {

class LcdbCatalogTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("regolith_lcdb_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv");
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

constexpr const char* header = "number,name,desig,diam_km,period_h,period_flag,U,survey\n";

TEST_F(LcdbCatalogTest, AppliesQualityLimitAndSurveyFilters) {
  const auto path = write(std::string(header) +
                          "1,Good,,1.0,2.5,,3,\n"
                          "2,Weak,,1.0,2.5,,1+,\n"
                          "3,Bound,,1.0,2.5,>,3,\n"
                          "4,NoDiam,,,2.5,,3,\n"
                          "5,Survey,,1.0,2.5,,2,DWF\n"
                          "6,Sidereal,,1.0,2.5,S,2-,\n"
                          "7,NoU,,1.0,2.5,,,\n");
  const auto all = read_lcdb_catalog(path, CatalogFilter{});
  EXPECT_EQ(all.rows, 7u);
  ASSERT_EQ(all.entries.size(), 3u);
  EXPECT_EQ(all.entries[0].name, "Good");
  EXPECT_EQ(all.entries[1].name, "Survey");
  EXPECT_EQ(all.entries[2].name, "Sidereal");
  EXPECT_EQ(all.skipped_quality, 2u);
  EXPECT_EQ(all.skipped_period_limit, 1u);
  EXPECT_EQ(all.skipped_no_diameter, 1u);

  CatalogFilter strict;
  strict.min_quality = QualityCode::parse("3", "min");
  strict.include_wide_field_surveys = false;
  const auto best = read_lcdb_catalog(path, strict);
  ASSERT_EQ(best.entries.size(), 1u);
  EXPECT_EQ(best.entries[0].name, "Good");

  CatalogFilter loose;
  loose.min_quality = QualityCode::parse("1-", "min");
  loose.include_period_limits = true;
  EXPECT_EQ(read_lcdb_catalog(path, loose).entries.size(), 5u);
}

TEST_F(LcdbCatalogTest, MalformedRowsNameFileAndLine) {
  const auto path = write(std::string(header) + "1,A,,1.0,2.5,,3,\n2,B,,1.0,-2,,3,\n");
  try {
    read_lcdb_catalog(path, CatalogFilter{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string() + ":3"), std::string::npos) << message;
    EXPECT_NE(message.find("period_h = '-2'"), std::string::npos) << message;
  }
  const auto text_path = write(std::string(header) + "1,A,,one,2.5,,3,\n");
  EXPECT_THROW(read_lcdb_catalog(text_path, CatalogFilter{}), InputError);
}

TEST_F(LcdbCatalogTest, MissingRequiredColumnIsNamed) {
  const auto path = write("number,name,period_h\n1,A,2.5\n");
  try {
    read_lcdb_catalog(path, CatalogFilter{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("diam_km"), std::string::npos) << e.what();
  }
}

TEST(QualityCode, OrdersTheLcdbCodes) {
  EXPECT_LT(QualityCode::parse("2-", "u"), QualityCode::parse("2", "u"));
  EXPECT_LT(QualityCode::parse("1+", "u"), QualityCode::parse("2-", "u"));
  EXPECT_LT(QualityCode::parse("3-", "u"), QualityCode::parse("3", "u"));
  EXPECT_EQ(QualityCode::parse("2+", "u").text(), "2+");
  EXPECT_THROW(QualityCode::parse("4", "--min-quality"), InputError);
}

TEST(ShippedCatalog, LoadsWithTheDocumentedRowCounts) {
  // data/lcdb/SOURCES.md: 33,475 rows with a period; 29,925 of them have U of 2- or better.
  CatalogFilter filter;
  filter.min_quality = QualityCode::parse("1-", "u");
  filter.include_period_limits = true;
  const auto all =
      read_lcdb_catalog(std::string(REGOLITH_DATA_DIR) + "/lcdb/lcdb_spin_diameter.csv", filter);
  EXPECT_EQ(all.rows, 33475u);
  EXPECT_EQ(all.skipped_no_diameter, 33475u - 33453u);
  const auto useful = read_lcdb_catalog(
      std::string(REGOLITH_DATA_DIR) + "/lcdb/lcdb_spin_diameter.csv", CatalogFilter{});
  EXPECT_LE(useful.entries.size(), 29925u);
  EXPECT_GT(useful.entries.size(), 25000u);
}

}  // namespace
}  // namespace regolith::io
