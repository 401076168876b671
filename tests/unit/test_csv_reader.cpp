#include <gtest/gtest.h>

#include <sstream>

#include "core/input_error.hpp"
#include "io/csv_reader.hpp"

namespace regolith::io {
namespace {

TEST(CsvReader, ParsesWholeFiniteNumbersOnly) {
  EXPECT_EQ(parse_finite_number("1e-3"), 1e-3);
  EXPECT_EQ(parse_finite_number("-2.5"), -2.5);
  // 17 significant digits read back exactly
  EXPECT_EQ(parse_finite_number("0.011619496528362723"), 0.011619496528362723);
  for (const char* bad : {"", "abc", "1.5m", "1,5", "nan", "inf", "1e999"})
    EXPECT_FALSE(parse_finite_number(bad).has_value()) << "'" << bad << "'";
}

TEST(CsvReader, ReadsQuotedFieldsAndSkipsComments) {
  std::istringstream in("# comment\nname,value\n\"Smith, J.\",\"say \"\"hi\"\"\"\nplain,2\r\n");
  CsvReader reader(in, "test.csv");
  const auto& header = reader.read_header();
  ASSERT_EQ(header.size(), 2u);
  EXPECT_EQ(reader.column("value"), 1u);
  EXPECT_FALSE(reader.column("missing").has_value());
  auto row = reader.next();
  ASSERT_TRUE(row);
  EXPECT_EQ((*row)[0], "Smith, J.");
  EXPECT_EQ((*row)[1], "say \"hi\"");
  row = reader.next();
  ASSERT_TRUE(row);
  EXPECT_EQ((*row)[1], "2");  // the CR of a CRLF file is not part of the field
  EXPECT_FALSE(reader.next());
}

TEST(CsvReader, NamesTheLineOfAMalformedRow) {
  std::istringstream in("a,b\n1,2\n3\n");
  CsvReader reader(in, "cat.csv");
  reader.read_header();
  reader.next();
  try {
    reader.next();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cat.csv:3"), std::string::npos) << e.what();
  }
}

TEST(CsvReader, RejectsAnUnterminatedQuote) {
  std::istringstream in("a,b\n\"1,2\n");
  CsvReader reader(in, "x.csv");
  reader.read_header();
  EXPECT_THROW(reader.next(), InputError);
}

TEST(CsvReader, RejectsAnEmptyFile) {
  std::istringstream in("# only a comment\n");
  CsvReader reader(in, "x.csv");
  EXPECT_THROW(reader.read_header(), InputError);
}

}  // namespace
}  // namespace regolith::io
