#include "harness/cases/expectations.h"

#include <fnmatch.h>

#include <array>
#include <map>
#include <system_error>

#include "harness/cases/toml_fields.h"

namespace shadecheck {
namespace {

constexpr std::array<std::string_view, 2> kTopKeys = {"fail", "skip"};
constexpr std::array<std::string_view, 2> kEntryKeys = {"case", "reason"};

Result<std::vector<Expectation>> ParseList(const std::string& path, const toml::table& root,
                                           std::string_view key) {
  std::vector<Expectation> list;
  const toml::node* node = root.get(key);
  if (node == nullptr) return list;
  const std::string context = "[[" + std::string(key) + "]]";
  const auto* array = node->as_array();
  if (array == nullptr || !array->is_array_of_tables()) {
    return Fail(At(PosIn(path, node->source()),
                   "'" + std::string(key) + "' must be a list of tables, written " + context));
  }
  for (const toml::node& element : *array) {
    const toml::table& entry = *element.as_table();
    if (auto keys = CheckKeys(path, entry, kEntryKeys, context); !keys) {
      return std::unexpected(keys.error());
    }
    auto pattern =
        RequiredString(path, entry, "case", RequiredStringWording::kExpectations, context);
    if (!pattern) return std::unexpected(pattern.error());
    auto reason =
        RequiredString(path, entry, "reason", RequiredStringWording::kExpectations, context);
    if (!reason) return std::unexpected(reason.error());
    list.push_back(Expectation{pattern->first, reason->first, pattern->second});
  }
  return list;
}

const Expectation* FirstMatch(const std::vector<Expectation>& list, std::string_view id) {
  for (const Expectation& e : list) {
    if (MatchesCase(e.pattern, id)) return &e;
  }
  return nullptr;
}

}  // namespace

bool MatchesCase(std::string_view pattern, std::string_view id) {
  if (pattern == id) return true;
  return fnmatch(std::string(pattern).c_str(), std::string(id).c_str(), 0) == 0;
}

Result<Expectations> LoadExpectations(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) return Expectations{};
  auto root = ParseTomlFile(file);
  if (!root) return std::unexpected(root.error());
  const std::string path = file.string();
  if (auto keys = CheckKeys(path, *root, kTopKeys, ""); !keys) {
    return std::unexpected(keys.error());
  }
  Expectations expectations;
  auto fails = ParseList(path, *root, "fail");
  if (!fails) return std::unexpected(fails.error());
  auto skips = ParseList(path, *root, "skip");
  if (!skips) return std::unexpected(skips.error());
  expectations.fails = std::move(*fails);
  expectations.skips = std::move(*skips);
  // The same pattern twice is a slip (two reasons for one thing).
  std::map<std::string, const Expectation*> seen;
  for (const auto* list : {&expectations.fails, &expectations.skips}) {
    for (const Expectation& e : *list) {
      auto [it, inserted] = seen.emplace(e.pattern, &e);
      if (!inserted) {
        return Fail(At(e.where, "'" + e.pattern + "' is already listed at line " +
                                    std::to_string(it->second->where.line)));
      }
    }
  }
  return expectations;
}

Result<void> CheckExpectations(const Expectations& expectations,
                               const std::vector<CaseSpec>& cases) {
  for (const auto* list : {&expectations.fails, &expectations.skips}) {
    for (const Expectation& e : *list) {
      bool any = false;
      for (const CaseSpec& spec : cases) any = any || MatchesCase(e.pattern, spec.id);
      if (!any) return Fail(At(e.where, "'" + e.pattern + "' matches no case"));
    }
  }
  for (const CaseSpec& spec : cases) {
    const Expectation* fail = FirstMatch(expectations.fails, spec.id);
    const Expectation* skip = FirstMatch(expectations.skips, spec.id);
    if (fail != nullptr && skip != nullptr) {
      return Fail(At(skip->where, "case '" + spec.id +
                                      "' is skipped here and expected to fail at line " +
                                      std::to_string(fail->where.line) + "; list it once"));
    }
  }
  return {};
}

void ApplyExpectedFailures(const Expectations& expectations, std::vector<CaseSpec>& cases) {
  for (CaseSpec& spec : cases) {
    const Expectation* fail = FirstMatch(expectations.fails, spec.id);
    if (fail == nullptr) continue;
    spec.expect_reason =
        spec.expect_xfail ? spec.expect_reason + "; " + fail->reason : fail->reason;
    spec.expect_xfail = true;
  }
}

std::optional<std::string> SkipReason(const Expectations& expectations, std::string_view id) {
  if (const Expectation* skip = FirstMatch(expectations.skips, id)) return skip->reason;
  return std::nullopt;
}

}  // namespace shadecheck
