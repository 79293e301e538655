#include "harness/runner/uniforms.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>

#include "harness/compile/compiler.h"
#include "harness/compile/stage_file.h"

namespace shadecheck {
namespace {

// An override of a different but convertible type: an integer literal for a float uniform, or
// an integral float for an int uniform.
std::optional<Value> Coerce(const Value& value, ValueType type) {
  if (value.type == type) return value;
  if (value.type == ValueType::kInt && type == ValueType::kFloat) return Value::Float(value.v[0]);
  if (value.type == ValueType::kFloat && type == ValueType::kInt &&
      value.v[0] == static_cast<double>(static_cast<int>(value.v[0]))) {
    return Value::Int(static_cast<int>(value.v[0]));
  }
  return std::nullopt;
}

std::string Describe(const UniformInfo& u) { return "'" + u.name + "' (" + u.type_name + ")"; }

}  // namespace

ValueMap InitializersOf(const ShaderInterface& interface) {
  ValueMap out;
  for (const UniformInfo& u : interface.uniforms) {
    if (u.initializer) out[u.name] = u.initializer->RoundedToFloat();
  }
  return out;
}

OwnShader OwnShader::Of(const CompiledProgram& compiled) {
  OwnShader own;
  own.initializers = InitializersOf(compiled.interface);
  for (const UniformInfo& u : compiled.interface.uniforms) own.uniforms.insert(u.name);
  for (const InputInfo& in : compiled.interface.inputs) own.inputs.insert(in.name);
  own.declared.insert(compiled.declared_uniforms.begin(), compiled.declared_uniforms.end());
  own.vertex = compiled.vertex_source;
  own.fragment = compiled.fragment_source;
  return own;
}

bool OwnShader::HasUniform(std::string_view name) const {
  if (uniforms.contains(name)) return true;
  const std::string_view base = name.substr(0, name.find('['));
  return declared.contains(base) || UniformDeclarationLine(vertex, base) > 0 ||
         UniformDeclarationLine(fragment, base) > 0;
}

Result<void> CheckBoundUniformsDeclared(const ShaderBinding& binding, const OwnShader& own) {
  std::vector<StageSource> fixed;  // the corrected variants' stages, where there are any
  for (const std::string* file : {&binding.vertex_file, &binding.fragment_file}) {
    const std::filesystem::path variant = binding.folder / "fixed" / *file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(variant, ec)) continue;
    if (auto stage = ReadStage(variant.string())) fixed.push_back(*std::move(stage));
  }
  for (const auto& [uniform, quantity] : binding.uniforms) {
    if (own.HasUniform(uniform)) continue;
    const std::string_view declared = std::string_view(uniform).substr(0, uniform.find('['));
    const bool in_variant = std::any_of(fixed.begin(), fixed.end(), [&](const StageSource& s) {
      return UniformDeclarationLine(s, declared) > 0;
    });
    if (in_variant) continue;
    const auto pos = binding.uniform_pos.find(uniform);
    return Fail(At(pos != binding.uniform_pos.end() ? pos->second : SourcePos{binding.path},
                   "[uniforms] binds '" + uniform + "', which " + binding.vertex_file + " and " +
                       binding.fragment_file +
                       " do not declare: bind only the shader's own uniforms (a constant the "
                       "shader writes goes in [model] as a number, docs/models.md)"));
  }
  return {};
}

Result<ResolvedUniforms> ResolveUniforms(const ShaderBinding& binding,
                                         const ShaderInterface& interface, const CaseSpec& spec,
                                         const ValueMap& quantities, const OwnShader* own_shader) {
  const ValueMap own = own_shader == nullptr ? InitializersOf(interface) : ValueMap{};
  const ValueMap& initializers = own_shader == nullptr ? own : own_shader->initializers;
  ResolvedUniforms out;
  // What the binding file gives, whether or not the program kept the uniform alive: a
  // submission that drops a lecture uniform is still judged with the lecture's value.
  for (const auto& [uniform, quantity] : binding.uniforms) {
    if (quantity == kInitializer) {
      const auto found = initializers.find(uniform);
      if (found == initializers.end()) {
        return Fail(At(binding.uniform_pos.at(uniform),
                       "uniform '" + uniform + "' is bound to its initialiser, but " +
                           binding.name + "'s own shader gives it none"));
      }
      out.reference[uniform] = found->second;
      continue;
    }
    if (quantity == kBindingValue) {
      out.reference[uniform] = binding.values.at(uniform);
      continue;
    }
    const auto found = quantities.find(quantity);
    if (found == quantities.end()) {
      return Fail(At(binding.uniform_pos.at(uniform),
                     "uniform '" + uniform + "' is bound to '" + quantity + "', which case " +
                         spec.id + " does not define (its scene has no light?)"));
    }
    out.reference[uniform] = found->second;
  }
  for (const auto& [uniform, override_value] : spec.overrides) {
    out.reference[uniform] = override_value.value;
  }

  for (const UniformInfo& u : interface.uniforms) {
    const auto override_value = spec.overrides.find(u.name);
    const auto bound = binding.uniforms.find(u.name);
    // A uniform the program adds beyond its binding's own shader that nothing sets keeps GL's
    // value, as in any application that does not set it. A block member has none: its buffer is
    // the application's.
    if (own_shader != nullptr && override_value == spec.overrides.end() &&
        bound == binding.uniforms.end() && !u.initializer && u.block < 0 &&
        !own_shader->HasUniform(u.name)) {
      continue;
    }
    if (!u.type) {
      return Fail(binding.path + ": shader uniform " + Describe(u) +
                  " has a type shadecheck cannot set");
    }
    // A value written for the uniform (a case's or the binding's), as its type; else an error
    // at `where`.
    const auto coerced = [&](const Value& given, const SourcePos& where) -> Result<Value> {
      std::optional<Value> as_type = Coerce(given, *u.type);
      if (!as_type) {
        return Fail(At(where, "uniform " + Describe(u) + " cannot take a " +
                                  std::string(TypeName(given.type))));
      }
      return *as_type;
    };
    Value value;
    if (override_value != spec.overrides.end()) {
      auto given = coerced(override_value->second.value, override_value->second.where);
      if (!given) return std::unexpected(given.error());
      value = *given;
    } else if (bound != binding.uniforms.end() && bound->second == kBindingValue) {
      auto given = coerced(binding.values.at(u.name), binding.uniform_pos.at(u.name));
      if (!given) return std::unexpected(given.error());
      value = *given;
    } else if (bound != binding.uniforms.end()) {
      value = out.reference.at(u.name);
      if (value.type != *u.type) {
        return Fail(At(binding.uniform_pos.at(u.name), "uniform " + Describe(u) + " is bound to '" +
                                                           bound->second + "', which is a " +
                                                           std::string(TypeName(value.type))));
      }
      if (bound->second == kInitializer && u.initializer &&
          u.initializer->RoundedToFloat() != value) {
        out.changed_initializers.push_back({u.name, u.initializer->RoundedToFloat(), value});
      }
    } else if (u.initializer) {
      value = *u.initializer;
    } else {
      return Fail(binding.path + ": uniform " + Describe(u) +
                  " has no value: bind it in [uniforms], set it in the case's [uniforms], or "
                  "give it an initialiser in the shader");
    }
    value = value.RoundedToFloat();
    out.program[u.name] = value;
    out.reference[u.name] = value;
  }
  for (auto& [name, value] : out.reference) value = value.RoundedToFloat();
  return out;
}

}  // namespace shadecheck
