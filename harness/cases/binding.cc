#include "harness/cases/binding.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

#include "harness/cases/lecture_formulas.h"
#include "harness/cases/model_table.h"
#include "harness/cases/toml_fields.h"
#include "harness/io/file_reader.h"
#include "harness/scene/quantities.h"
#include "reference/correction.h"
#include "reference/composition.h"

namespace shadecheck {
namespace {

constexpr std::string_view kBindingKeys[] = {"vertex",     "fragment", "model",
                                             "attributes", "uniforms", "corrections"};

constexpr std::string_view kAttributeNames[] = {"position", "normal", "color"};
constexpr Attribute kAttributes[] = {Attribute::kPosition, Attribute::kNormal, Attribute::kColor};

std::string JoinNames(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// What a stage file is checked as here; its size is ReadStage's to check when it reads it.
constexpr FileKind kStageFile{"the shader file", std::numeric_limits<std::uint64_t>::max()};

// A stage file named by the binding must sit next to it (in its folder or below) and be a regular
// file there: an absolute path, a way out by `..` or a link, and a FIFO are refused at its key.
Result<void> CheckStageFile(const std::filesystem::path& binding_file, std::string_view key,
                            const std::string& name, const SourcePos& pos) {
  const std::filesystem::path folder =
      binding_file.has_parent_path() ? binding_file.parent_path() : std::filesystem::path(".");
  auto file = ResolveInside(folder, name);
  if (!file) return Fail(At(pos, std::string(key) + " file " + file.error().message));
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(*file, ec))) {
    return Fail(
        At(pos, std::string(key) + " file '" + name + "' does not exist next to the binding file"));
  }
  if (auto ok = CheckFile(*file, kStageFile); !ok) {
    return Fail(At(pos, std::string(key) + " file " + ok.error().message));
  }
  return {};
}

}  // namespace

std::string_view AttributeName(Attribute attribute) {
  for (std::size_t i = 0; i < std::size(kAttributes); ++i) {
    if (kAttributes[i] == attribute) return kAttributeNames[i];
  }
  return "?";
}

