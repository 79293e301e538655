#include "harness/cli/grade_platform.h"

#include <chrono>
#include <iostream>
#include <streambuf>
#include <string_view>

#include "harness/cli/cli_common.h"
#include "harness/grade/platform_results.h"

namespace shadecheck {
namespace {

// The most of stderr kept for a platform's failure file: the error lines that stopped the grade
// are its last few; a failure file is read by a person.
constexpr std::size_t kCapturedErrorBytes = 16 * 1024;

/// Copies what is written to a stream to where it went before and keeps the last
/// kCapturedErrorBytes of it, for as long as it lives.
class StreamCopy : public std::streambuf {
 public:
  explicit StreamCopy(std::ostream& stream) : stream_(stream), original_(stream.rdbuf(this)) {}
  ~StreamCopy() override { stream_.rdbuf(original_); }
  StreamCopy(const StreamCopy&) = delete;
  StreamCopy& operator=(const StreamCopy&) = delete;
  const std::string& text() const { return text_; }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = static_cast<char>(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    text_.append(s, static_cast<std::size_t>(n));
    if (text_.size() > kCapturedErrorBytes) text_.erase(0, text_.size() - kCapturedErrorBytes);
    return original_->sputn(s, n);
  }
  int sync() override { return original_->pubsync(); }

 private:
  std::ostream& stream_;
  std::streambuf* original_;
  std::string text_;
};

}  // namespace

int GradeForPlatform(const GradeArgs& args, const std::function<int(Graded&)>& grade) {
  const Platform platform = *ParsePlatform(args.platform);
  const auto start = std::chrono::steady_clock::now();
  Graded graded;
  int code = kExitBadInput;
  std::string errors;
  {
    const StreamCopy copy(std::cerr);
    if (args.submissions.size() == 1) {
      code = grade(graded);
    } else {
      code = PrintError(Error{"error: --platform grades one submission, not " +
                              std::to_string(args.submissions.size()) +
                              " (a platform runs one job per submission)"});
    }
    errors = copy.text();
  }
  std::string json;
  if (graded.report) {
    PlatformOptions options;
    options.views = graded.views;
    options.execution_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    options.report_dir = graded.report_dir;
    options.groups = graded.groups;
    json = PlatformResultsJson(platform, *graded.report, options);
  } else {
    json = PlatformFailureJson(platform, "The grader stopped before grading (exit " +
                                             std::to_string(code) + "):\n" + errors);
  }
  if (auto written = WritePlatformFile(args.platform_file, json); !written) {
    return PrintError(Labelled(written.error()));
  }
  std::cout << PlatformName(platform) << " results: " << args.platform_file << "\n";
  return code;
}

}  // namespace shadecheck
