#include "harness/session/session.h"

#include <fnmatch.h>

#include <utility>

#include "harness/report/report_writer.h"

namespace shadecheck {

Result<std::vector<CaseSpec>> SelectCases(std::vector<CaseSpec> cases, const std::string& filter) {
  if (!filter.empty()) {
    std::erase_if(cases, [&filter](const CaseSpec& spec) {
      return ::fnmatch(filter.c_str(), spec.id.c_str(), 0) != 0;
    });
  }
  if (cases.empty()) return Fail("error: no case matches --filter '" + filter + "'");
  return cases;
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
  for (const CaseKey& item : items) stem_names.push_back(StemName(item.submission, item.case_id));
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
