#include "harness/compile/compiler.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <glslang/MachineIndependent/iomapper.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>
#include <spirv-tools/libspirv.hpp>

#include "harness/compile/line_directives.h"

namespace shadecheck {
namespace {

// The GLSL version glslang assumes for a source without #version (the lecture's all have one).
constexpr int kDefaultGlslVersion = 330;
// The prefix GLSL reserves for built-in names.
constexpr std::string_view kBuiltInPrefix = "gl_";

// Version number glslang takes for client OpenGL input semantics (GL_ARB_gl_spirv).
constexpr int kOpenGlClientInputVersion = 100;

// GL type enums, as glslang's reflection reports them.
constexpr int kGlFloat = 0x1406;
constexpr int kGlInt = 0x1404;
constexpr int kGlFloatVec2 = 0x8B50;
constexpr int kGlFloatVec3 = 0x8B51;
constexpr int kGlFloatVec4 = 0x8B52;
constexpr int kGlFloatMat3 = 0x8B5B;
constexpr int kGlFloatMat4 = 0x8B5C;

std::optional<ValueType> TypeFromGl(int gl_type) {
  switch (gl_type) {
    case kGlFloat:
      return ValueType::kFloat;
    case kGlInt:
      return ValueType::kInt;
    case kGlFloatVec2:
      return ValueType::kVec2;
    case kGlFloatVec3:
      return ValueType::kVec3;
    case kGlFloatVec4:
      return ValueType::kVec4;
    case kGlFloatMat3:
      return ValueType::kMat3;
    case kGlFloatMat4:
      return ValueType::kMat4;
    default:
      return std::nullopt;
  }
}

EShMessages Messages() { return static_cast<EShMessages>(EShMsgSpvRules | EShMsgDefault); }

// glslang's log reads "ERROR: path:12: 'x' : undeclared identifier"; the harness's messages read
// "path:12: error: 'x' : undeclared identifier". Lines without a location get `fallback_path`.
// A message glslang continues on further lines ("Recursion detected:", then the calls) keeps
// them, each as a line of its own with the same location.
std::string FormatLog(std::string_view log, std::string_view fallback_path) {
  std::istringstream in{std::string(log)};
  std::string line;
  std::string out;
  std::string continued;  // the location of the error the next unprefixed line continues
  while (std::getline(in, line)) {
    std::string_view severity;
    std::string_view rest = line;
    for (std::string_view prefix : {"ERROR: ", "WARNING: "}) {
      if (rest.starts_with(prefix)) {
        severity = prefix.starts_with("E") ? "error" : "warning";
        rest.remove_prefix(prefix.size());
      }
    }
    if (severity.empty() && !continued.empty()) {
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
      while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\r')) rest.remove_suffix(1);
      if (rest.empty()) {
        continued.clear();  // a blank line ends the message
      } else {
        out += "\n" + continued + ": error: " + std::string(rest);
      }
      continue;
    }
    continued.clear();
    if (severity.empty() || severity == "warning") continue;
    if (rest.find("compilation errors") != std::string_view::npos ||
        rest.find("compilation terminated") != std::string_view::npos) {
      continue;
    }
    // "path:LINE: message": the location is everything up to the second ':' after a digit run.
    std::string location;
    const size_t colon = rest.find(": ");
    if (colon != std::string_view::npos) {
      const std::string_view head = rest.substr(0, colon);
      const size_t last = head.rfind(':');
      if (last != std::string_view::npos && last + 1 < head.size() &&
          std::all_of(head.begin() + static_cast<long>(last) + 1, head.end(),
                      [](char c) { return c >= '0' && c <= '9'; })) {
        location = std::string(head);
        rest.remove_prefix(colon + 2);
      }
    }
    if (location.empty()) location = std::string(fallback_path);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\r')) rest.remove_suffix(1);
    if (!out.empty()) out += '\n';
    out += location + ": " + std::string(severity) + ": " + std::string(rest);
    continued = location;
  }
  if (out.empty()) out = std::string(fallback_path) + ": error: " + std::string(log);
  return out;
}

// Collects the uniforms a SPIR-V module declares, used or not, and their `uniform T name =
// constant;` initialisers.
class UniformScanner {
 public:
  explicit UniformScanner(const std::vector<std::uint32_t>& spirv) {
    spvtools::Context context(SPV_ENV_OPENGL_4_5);
    spvBinaryParse(context.CContext(), this, spirv.data(), spirv.size(), nullptr, &OnInstruction,
                   nullptr);
  }

