#include "harness/cases/toml_fields.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using ::testing::ElementsAre;

toml::table Parse(std::string_view text) { return toml::parse(text, std::string_view("t.toml")); }

// A key of `parts` parts, each `part`, joined by `dot`.
std::string DottedKey(int parts, std::string_view part, std::string_view dot = ".") {
  std::string key(part);
  for (int i = 1; i < parts; ++i) key.append(dot).append(part);
  return key;
}

// toml++ recurses once per dotted part and overflows its stack on tens of thousands (exit 139, no
// message): such keys are refused before it parses, with the place of the first part too many.
TEST(ParseTomlFile, RefusesAKeyOfTensOfThousandsOfDottedPartsBeforeParsing) {
  const TempFolder scratch;
  const struct {
    std::string text;
    int line;
    int column;  // of the 65th part
  } files[] = {
      {"name = \"x\"\n" + DottedKey(40000, "a") + " = 1\n", 2, 1 + 64 * 2},
      {"[" + DottedKey(40000, "a") + "]\n", 1, 2 + 64 * 2},
      {"x = { " + DottedKey(40000, "\"q\"", " . ") + " = 1 }\n", 1, 7 + 64 * 6},
  };
  for (const auto& file : files) {
    const std::filesystem::path path = scratch.Write("deep.toml", file.text);
    const auto parsed = ParseTomlFile(path);
    ASSERT_FALSE(parsed);
    EXPECT_EQ(parsed.error().message,
              path.string() + ":" + std::to_string(file.line) + ":" + std::to_string(file.column) +
                  ": a dotted key of more than 64 parts (refused before parsing: no file needs "
                  "so many)");
  }
}

// The limit counts keys, not dots: strings, comments and values with many dots parse as before.
TEST(ParseTomlFile, AFifoIsRefusedWithoutBlocking) {
  const TempFolder scratch;
  const std::filesystem::path fifo = scratch.root() / "case.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto parsed = ParseTomlFile(fifo);  // opened to read, it would wait for a writer forever
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().message,
            fifo.string() + ": the TOML file is a FIFO (named pipe), not a regular file");
}

// The one entry of `folder`.
std::filesystem::directory_entry OnlyEntry(const std::filesystem::path& folder) {
  return *std::filesystem::directory_iterator(folder);
}

TEST(IsTomlFile, IsARegularFileEndingInToml) {
  const TempFolder scratch;
  scratch.Write("case.toml", "");
  const auto toml = IsTomlFile(OnlyEntry(scratch.root()));
  ASSERT_TRUE(toml) << toml.error().message;
  EXPECT_TRUE(*toml);
}

TEST(IsTomlFile, LeavesOutOtherNamesAndFolders) {
  const TempFolder names;
  names.Write("notes.txt", "");
  const auto text = IsTomlFile(OnlyEntry(names.root()));
  ASSERT_TRUE(text) << text.error().message;
  EXPECT_FALSE(*text);
  const TempFolder folders;
  std::filesystem::create_directory(folders.root() / "old.toml");
  const auto folder = IsTomlFile(OnlyEntry(folders.root()));
  ASSERT_TRUE(folder) << folder.error().message;
  EXPECT_FALSE(*folder);
}

TEST(IsTomlFile, AFifoNamedTomlIsAnErrorNamingItsKind) {
  const TempFolder scratch;
  const std::filesystem::path fifo = scratch.root() / "case.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto toml = IsTomlFile(OnlyEntry(scratch.root()));
  ASSERT_FALSE(toml);
  EXPECT_EQ(toml.error().message,
            fifo.string() + ": the TOML file is a FIFO (named pipe), not a regular file");
}

TEST(IsTomlFile, ALinkToNothingIsAnError) {
  const TempFolder scratch;
  const std::filesystem::path link = scratch.root() / "case.toml";
  std::filesystem::create_symlink(scratch.root() / "gone.toml", link);
  const auto toml = IsTomlFile(OnlyEntry(scratch.root()));
  ASSERT_FALSE(toml);
  EXPECT_EQ(toml.error().message, link.string() + ": a symbolic link to nothing");
}

TEST(ParseTomlFile, AFileOverTheLimitIsRefusedUnread) {
  const TempFolder scratch;
  const std::filesystem::path file = scratch.Write("case.toml", "");
  ASSERT_EQ(::truncate(file.c_str(), static_cast<off_t>(kMaxTomlFileBytes) + 1), 0);  // sparse
  const auto parsed = ParseTomlFile(file);
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().message,
            file.string() + ": the TOML file is 1048577 bytes, over the limit of 1048576");
}

TEST(ParseTomlFile, DotsInStringsCommentsAndValuesAreNoKeyParts) {
  const TempFolder scratch;
  const std::string dots = DottedKey(1000, "a");
  const std::filesystem::path path = scratch.Write(
      "dots.toml", "# " + dots + "\n" + DottedKey(64, "k") + " = 1.5\ns = \"" + dots + "\"\nl = '" +
                       dots + "'\nm = \"\"\"\n" + dots + "\n\"\"\"\nn = '''" + dots +
                       "'''\nv = [1.5, 2.5, \"" + dots + "\"]\n");
  const auto parsed = ParseTomlFile(path);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ((*parsed)["s"].value_or(std::string()), dots);
  EXPECT_EQ((*parsed)["m"].value_or(std::string()), dots + "\n");
}

