#include "harness/session/session.h"

#include <fnmatch.h>

#include <algorithm>
#include <thread>
#include <utility>

#include "harness/compile/compiler.h"
#include "harness/report/report_writer.h"
#include "harness/runner/definedness.h"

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
  return CheckCasesDefined(suite, compiler, cases, threads);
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

}  // namespace shadecheck
