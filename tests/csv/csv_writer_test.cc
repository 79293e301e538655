#include "harness/csv/csv_writer.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace shadecheck::csv {
namespace {

TEST(CsvField, PlainTextIsLeftAlone) {
  EXPECT_EQ(Field("point_vertex"), "point_vertex");
  EXPECT_EQ(Field("shaders/fixed"), "shaders/fixed");
  EXPECT_EQ(Field("a b"), "a b");
  EXPECT_EQ(Field(""), "");
}

TEST(CsvField, CommaIsQuoted) { EXPECT_EQ(Field("float, every pixel"), "\"float, every pixel\""); }

TEST(CsvField, QuoteIsDoubledInsideQuotes) {
  EXPECT_EQ(Field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(Field("\""), "\"\"\"\"");
}

TEST(CsvField, LineBreaksAreQuoted) {
  EXPECT_EQ(Field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(Field("two\r\nlines"), "\"two\r\nlines\"");
  EXPECT_EQ(Field("cr\r"), "\"cr\r\"");
}

TEST(CsvField, LeadingAndTrailingBlanksAreQuoted) {
  EXPECT_EQ(Field(" lead"), "\" lead\"");
  EXPECT_EQ(Field("trail "), "\"trail \"");
  EXPECT_EQ(Field("\ttab"), "\"\ttab\"");
  EXPECT_EQ(Field(" "), "\" \"");
}

TEST(CsvRecord, JoinsFieldsWithCommasAndEndsWithCrlf) {
  const std::vector<std::string> fields = {"a, \"b\"", "2.5", "", " c"};
  EXPECT_EQ(Record(fields), "\"a, \"\"b\"\"\",2.5,,\" c\"\r\n");
}

TEST(CsvRecord, NoFieldsIsAnEmptyRecord) { EXPECT_EQ(Record({}), "\r\n"); }

}  // namespace
}  // namespace shadecheck::csv