  /// Initialised UniformConstant variables by name, flattened column-major.
  std::map<std::string, std::vector<double>> Initializers() const {
    std::map<std::string, std::vector<double>> out;
    for (const auto& [variable, constant] : initialized_) {
      const auto name = names_.find(variable);
      if (name == names_.end()) continue;
      std::vector<double> flat;
      Flatten(constant, flat);
      out[name->second] = flat;
    }
    return out;
  }

  /// The declared uniforms' names: default-block variables and uniform blocks' members.
  std::set<std::string> Declared() const {
    std::set<std::string> out;
    for (const auto& [variable, pointer] : uniform_variables_) {
      const auto pointee = pointees_.find(pointer);
      const std::uint32_t type = pointee != pointees_.end() ? pointee->second : 0;
      if (const auto members = members_.find(type); members != members_.end()) {
        out.insert(members->second.begin(), members->second.end());  // a block's members
      } else if (const auto name = names_.find(variable); name != names_.end()) {
        out.insert(name->second);
      }
    }
    return out;
  }

 private:
  // SPIR-V opcodes and storage classes used here (SPIR-V 1.0 specification, section 3).
  static constexpr std::uint16_t kOpName = 5;
  static constexpr std::uint16_t kOpMemberName = 6;
  static constexpr std::uint16_t kOpTypePointer = 32;
  static constexpr std::uint32_t kUniform = 2;
  static constexpr std::uint16_t kOpTypeInt = 21;
  static constexpr std::uint16_t kOpTypeFloat = 22;
  static constexpr std::uint16_t kOpConstantTrue = 41;
  static constexpr std::uint16_t kOpConstantFalse = 42;
  static constexpr std::uint16_t kOpConstant = 43;
  static constexpr std::uint16_t kOpConstantComposite = 44;
  static constexpr std::uint16_t kOpVariable = 59;
  static constexpr std::uint32_t kUniformConstant = 0;

  struct Constant {
    std::uint16_t opcode;
    std::uint32_t type;
    std::vector<std::uint32_t> operands;  // literal words or constituent ids
  };

  static spv_result_t OnInstruction(void* user, const spv_parsed_instruction_t* inst) {
    auto* self = static_cast<UniformScanner*>(user);
    const std::uint32_t* w = inst->words;
    switch (inst->opcode) {
      case kOpName: {
        const char* text = reinterpret_cast<const char*>(w + 2);
        self->names_[w[1]] = std::string(text);
        break;
      }
      case kOpMemberName:
        self->members_[w[1]].push_back(std::string(reinterpret_cast<const char*>(w + 3)));
        break;
      case kOpTypePointer:
        self->pointees_[w[1]] = w[3];
        break;
      case kOpTypeInt:
        self->int_types_.insert({w[1], w[3] != 0});
        break;
      case kOpTypeFloat:
        break;
      case kOpConstant:
      case kOpConstantComposite:
      case kOpConstantTrue:
      case kOpConstantFalse:
        self->constants_[w[2]] =
            Constant{inst->opcode, w[1], std::vector<std::uint32_t>(w + 3, w + inst->num_words)};
        break;
      case kOpVariable:
        if (w[3] == kUniformConstant || w[3] == kUniform) self->uniform_variables_[w[2]] = w[1];
        if (inst->num_words > 4 && w[3] == kUniformConstant) self->initialized_[w[2]] = w[4];
        break;
      default:
        break;
    }
    return SPV_SUCCESS;
  }

  void Flatten(std::uint32_t id, std::vector<double>& out) const {
    const auto it = constants_.find(id);
    if (it == constants_.end()) return;
    const Constant& c = it->second;
    switch (c.opcode) {
      case kOpConstantTrue:
        out.push_back(1.0);
        break;
      case kOpConstantFalse:
        out.push_back(0.0);
        break;
      case kOpConstant: {
        const auto int_type = int_types_.find(c.type);
        if (int_type == int_types_.end()) {
          out.push_back(static_cast<double>(std::bit_cast<float>(c.operands.at(0))));
        } else if (int_type->second) {
          out.push_back(static_cast<double>(static_cast<std::int32_t>(c.operands.at(0))));
        } else {
          out.push_back(static_cast<double>(c.operands.at(0)));
        }
        break;
      }
      case kOpConstantComposite:
        for (std::uint32_t part : c.operands) Flatten(part, out);
        break;
      default:
        break;
    }
  }

