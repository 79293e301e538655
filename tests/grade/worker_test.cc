// The worker's side of grade: a hello, then one result per case in order, each judged on the
// submission's files; its messages read back by worker_protocol's reader.
#include "harness/grade/worker.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness/grade/worker_protocol.h"
#include "tests/support/project_suite.h"
#include "tests/support/temp_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const fs::path kShaders = fs::path(SHADECHECK_SOURCE_DIR) / "shaders";

// The project's cases of `shader`, on the shader sources of `sources`.
Suite CasesOf(std::string_view shader, const fs::path& sources) {
  Suite suite = testing::ProjectSuite(sources);
  std::erase_if(suite.cases, [&](const CaseSpec& spec) { return spec.shader != shader; });
  return suite;
}

// What ServeWorker writes for `suite`, as messages; fails the test if the worker fails.
std::vector<nlohmann::json> Serve(const Suite& suite, const WorkerOptions& options,
                                  const TempFolder& scratch) {
  const fs::path stream = scratch.root() / "messages";
  const int fd = ::open(stream.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  EXPECT_GE(fd, 0);
  const auto served = ServeWorker(suite, options, fd);
  ::close(fd);
  EXPECT_TRUE(served) << served.error().message;
  std::ifstream in(stream, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  MessageReader reader;
  reader.Append(bytes.data(), bytes.size());
  std::vector<nlohmann::json> messages;
  while (true) {
    auto next = reader.Next();
    EXPECT_TRUE(next) << next.error().message;
    if (!next || !*next) break;
    messages.push_back(**next);
  }
  return messages;
}

WorkerOptions Quick() {
  WorkerOptions options;
  options.feedback = false;
  return options;
}

TEST(ServeWorker, SaysHelloThenGivesOneResultPerCaseInOrder) {
  const TempFolder scratch;
  const Suite suite = CasesOf("ambient", kShaders);
  ASSERT_GE(suite.cases.size(), 2U);
  const std::vector<nlohmann::json> messages = Serve(suite, Quick(), scratch);
  ASSERT_EQ(messages.size(), suite.cases.size() + 1);
  const auto hello = ParseHello(messages[0]);
  ASSERT_TRUE(hello) << hello.error().message;
  EXPECT_FALSE(hello->renderer.empty());
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    const auto result = ParseResult(messages[i + 1]);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_EQ(result->id, suite.cases[i].id);
    EXPECT_EQ(result->status, CaseStatus::kPass) << result->id << ": " << result->message;
  }
}

TEST(ServeWorker, ASubmissionThatDoesNotCompileIsAnErrorInItsOwnFile) {
  const TempFolder scratch;
  const TempFolder submission;
  fs::copy_file(kShaders / "ambient.vert", submission.root() / "ambient.vert");
  const fs::path frag = submission.Write("ambient.frag", "#version 330 core\nvoid main() { x }\n");
  const Suite suite = CasesOf("ambient", submission.root());
  ASSERT_FALSE(suite.cases.empty());
  const std::vector<nlohmann::json> messages = Serve(suite, Quick(), scratch);
  ASSERT_EQ(messages.size(), suite.cases.size() + 1);
  for (std::size_t i = 1; i < messages.size(); ++i) {
    const auto result = ParseResult(messages[i]);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_EQ(result->status, CaseStatus::kError) << result->id;
    EXPECT_TRUE(result->message.starts_with(frag.string() + ":2:")) << result->message;
  }
}

}  // namespace
}  // namespace shadecheck
