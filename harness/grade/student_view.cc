#include "harness/grade/student_view.h"

#include <algorithm>
#include <cstdio>

namespace shadecheck {
namespace {

constexpr std::string_view kVisibilityTable = kStudentViewTables[0];
constexpr std::string_view kNamesTable = kStudentViewTables[1];
constexpr std::string_view kImagesTable = kStudentViewTables[2];
constexpr Choice<Visibility> kVisibilities[] = {{"visible", Visibility::kVisible},
                                                {"hidden", Visibility::kHidden},
                                                {"after_due_date", Visibility::kAfterDueDate},
                                                {"after_published", Visibility::kAfterPublished}};
constexpr Choice<ImageKind> kImageKinds[] = {{"expected", ImageKind::kExpected},
                                             {"actual", ImageKind::kActual},
                                             {"heatmap", ImageKind::kHeatmap}};

template <typename E, std::size_t M>
std::string QuotedChoices(const Choice<E> (&choices)[M]) {
  std::array<std::string_view, M> names;
  for (std::size_t i = 0; i < M; ++i) names[i] = choices[i].name;
  return QuoteOptions(names);
}

/// The first character of `text` (UTF-8, as toml++ checked it) that breaks a one-line name: a C0
/// or C1 control, DEL, or the line and paragraph separators; nullopt if none.
std::optional<char32_t> LineBreaker(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x20 || byte == 0x7f) return byte;
    const auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0;
    if (byte == 0xc2 && next >= 0x80 && next <= 0x9f) return next;  // U+0080 to U+009F
    if (byte == 0xe2 && next == 0x80 && i + 2 < text.size()) {
      const auto last = static_cast<unsigned char>(text[i + 2]);
      if (last == 0xa8 || last == 0xa9) return 0x2000 + last - 0x80;  // U+2028, U+2029
    }
  }
  return std::nullopt;
}

std::string CodePoint(char32_t c) {
  char text[16];
  std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(c));
  return text;
}

}  // namespace

std::string_view VisibilityName(Visibility visibility) {
  return ChoiceName(kVisibilities, visibility);
}

std::optional<Visibility> ParseVisibility(std::string_view name) {
  return ChoiceValue(kVisibilities, name);
}

std::string_view ImageKindName(ImageKind kind) { return ChoiceName(kImageKinds, kind); }

Result<StudentViewRules> ReadStudentViewRules(const std::string& path, const toml::table& root,
                                              const std::vector<std::string>& case_ids,
                                              const std::vector<std::string>& points_keys) {
  const auto matches_case = [&case_ids](const std::string& glob) {
    return std::any_of(case_ids.begin(), case_ids.end(),
                       [&](const std::string& id) { return GlobMatches(glob, id); });
  };
  const auto at = [&path](const toml::node& node, const std::string& what) {
    return Fail(At(PosIn(path, node.source()), what));
  };
  StudentViewRules rules;
  const std::string visibilities = QuotedChoices(kVisibilities);
  auto visibility = ReadGlobTable<Visibility>(
      path, root, kVisibilityTable, "\"glob\" = " + visibilities,
      [&](const toml::node& value, const std::string& glob) -> Result<Visibility> {
        const auto* name = value.as_string();
        const auto parsed = name ? ParseVisibility(name->get()) : std::nullopt;
        if (!parsed) return at(value, "visibility of '" + glob + "' must be " + visibilities);
        return *parsed;
      },
      matches_case, "case");
  if (!visibility) return std::unexpected(visibility.error());
  rules.visibility = *std::move(visibility);

  auto names = ReadGlobTable<std::string>(
      path, root, kNamesTable, "\"glob\" = \"name\"",
      [&](const toml::node& value, const std::string& glob) -> Result<std::string> {
        const std::string what = "name of '" + glob + "'";
        const auto* name = value.as_string();
        if (name == nullptr) {
          return at(value, what + " must be a string, not " + std::string(Describe(value)));
        }
        const std::string& text = name->get();
        if (text.empty()) return at(value, what + " must not be empty");
        if (const auto breaker = LineBreaker(text)) {
          return at(value, what + " has the control character " + CodePoint(*breaker) +
                               ": a name is one line of text");
        }
        if (text.size() > kMaxTestNameBytes) {
          return at(value, what + " has " + std::to_string(text.size()) + " bytes, more than the " +
                               std::to_string(kMaxTestNameBytes) + " a name may have");
        }
        return text;
      },
      [&](const std::string& glob) {
        return matches_case(glob) ||
               std::any_of(points_keys.begin(), points_keys.end(),
                           [&](const std::string& key) { return GlobMatches(glob, key); });
      },
      "case or [points] key");
  if (!names) return std::unexpected(names.error());
  rules.names = *std::move(names);

  const std::string kinds = QuotedChoices(kImageKinds);
  auto images = ReadGlobTable<std::vector<ImageKind>>(
      path, root, kImagesTable, "\"glob\" = [image kinds]",
      [&](const toml::node& value, const std::string& glob) -> Result<std::vector<ImageKind>> {
        const std::string what = "images of '" + glob + "'";
        const toml::array* array = value.as_array();
        if (array == nullptr) {
          return at(value, what + " must be an array of " + kinds + " (empty: none)");
        }
        std::vector<ImageKind> shown;
        for (const toml::node& element : *array) {
          const auto* name = element.as_string();
          const auto kind = name ? ChoiceValue(kImageKinds, name->get()) : std::nullopt;
          if (!kind) return at(element, what + " must each be " + kinds);
          if (std::find(shown.begin(), shown.end(), *kind) != shown.end()) {
            return at(element, what + ": \"" + name->get() + "\" twice");
          }
          shown.push_back(*kind);
        }
        return shown;
      },
      matches_case, "case");
  if (!images) return std::unexpected(images.error());
  rules.images = *std::move(images);
  return rules;
}

StudentView ViewOf(const StudentViewRules& rules, std::string_view id) {
  StudentView view;
  if (const auto* rule = RuleFor(rules.visibility, id)) view.visibility = rule->value;
  view.name = NameOf(rules, id);
  if (const auto* rule = RuleFor(rules.images, id)) view.images = rule->value;
  return view;
}

std::string NameOf(const StudentViewRules& rules, std::string_view id) {
  const auto* rule = RuleFor(rules.names, id);
  return rule != nullptr ? rule->value : std::string();
}

}  // namespace shadecheck