  std::map<std::uint32_t, std::string> names_;
  std::map<std::uint32_t, bool> int_types_;  // id -> signed
  std::map<std::uint32_t, Constant> constants_;
  std::map<std::uint32_t, std::uint32_t> initialized_;  // variable -> constant
  std::map<std::uint32_t, std::vector<std::string>> members_;  // struct type -> member names
  std::map<std::uint32_t, std::uint32_t> pointees_;            // pointer type -> pointee type
  std::map<std::uint32_t, std::uint32_t> uniform_variables_;   // variable -> its pointer type
};

Result<std::vector<std::uint32_t>> EmitSpirv(const glslang::TProgram& program, EShLanguage stage,
                                             const std::string& path) {
  std::vector<std::uint32_t> spirv;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;
  options.disableOptimizer = true;  // keep the module a faithful image of the source
  options.validate = false;         // validated below with an explicit OpenGL target
  glslang::GlslangToSpv(*program.getIntermediate(stage), spirv, &logger, &options);
  const std::string messages = logger.getAllMessages();
  if (spirv.empty()) return Fail(path + ": error: SPIR-V generation failed: " + messages);

  std::string diagnostics;
  spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
  tools.SetMessageConsumer([&diagnostics](spv_message_level_t, const char*,
                                          const spv_position_t& position, const char* message) {
    if (!diagnostics.empty()) diagnostics += "; ";
    diagnostics += "word " + std::to_string(position.index) + ": " + message;
  });
  if (!tools.Validate(spirv)) {
    return Fail(path + ": error: SPIR-V validation (OpenGL 4.5) failed: " + diagnostics);
  }
  return spirv;
}

std::string TypeNameOf(const glslang::TObjectReflection& object) {
  if (const auto type = TypeFromGl(object.glDefineType); type && object.size <= 1) {
    return std::string(TypeName(*type));
  }
  if (object.getType() != nullptr) return object.getType()->getCompleteString().c_str();
  return "unknown";
}

ShaderInterface Reflect(const glslang::TProgram& program,
                        const std::map<std::string, std::vector<double>>& initializers) {
  ShaderInterface interface;
  for (int i = 0; i < program.getNumUniformBlocks(); ++i) {
    const glslang::TObjectReflection& block = program.getUniformBlock(i);
    interface.blocks.push_back(UniformBlockInfo{block.name, block.getBinding(), block.size});
  }
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    const glslang::TObjectReflection& u = program.getUniform(i);
    UniformInfo info;
    info.name = u.name;
    info.type = u.size <= 1 ? TypeFromGl(u.glDefineType) : std::nullopt;
    info.type_name = TypeNameOf(u);
    info.block = u.index;
    if (info.block >= 0) {
      info.offset = u.offset;
    } else if (u.getType() != nullptr && u.getType()->getQualifier().hasLocation()) {
      info.location = static_cast<int>(u.getType()->getQualifier().layoutLocation);
    }
    if (const auto it = initializers.find(u.name);
        it != initializers.end() && info.type &&
        static_cast<int>(it->second.size()) == ComponentCount(*info.type)) {
      Value value{*info.type, {}};
      std::copy(it->second.begin(), it->second.end(), value.v.begin());
      info.initializer = value;
    }
    interface.uniforms.push_back(std::move(info));
  }
  for (int i = 0; i < program.getNumPipeInputs(); ++i) {
    const glslang::TObjectReflection& in = program.getPipeInput(i);
    // A built-in input (gl_VertexID, gl_InstanceID) is GL's to feed, not an attribute.
    if (in.name.starts_with(kBuiltInPrefix) ||
        (in.getType() != nullptr && in.getType()->getQualifier().builtIn != glslang::EbvNone)) {
      continue;
    }
    InputInfo info;
    info.name = in.name;
    info.type = TypeFromGl(in.glDefineType);
    info.type_name = TypeNameOf(in);
    if (in.getType() != nullptr && in.getType()->getQualifier().hasLocation()) {
      info.location = static_cast<int>(in.getType()->getQualifier().layoutLocation);
    }
    interface.inputs.push_back(std::move(info));
  }
  std::sort(interface.uniforms.begin(), interface.uniforms.end(),
            [](const UniformInfo& a, const UniformInfo& b) { return a.name < b.name; });
  std::sort(interface.inputs.begin(), interface.inputs.end(),
            [](const InputInfo& a, const InputInfo& b) { return a.location < b.location; });
  return interface;
}

// The two ways glslang takes a program: to SPIR-V for OpenGL 4.5, or as plain GLSL for Mesa's
// own front end (a source the SPIR-V path refuses, docs/renderers.md).
enum class GlslangPath { kSpirv, kPlainGlsl };

// Parses `texts` (the sources without #line, so that messages locate the real line) into `vs`
// and `fs` for `path`; the first failing stage's log, each line naming its file.
Result<void> ParseStages(const StageSource& vertex, const StageSource& fragment,
                         const std::string (&texts)[2], GlslangPath path, glslang::TShader& vs,
                         glslang::TShader& fs) {
  const StageSource* sources[] = {&vertex, &fragment};
  glslang::TShader* shaders[] = {&vs, &fs};
  for (int i = 0; i < 2; ++i) {
    const char* text = texts[i].c_str();
    const int length = static_cast<int>(texts[i].size());
    const char* name = sources[i]->path.c_str();
    glslang::TShader& shader = *shaders[i];
    const EShLanguage stage = i == 0 ? EShLangVertex : EShLangFragment;
    shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
    EShMessages messages = EShMsgDefault;
    if (path == GlslangPath::kSpirv) {
      shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientOpenGL,
                         kOpenGlClientInputVersion);
      shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
      shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
      shader.setAutoMapLocations(true);
      shader.setAutoMapBindings(true);
      messages = Messages();
    } else {
      shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientNone, 0);
    }
    if (!shader.parse(GetDefaultResources(), kDefaultGlslVersion, false, messages)) {
      return Fail(FormatLog(shader.getInfoLog(), sources[i]->path));
    }
  }
  return {};
}

}  // namespace