Result<ShaderBinding> LoadBinding(const std::filesystem::path& file) {
  const std::string path = file.string();
  auto root = ParseTomlFile(file);
  if (!root) return std::unexpected(root.error());
  if (auto ok = CheckKeys(path, *root, kBindingKeys, ""); !ok) return std::unexpected(ok.error());

  ShaderBinding binding;
  binding.name = file.stem().string();
  binding.path = path;
  binding.folder = file.parent_path();

  for (std::string_view key : {std::string_view("vertex"), std::string_view("fragment")}) {
    auto stage = RequiredString(path, *root, key, RequiredStringWording::kBinding);
    if (!stage) return std::unexpected(stage.error());
    if (auto ok = CheckStageFile(file, key, stage->first, stage->second); !ok) {
      return std::unexpected(ok.error());
    }
    (key == "vertex" ? binding.vertex_file : binding.fragment_file) = stage->first;
  }

  auto attributes = OptionalTable(path, *root, "attributes");
  if (!attributes) return std::unexpected(attributes.error());
  if (*attributes == nullptr) return Fail(At(SourcePos{path, 1, 1}, "missing table [attributes]"));
  bool has_position = false;
  for (const toml::key* key : KeysInFileOrder(**attributes)) {
    const toml::node& node = *(*attributes)->get(key->str());
    const SourcePos pos = PosIn(path, node.source());
    const std::string name = "attributes." + std::string(key->str());
    const auto* s = node.as_string();
    if (s == nullptr) {
      return Fail(At(pos, name + " must be a string, not " + std::string(Describe(node))));
    }
    const auto* it = std::find(std::begin(kAttributeNames), std::end(kAttributeNames), s->get());
    if (it == std::end(kAttributeNames)) {
      return Fail(At(
          pos, name + " must be " + QuoteOptions(kAttributeNames) + ", not \"" + s->get() + "\""));
    }
    const Attribute attribute = kAttributes[it - std::begin(kAttributeNames)];
    has_position = has_position || attribute == Attribute::kPosition;
    binding.attributes.emplace(std::string(key->str()), attribute);
  }
  if (!has_position) {
    return Fail(At(PosIn(path, (*attributes)->source()),
                   "no shader input is bound to \"position\" in [attributes]"));
  }

  auto uniforms = OptionalTable(path, *root, "uniforms");
  if (!uniforms) return std::unexpected(uniforms.error());
  if (*uniforms != nullptr) {
    for (const toml::key* key : KeysInFileOrder(**uniforms)) {
      const toml::node& node = *(*uniforms)->get(key->str());
      const SourcePos pos = PosIn(path, node.source());
      const std::string uniform(key->str());
      const auto* s = node.as_string();
      if (s == nullptr) {
        // A value of the binding's own: every case sets the uniform to it.
        auto value = ToUniformValue(Field{&node, pos, "uniforms." + uniform});
        if (!value && !node.is_number() && !node.is_array()) {
          return Fail(value.error().message +
                      " (a uniform is bound to a scene quantity's name, \"initializer\" or a value)");
        }
        if (!value) return std::unexpected(value.error());
        binding.uniforms.emplace(uniform, kBindingValue);
        binding.values.emplace(uniform, *value);
        binding.uniform_pos.emplace(uniform, PosIn(path, key->source()));
        continue;
      }
      if (s->get() == kBindingValue) {
        return Fail(At(pos, "uniforms." + uniform + ": \"value\" is no quantity; write the value "
                            "itself (a number or an array of numbers)"));
      }
      if (s->get() != kInitializer && FindQuantity(s->get()) == nullptr) {
        return Fail(At(pos, "unknown quantity '" + s->get() + "' for uniform '" + uniform + "'"));
      }
      binding.uniforms.emplace(uniform, s->get());
      binding.uniform_pos.emplace(uniform, PosIn(path, key->source()));
    }
  }

  // No model: a shader no formula describes, whose cases are golden (docs/cases.md).
  if (const toml::node* model = root->get("model"); model != nullptr && model->is_table()) {
    auto composition = ReadModelTable(path, *model->as_table(), binding.name, binding.uniforms);
    if (!composition) return std::unexpected(composition.error());
    binding.model = *std::move(composition);
  } else if (model != nullptr) {
    auto name = RequiredString(path, *root, "model", RequiredStringWording::kBinding);
    if (!name) return std::unexpected(name.error());
    binding.model = LectureComposition(name->first);
    if (!binding.model) {
      return Fail(At(name->second, "unknown model '" + name->first + "' (known: " +
                                       JoinNames(LectureCompositionNames()) +
                                       "; or a [model] table, docs/models.md)"));
    }
  }

  auto corrections = OptionalTable(path, *root, "corrections");
  if (!corrections) return std::unexpected(corrections.error());
  if (*corrections != nullptr) {
    // An unknown option would double the formulas grade tries, each failing on it.
    SHADECHECK_RETURN_IF_ERROR(
        CheckKeys(path, **corrections, reference::kCorrectionOptions,
                  "[corrections] (known: " + JoinNames(reference::kCorrectionOptions) + ")"));
    for (const toml::key* key : KeysInFileOrder(**corrections)) {
      const toml::node& node = *(*corrections)->get(key->str());
      const SourcePos pos = PosIn(path, node.source());
      const std::string name = "corrections." + std::string(key->str());
      // One value, or an array of alternatives (each fix on its own).
      std::vector<const toml::node*> values{&node};
      if (const toml::array* alternatives = node.as_array()) {
        if (alternatives->empty()) return Fail(At(pos, name + " must not be empty"));
        values.clear();
        for (const toml::node& value : *alternatives) values.push_back(&value);
      }
      const std::string option(key->str());
      // A shader without a model has only golden cases: nothing to correct, nothing checked.
      const std::optional<std::string> mismatch =
          binding.model ? reference::CorrectionMismatch(*binding.model, option) : std::nullopt;
      if (mismatch) return Fail(At(PosIn(path, key->source()), *mismatch));
      std::vector<std::string_view> fixes = reference::CorrectionChoices(option);
      fixes.erase(fixes.begin());  // the value leaving the part as written corrects nothing
      std::vector<reference::Correction>& kept = binding.corrections[option];
      for (const toml::node* value : values) {
        const SourcePos at = PosIn(path, value->source());
        const auto* s = value->as_string();
        if (s == nullptr) {
          return Fail(At(at, name +
                                 " must be the option's value in the corrected formula (a "
                                 "string, or an array of them), not " +
                                 std::string(Describe(*value))));
        }
        if (s->get().empty()) return Fail(At(at, name + " must not be empty"));
        const std::optional<reference::Correction> fix =
            reference::CorrectionNamed(option, s->get());
        if (!fix) {
          return Fail(
              At(at, name + " must be " + QuoteOptions(fixes) + ", not \"" + s->get() + "\""));
        }
        if (std::find(kept.begin(), kept.end(), *fix) != kept.end()) {
          return Fail(At(at, name + " gives \"" + s->get() + "\" twice"));
        }
        kept.push_back(*fix);
      }
    }
  }
  return binding;
}

Result<std::map<std::string, ShaderBinding, std::less<>>> LoadBindings(
    const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return Fail(dir.string() + ": no such folder");
  std::vector<std::filesystem::path> files;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    auto toml = IsTomlFile(*it);
    if (!toml) return std::unexpected(toml.error());
    if (*toml) files.push_back(it->path());
  }
  if (ec) return Fail(dir.string() + ": cannot list folder: " + ec.message());
  std::sort(files.begin(), files.end());
  std::map<std::string, ShaderBinding, std::less<>> bindings;
  for (const std::filesystem::path& file : files) {
    auto binding = LoadBinding(file);
    if (!binding) return std::unexpected(binding.error());
    std::string name = binding->name;
    bindings.emplace(std::move(name), *std::move(binding));
  }
  return bindings;
}

}  // namespace shadecheck
