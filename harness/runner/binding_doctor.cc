#include "harness/runner/binding_doctor.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>

#include "harness/compile/stage_file.h"

namespace shadecheck {
namespace {

/// At most this many changes are named in a message.
constexpr std::size_t kNamedFixes = 3;
/// At most this many of a shader's numbers are tried for each number key: a shader of thousands
/// of literals would otherwise cost a draw for each.
constexpr std::size_t kMaxNumbers = 64;

/// The numeric literals of GLSL `text` as written ("32", "0.5", "1e-3"), each finite value once,
/// in order of first appearance, at most kMaxNumbers. Digits inside names (vec3) are none, and a
/// suffix (1.0f, 2u) is left off.
void Literals(std::string_view text, std::vector<std::string>* out, std::set<double>* seen) {
  const auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool starts = std::isdigit(static_cast<unsigned char>(c)) != 0 ||
                        (c == '.' && i + 1 < text.size() &&
                         std::isdigit(static_cast<unsigned char>(text[i + 1])) != 0);
    if (!starts || (i > 0 && (name_char(text[i - 1]) || text[i - 1] == '.'))) continue;
    std::size_t end = i;
    while (end < text.size() &&
           (std::isdigit(static_cast<unsigned char>(text[end])) != 0 || text[end] == '.')) {
      ++end;
    }
    if (end < text.size() && (text[end] == 'e' || text[end] == 'E')) {
      std::size_t exp = end + 1;
      if (exp < text.size() && (text[exp] == '+' || text[exp] == '-')) ++exp;
      if (exp < text.size() && std::isdigit(static_cast<unsigned char>(text[exp])) != 0) {
        end = exp;
        while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end])) != 0) ++end;
      }
    }
    std::string literal(text.substr(i, end - i));
    i = end;
    if (literal.find("0x") == 0 || std::count(literal.begin(), literal.end(), '.') > 1) continue;
    const double value = std::strtod(literal.c_str(), nullptr);  // no throw: 1e999 is inf
    if (!std::isfinite(value) || out->size() >= kMaxNumbers) continue;
    if (seen->insert(value).second) out->push_back(std::move(literal));
  }
}

std::string Where(const SourcePos& where) {
  return where.path + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

std::string Describe(const BindingEdit& edit) {
  return edit.key + " = " + edit.value + " (" + Where(edit.where) + ", " +
         (edit.was.empty() ? "not written" : "now " + edit.was) + ")";
}

}  // namespace

BindingDoctor::BindingDoctor(const Compiler& compiler, Renderer& renderer,
                             std::vector<Frontend> frontends, bool strict)
    : runner_(compiler, renderer) {
  runner_.set_frontends(std::move(frontends));
  runner_.set_strict(strict);
}

std::vector<const BindingEdit*> BindingDoctor::Passing(
    const Suite& suite, const CaseSpec& spec, const std::vector<const BindingEdit*>& edits) {
  std::vector<const BindingEdit*> passing;
  Suite one;
  one.cases = {spec};
  one.parts = suite.parts;
  for (const BindingEdit* edit : edits) {
    one.bindings.insert_or_assign(spec.shader, edit->binding);
    const RunResult run = runner_.Run(one, nullptr);
    if (run.cases.size() == 1 && run.cases[0].status == CaseStatus::kPass) {
      passing.push_back(edit);
    }
  }
  return passing;
}

std::string BindingDoctor::Explain(const Suite& suite, const CaseSpec& spec) {
  if (!suite.source_folders.empty() || spec.golden) return "";
  const auto found = suite.bindings.find(spec.shader);
  if (found == suite.bindings.end() || !found->second.model) return "";
  const ShaderBinding& binding = found->second;

  ShaderMemory& memory = memory_[spec.shader];
  if (!memory.made) {
    memory.made = true;
    std::vector<std::string> numbers;
    std::set<double> seen;
    for (const std::string* file : {&binding.vertex_file, &binding.fragment_file}) {
      auto stage = ReadStage(FindSource(suite, binding, *file).string());
      if (stage) Literals(NormalizedSource(stage->text), &numbers, &seen);
    }
    auto edits = OneKeyEdits(binding, numbers);
    if (edits) {
      memory.edits = *std::move(edits);
    } else {
      memory.error = edits.error().message;
    }
  }

  const std::string head = std::string(OwnShadersOwner(suite)) + " own shader (" +
                           binding.vertex_file + ", " + binding.fragment_file +
                           ") fails this case, so its binding file likely does not describe it";
  if (!memory.error.empty()) return head + " (" + memory.error + ")";
  if (memory.edits.empty()) {
    return head + " (" + binding.path +
           " has no one-key change of a [model] table to try: "
           "it names a formula (model = \"NAME\") or no key of "
           "its table can change alone)";
  }

  std::vector<const BindingEdit*> known;
  for (const std::size_t i : memory.fixes) known.push_back(&memory.edits[i]);
  std::vector<const BindingEdit*> passing = Passing(suite, spec, known);
  bool searched = false;
  if (passing.empty() && memory.searches < kMaxSearches) {
    ++memory.searches;
    searched = true;
    std::vector<const BindingEdit*> all;
    for (const BindingEdit& edit : memory.edits) all.push_back(&edit);
    passing = Passing(suite, spec, all);
    for (const BindingEdit* edit : passing) {
      memory.fixes.push_back(static_cast<std::size_t>(edit - memory.edits.data()));
    }
  }
  if (passing.empty()) {
    return head + (searched ? ": no change of one key of " + binding.path +
                                  " makes it pass; compare each [model] part with the shader "
                                  "(docs/models.md), or a pixel with `shadecheck explain`"
                            : " (" + binding.path + ": no change of one key made its first " +
                                  std::to_string(kMaxSearches) + " failing cases pass)");
  }
  std::string fixes;
  for (std::size_t i = 0; i < passing.size() && i < kNamedFixes; ++i) {
    fixes += (i == 0 ? "" : "; or ") + Describe(*passing[i]);
  }
  if (passing.size() > kNamedFixes) {
    fixes += "; and " + std::to_string(passing.size() - kNamedFixes) + " more";
  }
  return head + ": it passes with " + fixes;
}

}  // namespace shadecheck