const UniformInfo* ShaderInterface::FindUniform(std::string_view name) const {
  for (const UniformInfo& u : uniforms) {
    if (u.name == name) return &u;
  }
  return nullptr;
}

const InputInfo* ShaderInterface::FindInput(std::string_view name) const {
  for (const InputInfo& in : inputs) {
    if (in.name == name) return &in;
  }
  return nullptr;
}

Compiler::Compiler() { glslang::InitializeProcess(); }
Compiler::~Compiler() { glslang::FinalizeProcess(); }

std::string Compiler::GlslangVersion() {
  return "glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." +
         std::to_string(GLSLANG_VERSION_MINOR) + "." + std::to_string(GLSLANG_VERSION_PATCH);
}

std::string Compiler::SpirvToolsVersion() { return spvSoftwareVersionDetailsString(); }

Result<CompiledProgram> Compiler::Compile(const StageSource& vertex,
                                          const StageSource& fragment) const {
  auto through_spirv = CompileThroughSpirv(vertex, fragment);
  if (through_spirv) return through_spirv;
  auto plain = CompileAsPlainGlsl(vertex, fragment);
  if (!plain) return through_spirv;  // glslang's SPIR-V messages are the ones to show
  plain->spirv_refusal = through_spirv.error().message;
  return plain;
}

