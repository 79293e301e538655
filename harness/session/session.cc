#include "harness/session/session.h"

#include <fnmatch.h>

#include <algorithm>
#include <thread>
#include <utility>

#include "harness/compile/compiler.h"
#include "harness/report/report_writer.h"
#include "harness/runner/definedness.h"
#include "harness/runner/uniforms.h"

namespace shadecheck {

namespace {

bool AnyMatches(const std::vector<std::string>& globs, const std::string& id) {
  return std::any_of(globs.begin(), globs.end(), [&id](const std::string& glob) {
    return !glob.empty() && ::fnmatch(glob.c_str(), id.c_str(), 0) == 0;
  });
}

bool AllEmpty(const std::vector<std::string>& globs) {
  return std::all_of(globs.begin(), globs.end(), [](const std::string& g) { return g.empty(); });
}

// `--filter 'a' or --filter 'b'`.
std::string Flags(std::string_view flag, const std::vector<std::string>& globs) {
  std::string out;
  for (const std::string& glob : globs) {
    if (glob.empty()) continue;
    out += (out.empty() ? "" : " or ") + std::string(flag) + " '" + glob + "'";
  }
  return out;
}

}  // namespace

bool CaseSelection::empty() const { return AllEmpty(filters) && AllEmpty(excludes); }

Result<std::vector<CaseSpec>> SelectCases(std::vector<CaseSpec> cases,
                                          const CaseSelection& selection) {
  if (cases.empty()) return Fail("error: the case folder has no cases");
  const std::string filters = Flags("--filter", selection.filters);
  if (!filters.empty()) {
    std::erase_if(cases,
                  [&](const CaseSpec& spec) { return !AnyMatches(selection.filters, spec.id); });
    if (cases.empty()) return Fail("error: no case matches " + filters);
  }
  std::erase_if(cases,
                [&](const CaseSpec& spec) { return AnyMatches(selection.excludes, spec.id); });
  if (cases.empty()) {
    return Fail("error: " + Flags("--exclude", selection.excludes) + " leaves no case" +
                (filters.empty() ? "" : " of " + filters));
  }
  return cases;
}

Result<void> CheckCasesDefinedAtLoad(const Suite& suite, const std::vector<CaseSpec>& cases) {
  const Compiler compiler;
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const OwnPrograms programs = CompileOwnPrograms(suite, compiler, cases);
  for (const auto& [shader, program] : programs) {
    if (!program) continue;  // running its cases reports that
    SHADECHECK_RETURN_IF_ERROR(
        CheckBoundUniformsDeclared(suite.bindings.at(shader), OwnShader::Of(*program)));
  }
  return CheckCasesDefined(suite, programs, cases, threads);
}

StatusCounts CountFinished(const Finished& finished) {
  StatusCounts counts;
  for (const std::optional<ReportCase>& reported : finished) {
    if (reported) counts.Add(reported->result.status);
  }
  return counts;
}

std::optional<std::size_t> SessionPlan::Find(const CaseKey& key) const {
  const auto found = index_of_.find(key);
  if (found == index_of_.end()) return std::nullopt;
  return found->second;
}

std::optional<ShardInfo> SessionPlan::shard_info() const {
  if (!shard) return std::nullopt;
  return ShardInfo{shard->index, shard->total, static_cast<int>(items.size())};
}

SessionPlan PlanSession(std::vector<CaseKey> items, std::optional<Shard> shard) {
  SessionPlan plan;
  std::vector<std::string> stem_names;
  for (const CaseKey& item : items)
    stem_names.push_back(CaseStemName(item.submission, item.case_id));
  plan.stems = UniqueStems(stem_names);
  plan.items = std::move(items);
  plan.shard = shard;
  if (shard) {
    plan.selected = ShardIndices(plan.items, *shard);
  } else {
    for (std::size_t i = 0; i < plan.items.size(); ++i) plan.selected.push_back(i);
  }
  for (std::size_t i : plan.selected) plan.index_of_.emplace(plan.items[i], i);
  return plan;
}

Result<Resumed> ResumeSession(const std::filesystem::path& report_dir, const SessionPlan& plan,
                              std::string_view same_options) {
  auto journal = ReadJournal(report_dir);
  if (!journal) return std::unexpected(journal.error());
  Resumed resumed;
  resumed.environment = journal->environment;
  resumed.finished.resize(plan.items.size());
  for (ReportCase& reported : journal->cases) {
    const std::optional<std::size_t> at = plan.Find(KeyOf(reported.result));
    if (!at) {
      return Fail((report_dir / kJournalFile).string() + ": case '" +
                  StemName(reported.result.submission, reported.result.id) +
                  "' is not part of this run; resume with the same " + std::string(same_options));
    }
    if (!resumed.finished[*at]) ++resumed.count;
    resumed.finished[*at] = std::move(reported);
  }
  return resumed;
}

Result<void> CheckResumedEnvironment(const Resumed& resumed, const Environment& environment,
                                     const std::filesystem::path& report_dir,
                                     std::string_view command) {
  if (const auto differs = EnvironmentDifference(resumed.environment, environment)) {
    return Fail((report_dir / kJournalFile).string() + ": " + *differs + "; " +
                std::string(command) + " again without --resume");
  }
  return {};
}

Result<JournalWriter> OpenSessionJournal(const std::filesystem::path& report_dir,
                                         const Environment& environment, const SessionPlan& plan,
                                         const Finished& finished) {
  RemoveStaleTemporaries(report_dir);
  RemoveStaleTemporaries(report_dir / kImagesFolder);
  JournalContents kept{environment, {}};
  for (std::size_t i : plan.selected) {
    if (finished[i]) kept.cases.push_back(*finished[i]);
  }
  return JournalWriter::Create(report_dir, kept);
}

Report AssembleReport(const SessionPlan& plan, Finished& finished, const Environment& environment) {
  Report report;
  report.environment = environment;
  report.shard = plan.shard_info();
  for (std::size_t i : plan.selected) {
    if (finished[i]) report.cases.push_back(std::move(*finished[i]));
  }
  return report;
}

std::optional<std::string> FirstMissingResult(const SessionPlan& plan, const Finished& finished) {
  for (std::size_t i : plan.selected) {
    if (!finished[i]) return StemName(plan.items[i].submission, plan.items[i].case_id);
  }
  return std::nullopt;
}

Result<Session> Session::Open(SessionOptions options) {
  auto lock = FolderLock::Acquire(options.report_dir);
  if (!lock) return std::unexpected(lock.error());
  return Session(std::move(options), std::move(*lock));
}

Result<void> Session::Plan(std::vector<CaseKey> items, std::optional<Shard> shard) {
  plan_ = PlanSession(std::move(items), shard);
  finished_.assign(plan_.items.size(), std::nullopt);
  if (!options_.resume) return {};
  auto resumed = ResumeSession(options_.report_dir, plan_, options_.same_options);
  if (!resumed) return std::unexpected(resumed.error());
  finished_ = std::move(resumed->finished);
  resumed->finished.clear();
  resumed_ = std::move(*resumed);
  if (options_.amend) {
    for (std::optional<ReportCase>& reported : finished_) {
      if (reported) options_.amend(*reported);
    }
  }
  return {};
}

Result<void> Session::Start(const Environment& environment, std::ostream& out, bool terminal) {
  if (resumed_) {
    SHADECHECK_RETURN_IF_ERROR(
        CheckResumedEnvironment(*resumed_, environment, options_.report_dir, options_.command));
  }
  auto journal = OpenSessionJournal(options_.report_dir, environment, plan_, finished_);
  if (!journal) return Fail("error: " + journal.error().message);
  journal_.emplace(std::move(*journal));
  environment_ = environment;
  const std::size_t total = plan_.selected.size();
  const std::size_t resumed = resumed_ ? resumed_->count : 0;
  if (resumed > 0) out << ResumingLine(resumed, total) << "\n";
  progress_.emplace(out, terminal, total, resumed, CountFinished(finished_));
  return {};
}

void Session::Record(std::size_t i, CaseResult& result, const std::string& line) {
  auto images = WriteCaseImages(result, plan_.stems[i], options_.report_dir);
  if (!images && !write_error_) write_error_ = images.error().message;
  // The pixels are in the files now; the caller keeps the rest (a profile reads its times).
  result.expected = std::vector<float>();  // not `= {}`, which keeps the capacity
  result.actual = std::vector<float>();
  if (result.comparison) result.comparison->error_map = std::vector<float>();
  ReportCase reported = ToReportCase(result, images ? *images : CaseImages{});
  if (options_.amend) options_.amend(reported);
  if (!write_error_ && !rejected_) {
    if (auto appended = journal_->Append(reported); !appended) {
      write_error_ = appended.error().message;
    }
  }
  finished_[i] = std::move(reported);
  progress_->Finished(result.status, line);
}

void Session::Reject(std::string message) {
  if (!rejected_) rejected_ = std::move(message);
}

std::expected<Report, SessionStop> Session::Finish(bool interrupted) {
  progress_->Close();
  const std::size_t total = plan_.selected.size();
  if (interrupted && progress_->done() < total) {
    return std::unexpected(SessionStop{true, InterruptedLine(progress_->done(), total)});
  }
  if (rejected_) return std::unexpected(SessionStop{false, *rejected_});
  if (write_error_) {
    return std::unexpected(
        SessionStop{false, "error: " + *write_error_ + "\n" + KeptAfterWriteErrorLine()});
  }
  // Every case of the slice is recorded or resumed; a missing one is a bug, said plainly.
  if (const auto missing = FirstMissingResult(plan_, finished_)) {
    return std::unexpected(SessionStop{false, "error: no result for " + *missing});
  }
  return AssembleReport(plan_, finished_, environment_);
}

Result<void> Session::Write(const Report& report, const ReportFilesWriter& write,
                            const ReportFileOptions& options) const {
  if (auto written = write(report, options_.report_dir, options); !written) {
    return Fail("error: " + written.error().message +
                (journal_ ? "\n" + KeptAfterWriteErrorLine() : ""));
  }
  return {};
}

}  // namespace shadecheck
