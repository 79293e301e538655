#include "harness/report/journal.h"

#include <sys/stat.h>

#include <fstream>

#include <gtest/gtest.h>

#include "harness/report/report_writer.h"
#include "tests/support/sample_report.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

using testing::SampleReport;

TEST(JournalTest, AppendedCasesReadBack) {
  const TempFolder scratch;
  const Report report = SampleReport();
  {
    auto journal = JournalWriter::Create(scratch.root(), {report.environment, {}});
    ASSERT_TRUE(journal) << journal.error().message;
    for (const ReportCase& reported : report.cases) ASSERT_TRUE(journal->Append(reported));
  }
  const auto read = ReadJournal(scratch.root());
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->cases.size(), report.cases.size());
  EXPECT_EQ(read->environment.gl_version, report.environment.gl_version);
  for (std::size_t i = 0; i < report.cases.size(); ++i) {
    EXPECT_EQ(CaseJson(read->cases[i]), CaseJson(report.cases[i]));
  }
}

TEST(JournalTest, TornLastLineIsDropped) {
  const TempFolder scratch;
  const Report report = SampleReport();
  ASSERT_TRUE(JournalWriter::Create(scratch.root(), {report.environment, {report.cases[0]}}));
  std::ofstream(scratch.root() / kJournalFile, std::ios::app) << R"({"id": "half)";
  const auto read = ReadJournal(scratch.root());
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->cases.size(), 1u);
}

TEST(JournalTest, CreateKeepsGivenCasesAndDropsTheRest) {
  const TempFolder scratch;
  const Report report = SampleReport();
  ASSERT_TRUE(JournalWriter::Create(scratch.root(), {report.environment, report.cases}));
  ASSERT_TRUE(JournalWriter::Create(scratch.root(), {report.environment, {report.cases[1]}}));
  const auto read = ReadJournal(scratch.root());
  ASSERT_TRUE(read);
  ASSERT_EQ(read->cases.size(), 1u);
  EXPECT_EQ(read->cases[0].result.id, "directional/backlit");
}

TEST(JournalTest, BadMiddleLineNamesItsLine) {
  const TempFolder scratch;
  const Report report = SampleReport();
  ASSERT_TRUE(JournalWriter::Create(scratch.root(), {report.environment, {}}));
  std::ofstream(scratch.root() / kJournalFile, std::ios::app) << "{\"id\": 3}\n";
  const auto read = ReadJournal(scratch.root());
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message,
            (scratch.root() / kJournalFile).string() + ":2: 'id' is not a string");
}

TEST(JournalTest, ANumberBeyondADoubleNamesItsLineAndColumn) {
  const TempFolder scratch;
  const Report report = SampleReport();
  ASSERT_TRUE(JournalWriter::Create(scratch.root(), {report.environment, {}}));
  std::ofstream(scratch.root() / kJournalFile, std::ios::app)
      << "{\"id\": \"a\", \"points\": 1e999}\n";
  const auto read = ReadJournal(scratch.root());
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message, (scratch.root() / kJournalFile).string() +
                                      ":2:23: the number 1e999 is beyond the range of a double");
}

TEST(JournalTest, AFifoJournalIsRefusedWithoutBlocking) {
  const TempFolder scratch;
  const auto fifo = scratch.root() / kJournalFile;
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto read = ReadJournal(scratch.root());
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message,
            fifo.string() + ": the journal is a FIFO (named pipe), not a regular file");
}

TEST(JournalTest, MissingJournalSaysSo) {
  const TempFolder scratch;
  const auto read = ReadJournal(scratch.root());
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message, (scratch.root() / kJournalFile).string() +
                                      ": no journal to resume from (run without --resume first)");
}

TEST(JournalTest, StaleTemporariesAreRemoved) {
  const TempFolder scratch;
  const auto stale = scratch.Write("images/a.png.tmp", "x");
  const auto kept = scratch.Write("images/a.png", "x");
  RemoveStaleTemporaries(scratch.root() / "images");
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(kept));
}

const Environment kHere{
    "osmesa",         "spirv",  "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Mesa 22.3.6)",
    "glslang 12.0.0", "v2022.4"};

TEST(JournalTest, SameEnvironmentHasNoDifference) {
  EXPECT_EQ(EnvironmentDifference(kHere, kHere), std::nullopt);
}

TEST(JournalTest, EnvironmentDifferenceNamesEachDifferingPart) {
  Environment journal = kHere;
  journal.renderer = "softpipe";
  journal.glslang_version = "glslang 11.0.0";
  EXPECT_EQ(EnvironmentDifference(journal, kHere),
            "renderer 'softpipe' in the journal, 'llvmpipe (LLVM 15.0.6, 256 bits)' here; "
            "glslang 'glslang 11.0.0' in the journal, 'glslang 12.0.0' here");
}

TEST(JournalTest, EmptyEnvironmentIsADifference) {
  EXPECT_EQ(EnvironmentDifference(Environment{}, kHere),
            "the journal records no renderer or compiler");
}

}  // namespace
}  // namespace shadecheck