Result<CompiledProgram> Compiler::CompileAsPlainGlsl(const StageSource& vertex,
                                                     const StageSource& fragment) const {
  glslang::TShader vs(EShLangVertex);
  glslang::TShader fs(EShLangFragment);
  const std::string texts[] = {WithoutLineDirectives(vertex.text),
                               WithoutLineDirectives(fragment.text)};
  if (auto parsed = ParseStages(vertex, fragment, texts, GlslangPath::kPlainGlsl, vs, fs);
      !parsed) {
    return std::unexpected(parsed.error());
  }
  glslang::TProgram program;
  program.addShader(&vs);
  program.addShader(&fs);
  if (!program.link(EShMsgDefault) || !program.buildReflection(EShReflectionDefault)) {
    return Fail(FormatLog(program.getInfoLog(), vertex.path + " + " + fragment.path));
  }
  CompiledProgram out;
  out.interface = Reflect(program, {});
  // Mesa's GLSL front end takes the locations and bindings given to it (AttachGlsl): the
  // lowest ones the shaders leave free.
  std::set<int> locations;
  for (const InputInfo& in : out.interface.inputs) locations.insert(in.location);
  int next = 0;
  for (InputInfo& in : out.interface.inputs) {
    if (in.location >= 0) continue;
    while (locations.contains(next)) ++next;
    in.location = next++;
  }
  std::sort(out.interface.inputs.begin(), out.interface.inputs.end(),
            [](const InputInfo& a, const InputInfo& b) { return a.location < b.location; });
  std::set<int> bindings;
  for (const UniformBlockInfo& block : out.interface.blocks) bindings.insert(block.binding);
  next = 0;
  for (UniformBlockInfo& block : out.interface.blocks) {
    if (block.binding >= 0) continue;
    while (bindings.contains(next)) ++next;
    block.binding = next++;
  }
  out.vertex_source = {vertex.path, texts[0]};
  out.fragment_source = {fragment.path, texts[1]};
  return out;
}

Result<CompiledProgram> Compiler::CompileThroughSpirv(const StageSource& vertex,
                                                      const StageSource& fragment) const {
  glslang::TShader vs(EShLangVertex);
  glslang::TShader fs(EShLangFragment);
  // What glslang parses: the sources without #line, so that its messages locate the real line.
  const std::string texts[] = {WithoutLineDirectives(vertex.text),
                               WithoutLineDirectives(fragment.text)};
  if (auto parsed = ParseStages(vertex, fragment, texts, GlslangPath::kSpirv, vs, fs); !parsed) {
    return std::unexpected(parsed.error());
  }

  // Link both stages in one program, then map locations with the program-wide GLSL mapper:
  // the default mapper (and mapping each stage alone) gives a vertex uniform and a fragment
  // uniform the same location.
  glslang::TProgram program;
  program.addShader(&vs);
  program.addShader(&fs);
  if (!program.link(Messages())) {
    return Fail(FormatLog(program.getInfoLog(), vertex.path + " + " + fragment.path));
  }
  glslang::TGlslIoMapper program_wide_mapper;
  glslang::TDefaultGlslIoResolver resolver(*program.getIntermediate(EShLangVertex));
  if (!program.mapIO(&resolver, &program_wide_mapper)) {
    return Fail(FormatLog(program.getInfoLog(), vertex.path + " + " + fragment.path));
  }

  CompiledProgram out;
  auto vs_spirv = EmitSpirv(program, EShLangVertex, vertex.path);
  if (!vs_spirv) return std::unexpected(vs_spirv.error());
  auto fs_spirv = EmitSpirv(program, EShLangFragment, fragment.path);
  if (!fs_spirv) return std::unexpected(fs_spirv.error());
  out.vertex_spirv = std::move(*vs_spirv);
  out.fragment_spirv = std::move(*fs_spirv);

  const UniformScanner vertex_uniforms(out.vertex_spirv);
  const UniformScanner fragment_uniforms(out.fragment_spirv);
  std::map<std::string, std::vector<double>> initializers = vertex_uniforms.Initializers();
  initializers.merge(fragment_uniforms.Initializers());
  out.declared_uniforms = vertex_uniforms.Declared();
  out.declared_uniforms.merge(fragment_uniforms.Declared());

  if (!program.buildReflection(EShReflectionDefault)) {
    return Fail(vertex.path + " + " + fragment.path + ": error: reflection failed");
  }
  out.interface = Reflect(program, initializers);
  out.vertex_source = {vertex.path, texts[0]};  // both front ends compile the same text
  out.fragment_source = {fragment.path, texts[1]};
  return out;
}

int UniformDeclarationLine(const StageSource& source, std::string_view name) {
  // Only an identifier is declared; anything else (a binding file's key) is no regex to build.
  const auto identifier = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  };
  if (name.empty() || !std::all_of(name.begin(), name.end(), identifier)) return 0;
  const std::regex declaration("\\buniform\\s+\\w+\\s+" + std::string(name) + "\\b");
  std::istringstream in(source.text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (std::regex_search(line, declaration)) return number;
  }
  return 0;
}

}  // namespace shadecheck