TEST(FormatNumber, ShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(-80.0), "-80");
  EXPECT_EQ(FormatNumber(1.0 / 3.0), "0.3333333333333333");
}

TEST(FormatNumber, NegativeZeroPrintsAsZero) {
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(-0.0, 6), "0");
}

TEST(FormatNumber, LimitsSignificantDigits) {
  EXPECT_EQ(FormatNumber(-62.22222222222222, 6), "-62.2222");
  EXPECT_EQ(FormatNumber(0.5, 6), "0.5");
}

TEST(FormatNumber, PrintsIntegralValuesWithoutExponent) {
  EXPECT_EQ(FormatNumber(1234567.0, 6), "1234567");
  EXPECT_EQ(FormatNumber(512.0, 6), "512");
}

TEST(QuoteOptions, JoinsWithCommasAndOr) {
  constexpr std::string_view kThree[] = {"a", "b", "c"};
  constexpr std::string_view kTwo[] = {"a", "b"};
  EXPECT_EQ(QuoteOptions(kThree), "\"a\", \"b\" or \"c\"");
  EXPECT_EQ(QuoteOptions(kTwo), "\"a\" or \"b\"");
}

TEST(Describe, NamesTheKindWithItsArticle) {
  const toml::table t = Parse("i = 1\nf = 1.5\ns = 'x'\na = []\n");
  EXPECT_EQ(Describe(*t.get("i")), "an integer");
  EXPECT_EQ(Describe(*t.get("f")), "a float");
  EXPECT_EQ(Describe(*t.get("s")), "a string");
  EXPECT_EQ(Describe(*t.get("a")), "an array");
}

TEST(KeysInFileOrder, FollowsTheFileNotTheAlphabet) {
  const toml::table t = Parse("zeta = 1\nalpha = 2\nmid = 3\n");
  std::vector<std::string> keys;
  for (const toml::key* key : KeysInFileOrder(t)) keys.emplace_back(key->str());
  EXPECT_THAT(keys, ElementsAre("zeta", "alpha", "mid"));
}

TEST(CheckKeys, NamesTheFirstUnknownKeyInFileOrder) {
  const toml::table t = Parse("width = 1\nzz = 2\naa = 3\n");
  constexpr std::string_view kAllowed[] = {"width"};
  auto ok = CheckKeys("t.toml", t, kAllowed, "[image]");
  ASSERT_FALSE(ok);
  EXPECT_EQ(ok.error().message, "t.toml:2:1: unknown key 'zz' in [image]");
}

TEST(CheckKeys, AcceptsKnownKeys) {
  const toml::table t = Parse("width = 1\n");
  constexpr std::string_view kAllowed[] = {"width", "height"};
  EXPECT_TRUE(CheckKeys("t.toml", t, kAllowed, ""));
}

TEST(RequiredString, GivesTheStringAndWhereItIsWritten) {
  const toml::table t = Parse("k = 'v'\n");
  const auto s = RequiredString("t.toml", t, "k", RequiredStringWording::kBinding);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->first, "v");
  EXPECT_EQ(s->second.line, 1);
  EXPECT_EQ(s->second.column, 5);
}

TEST(RequiredString, BindingWordingNamesTheKeyBare) {
  const toml::table t = Parse("n = 1\ne = ''\n");
  constexpr RequiredStringWording kWording = RequiredStringWording::kBinding;
  EXPECT_EQ(RequiredString("t.toml", t, "k", kWording).error().message,
            "t.toml:1:1: missing key 'k'");
  EXPECT_EQ(RequiredString("t.toml", t, "n", kWording).error().message,
            "t.toml:1:5: n must be a string, not an integer");
  EXPECT_EQ(RequiredString("t.toml", t, "e", kWording).error().message,
            "t.toml:2:5: e must not be empty");
}

TEST(RequiredString, ExpectationsWordingQuotesTheKeyAndNamesTheTable) {
  const toml::table t = Parse("[[fail]]\nn = 1\ne = ''\n");
  const toml::table& entry = *(*t.get("fail")->as_array())[0].as_table();
  constexpr RequiredStringWording kWording = RequiredStringWording::kExpectations;
  EXPECT_EQ(RequiredString("t.toml", entry, "k", kWording, "[[fail]]").error().message,
            "t.toml:1:1: [[fail]] has no 'k'");
  EXPECT_EQ(RequiredString("t.toml", entry, "n", kWording, "[[fail]]").error().message,
            "t.toml:2:5: 'n' must be a string, not an integer");
  EXPECT_EQ(RequiredString("t.toml", entry, "e", kWording, "[[fail]]").error().message,
            "t.toml:3:5: 'e' is empty");
}

}  // namespace
}  // namespace shadecheck
