#include "harness/cases/binding_edits.h"

#include <cstdlib>
#include <sstream>
#include <utility>

#include "harness/cases/model_table.h"
#include "harness/cases/toml_fields.h"

namespace shadecheck {
namespace {

/// `node` as TOML writes it, for messages: "sum" quoted, 32, true.
std::string TomlText(const toml::node& node) {
  if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
  std::ostringstream out;
  if (const auto* b = node.as_boolean()) {
    out << (b->get() ? "true" : "false");
  } else if (const auto* i = node.as_integer()) {
    out << i->get();
  } else if (const auto* f = node.as_floating_point()) {
    out << f->get();
  } else {
    out << Describe(node);
  }
  return out.str();
}

/// The [model] edits of `binding`, whose file's [model] table is `model`.
void ModelEdits(const ShaderBinding& binding, const toml::table& model,
                std::span<const std::string> numbers, std::vector<BindingEdit>* edits) {
  for (const ModelKeyValues& entry : ModelKeyVocabulary()) {
    const toml::table* part = &model;
    if (!entry.part.empty()) {
      const toml::node* node = model.get(entry.part);
      if (node == nullptr || !node->is_table()) continue;  // no part to change
      part = node->as_table();
    }
    const toml::node* current = part->get(entry.key);
    const std::string table =
        entry.part.empty() ? "[model]" : "[model." + std::string(entry.part) + "]";
    const SourcePos where =
        PosIn(binding.path, current != nullptr ? current->source() : part->source());
    const std::string was = current != nullptr ? TomlText(*current) : "";

    const auto attempt = [&](auto value, std::string text) {
      if (text == was) return;
      toml::table changed = model;
      toml::table* target = &changed;
      if (!entry.part.empty()) target = changed.get(entry.part)->as_table();
      target->insert_or_assign(entry.key, std::move(value));
      auto composition = ReadModelTable(binding.path, changed, binding.name, binding.uniforms);
      if (!composition) return;  // a change the vocabulary refuses in this table
      BindingEdit edit{table + " " + std::string(entry.key), std::move(text), was, where, binding};
      edit.binding.model = *std::move(composition);
      edits->push_back(std::move(edit));
    };
    if (entry.boolean) {
      for (const bool b : {false, true}) attempt(toml::value<bool>(b), b ? "true" : "false");
    } else if (!entry.words.empty()) {
      for (const std::string_view word : entry.words) {
        attempt(toml::value<std::string>(std::string(word)), "\"" + std::string(word) + "\"");
      }
    } else {
      const double now = current != nullptr ? current->value_or(0.0) : 0.0;
      for (const std::string& number : numbers) {
        const double x = std::strtod(number.c_str(), nullptr);
        if (current != nullptr && current->is_number() &&
            static_cast<float>(x) == static_cast<float>(now)) {
          continue;  // the same float the GPU holds
        }
        attempt(toml::value<double>(x), number);
      }
    }
  }
}

}  // namespace

Result<std::vector<BindingEdit>> OneKeyEdits(const ShaderBinding& binding,
                                             std::span<const std::string> numbers) {
  auto root = ParseTomlFile(binding.path);
  if (!root) return std::unexpected(root.error());
  std::vector<BindingEdit> edits;
  if (const toml::node* model = root->get("model"); model != nullptr && model->is_table()) {
    ModelEdits(binding, *model->as_table(), numbers, &edits);
  }
  return edits;
}

}  // namespace shadecheck
