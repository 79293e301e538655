#include "harness/render/gl_backend.h"

#include <GL/glcorearb.h>

#include <chrono>
#include <cstring>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace shadecheck {

// Every GL entry point the back ends use, fetched per context through its loader: OSMesa and
// EGL (GLVND) each have their own, and one process may hold both.
#define SHADECHECK_GL_FUNCTIONS(X)                               \
  X(PFNGLATTACHSHADERPROC, AttachShader)                         \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)             \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                             \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                     \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                   \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                 \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                   \
  X(PFNGLBUFFERDATAPROC, BufferData)                             \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)     \
  X(PFNGLCLEARPROC, Clear)                                       \
  X(PFNGLCLEARCOLORPROC, ClearColor)                             \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                             \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                       \
  X(PFNGLCREATESHADERPROC, CreateShader)                         \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)             \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                       \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)           \
  X(PFNGLDELETESHADERPROC, DeleteShader)                         \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)             \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                               \
  X(PFNGLDISABLEPROC, Disable)                                   \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray) \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                         \
  X(PFNGLENABLEPROC, Enable)                                     \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)   \
  X(PFNGLFINISHPROC, Finish)                                     \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)   \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                             \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                   \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                 \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                   \
  X(PFNGLGETACTIVEUNIFORMBLOCKIVPROC, GetActiveUniformBlockiv)   \
  X(PFNGLGETACTIVEUNIFORMSIVPROC, GetActiveUniformsiv)           \
  X(PFNGLGETERRORPROC, GetError)                                 \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)               \
  X(PFNGLGETPROGRAMINTERFACEIVPROC, GetProgramInterfaceiv)       \
  X(PFNGLGETPROGRAMRESOURCEIVPROC, GetProgramResourceiv)         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                 \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                           \
  X(PFNGLGETSTRINGPROC, GetString)                               \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex)         \
  X(PFNGLGETUNIFORMINDICESPROC, GetUniformIndices)               \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)             \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                           \
  X(PFNGLPROVOKINGVERTEXPROC, ProvokingVertex)                   \
  X(PFNGLREADPIXELSPROC, ReadPixels)                             \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)           \
  X(PFNGLSHADERBINARYPROC, ShaderBinary)                         \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                         \
  X(PFNGLSPECIALIZESHADERPROC, SpecializeShader)                 \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                             \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                               \
  X(PFNGLUNIFORM2FVPROC, Uniform2fv)                             \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                             \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                             \
  X(PFNGLUNIFORMBLOCKBINDINGPROC, UniformBlockBinding)           \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                 \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                 \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                             \
  X(PFNGLVERTEXATTRIB4FVPROC, VertexAttrib4fv)                   \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)           \
  X(PFNGLVIEWPORTPROC, Viewport)

namespace {

// The entry points of one context, named as in GL without the "gl" prefix.
struct GlApi {
#define SHADECHECK_GL_MEMBER(type, name) type name = nullptr;
  SHADECHECK_GL_FUNCTIONS(SHADECHECK_GL_MEMBER)
#undef SHADECHECK_GL_MEMBER
};

Result<GlApi> LoadGlApi(GlProcLoader loader) {
  GlApi api;
  std::string missing;
#define SHADECHECK_GL_LOAD(type, name)                   \
  api.name = reinterpret_cast<type>(loader("gl" #name)); \
  if (api.name == nullptr) missing += std::string(missing.empty() ? "" : ", ") + "gl" #name;
  SHADECHECK_GL_FUNCTIONS(SHADECHECK_GL_LOAD)
#undef SHADECHECK_GL_LOAD
  if (!missing.empty()) return Fail("render: the GL context lacks " + missing);
  return api;
}

// Floats per interleaved vertex: position (4), normal (3), colour (4).
constexpr int kFloatsPerVertex = 11;
// std140: a mat3 is stored as three columns, each padded to a vec4.
constexpr int kStd140Mat3ColumnStride = 4;
// Attribute locations cleared before each draw (GL guarantees at least 16).
constexpr GLuint kMaxAttributes = 16;

std::string GlErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default:
      return "GL error " + std::to_string(error);
  }
}

int AttributeOffset(Attribute attribute) {
  switch (attribute) {
    case Attribute::kPosition:
      return 0;
    case Attribute::kNormal:
      return 4;
    case Attribute::kColor:
      return 7;
  }
  return 0;
}

int AttributeSize(Attribute attribute) { return attribute == Attribute::kNormal ? 3 : 4; }

std::vector<float> ToFloats(const Value& value) {
  std::vector<float> out(static_cast<size_t>(ComponentCount(value.type)));
  for (size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(value.v[i]);
  return out;
}

// Writes `value` into a std140 block image at `offset` bytes.
void WriteStd140(std::vector<unsigned char>& block, int offset, const Value& value) {
  const auto put = [&block](size_t at, const void* data, size_t bytes) {
    if (at + bytes <= block.size()) std::memcpy(block.data() + at, data, bytes);
  };
  const size_t base = static_cast<size_t>(offset);
  if (value.type == ValueType::kInt) {
    const std::int32_t i = static_cast<std::int32_t>(value.v[0]);
    put(base, &i, sizeof i);
    return;
  }
  const std::vector<float> f = ToFloats(value);
  if (value.type == ValueType::kMat3) {
    for (int column = 0; column < 3; ++column) {
      put(base + static_cast<size_t>(column * kStd140Mat3ColumnStride) * sizeof(float),
          f.data() + column * 3, 3 * sizeof(float));
    }
    return;
  }
  put(base, f.data(), f.size() * sizeof(float));
}

// Mesa's GLSL compiler writes `0:27(2): error: ...` (source string, line, column); rewritten as
// `path:27:2: error: ...`. Lines without a position are prefixed with the path alone.
std::string LocateMesaLog(const std::string& path, const std::string& log) {
  static const std::regex kPosition(R"(^\d+:(\d+)\((\d+)\): (.*)$)");
  std::istringstream lines(log);
  std::string line;
  std::string out;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    std::smatch match;
    if (!out.empty()) out += "\n";
    if (std::regex_match(line, match, kPosition)) {
      out += path + ":" + match[1].str() + ":" + match[2].str() + ": " + match[3].str();
    } else {
      out += path + ": " + line;
    }
  }
  return out.empty() ? path + ": compilation failed without a log" : out;
}

}  // namespace

// The GL objects and loaded programs of one context.
class GlBackend {
 public:
  explicit GlBackend(GlApi api) : gl_(api) {}

  ~GlBackend() {
    Unbind();
    for (auto& [handle, program] : programs_) DeleteProgram(program);
    ReleaseFramebuffer();
    if (vao_ != 0) gl_.DeleteVertexArrays(1, &vao_);
    if (buffers_[0] != 0) gl_.DeleteBuffers(2, buffers_);
  }

  Result<void> Init() {
    gl_.GenVertexArrays(1, &vao_);
    gl_.GenBuffers(2, buffers_);
    return CheckGl("creating the vertex array");
  }

  std::string String(GLenum name) const {
    const auto* s = reinterpret_cast<const char*>(gl_.GetString(name));
    return s != nullptr ? s : "";
  }

  Result<ProgramHandle> LoadProgram(const CompiledProgram& compiled, Frontend frontend) {
    if (!compiled.spirv_refusal.empty()) frontend = Frontend::kGlsl;  // it has no SPIR-V
    const GLuint program = gl_.CreateProgram();
    LoadedProgram loaded{program, &compiled.interface, {}, {}, {}};
    auto attached = frontend == Frontend::kSpirv ? AttachSpirv(program, compiled)
                                                 : AttachGlsl(program, compiled);
    if (!attached) {
      gl_.DeleteProgram(program);
      return std::unexpected(attached.error());
    }
    gl_.LinkProgram(program);
    GLint linked = GL_FALSE;
    gl_.GetProgramiv(program, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
      const std::string log = ProgramLog(program);
      gl_.DeleteProgram(program);
      return Fail("render: glLinkProgram failed for " + compiled.vertex_source.path + " + " +
                  compiled.fragment_source.path + ": " + log);
    }
    if (frontend == Frontend::kSpirv) {
      SlotsFromReflection(loaded);
    } else {
      SlotsByName(loaded);
    }
    if (auto ok = CheckGl(frontend == Frontend::kSpirv ? "loading the SPIR-V program"
                                                       : "loading the GLSL program");
        !ok) {
      gl_.DeleteProgram(program);
      return std::unexpected(ok.error());
    }
    const ProgramHandle handle = next_handle_++;
    programs_[handle] = std::move(loaded);
    return handle;
  }

  void UnloadProgram(ProgramHandle handle) {
    const auto found = programs_.find(handle);
    if (found == programs_.end()) return;
    DeleteProgram(found->second);
    programs_.erase(found);
  }

  RenderTimes last_render_times() const { return times_; }

  Result<std::vector<float>> Render(ProgramHandle handle, const FrameSetup& frame,
                                    const std::vector<DrawCall>& draws) {
    auto pixels = Draw(handle, frame, draws);
    Unbind();
    return pixels;
  }

 private:
  // Leaves nothing bound between calls, also after a failed draw.
  void Unbind() {
    gl_.UseProgram(0);
    gl_.BindVertexArray(0);
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    gl_.BindBuffer(GL_UNIFORM_BUFFER, 0);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, 0);
  }

  Result<std::vector<float>> Draw(ProgramHandle handle, const FrameSetup& frame,
                                  const std::vector<DrawCall>& draws) {
    const auto found = programs_.find(handle);
    if (found == programs_.end()) return Fail("render: unknown program handle");
    LoadedProgram& program = found->second;
    const auto start = std::chrono::steady_clock::now();
    if (auto ok = PrepareFramebuffer(frame); !ok) return std::unexpected(ok.error());

    gl_.ClearColor(static_cast<float>(frame.clear_color.r), static_cast<float>(frame.clear_color.g),
                   static_cast<float>(frame.clear_color.b),
                   static_cast<float>(frame.clear_color.a));
    gl_.ClearDepth(frame.clear_depth);
    gl_.ProvokingVertex(frame.provoking_first ? GL_FIRST_VERTEX_CONVENTION
                                              : GL_LAST_VERTEX_CONVENTION);
    gl_.Clear(GL_COLOR_BUFFER_BIT | (frame.depth_test ? GL_DEPTH_BUFFER_BIT : 0));
    if (frame.depth_test) {
      gl_.Enable(GL_DEPTH_TEST);
      gl_.DepthFunc(GL_LESS);
    } else {
      gl_.Disable(GL_DEPTH_TEST);
    }
    gl_.UseProgram(program.gl_program);
    gl_.BindVertexArray(vao_);
    if (auto ok = CheckGl("clearing the framebuffer"); !ok) return std::unexpected(ok.error());

    for (const DrawCall& draw : draws) {
      if (auto ok = SetUniforms(program, draw.uniforms); !ok) return std::unexpected(ok.error());
      if (auto ok = UploadMesh(*draw.mesh, draw.attributes); !ok) {
        return std::unexpected(ok.error());
      }
      gl_.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(draw.mesh->indices.size()),
                       GL_UNSIGNED_INT, nullptr);
      if (auto ok = CheckGl("glDrawElements"); !ok) return std::unexpected(ok.error());
    }

    // glReadPixels would wait for llvmpipe's draw anyway; finishing first splits the two times.
    gl_.Finish();
    const auto drawn = std::chrono::steady_clock::now();
    std::vector<float> pixels(static_cast<size_t>(frame.width) * frame.height * 4);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, frame.width, frame.height, GL_RGBA, GL_FLOAT, pixels.data());
    if (auto ok = CheckGl("glReadPixels"); !ok) return std::unexpected(ok.error());
    times_ = {drawn - start, std::chrono::steady_clock::now() - drawn};
    return pixels;
  }

  // Where one reflected uniform goes in this program; neither a location nor a block when the
  // driver removed it (it cannot change the image, and setting it would be an error).
  struct UniformSlot {
    int location = -1;  // default block
    int block = -1;     // index into ShaderInterface::blocks
    int offset = -1;    // bytes into that block
  };
  struct BlockSlot {
    int binding = -1;  // uniform buffer binding point
    int size = 0;      // bytes
  };
  struct LoadedProgram {
    GLuint gl_program = 0;
    const ShaderInterface* interface = nullptr;
    std::map<std::string, UniformSlot, std::less<>> uniforms;  // by reflected name
    std::map<int, BlockSlot> blocks;                           // by reflected block index
    std::map<int, GLuint> block_buffers;                       // by reflected block index
  };

  // Fails with the first pending GL error, naming the step that raised it.
  Result<void> CheckGl(std::string_view step) const {
    const GLenum error = gl_.GetError();
    if (error == GL_NO_ERROR) return {};
    while (gl_.GetError() != GL_NO_ERROR) {
    }
    return Fail("render: " + GlErrorName(error) + " after " + std::string(step));
  }

  void DeleteProgram(LoadedProgram& program) {
    for (auto& [index, buffer] : program.block_buffers) gl_.DeleteBuffers(1, &buffer);
    gl_.DeleteProgram(program.gl_program);
  }

  Result<void> AttachSpirv(GLuint program, const CompiledProgram& compiled) {
    const std::pair<GLenum, const std::vector<std::uint32_t>*> stages[] = {
        {GL_VERTEX_SHADER, &compiled.vertex_spirv}, {GL_FRAGMENT_SHADER, &compiled.fragment_spirv}};
    for (const auto& [kind, spirv] : stages) {
      const GLuint shader = gl_.CreateShader(kind);
      gl_.ShaderBinary(1, &shader, GL_SHADER_BINARY_FORMAT_SPIR_V, spirv->data(),
                       static_cast<GLsizei>(spirv->size() * sizeof(std::uint32_t)));
      gl_.SpecializeShader(shader, "main", 0, nullptr, nullptr);
      GLint ok = GL_FALSE;
      gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
      if (ok != GL_TRUE) {
        const std::string log = ShaderLog(shader);
        gl_.DeleteShader(shader);
        return Fail("render: glSpecializeShader failed: " + log);
      }
      gl_.AttachShader(program, shader);
      gl_.DeleteShader(shader);  // freed with the program
    }
    return {};
  }

  // Mesa's own GLSL compiler, on the text glslang compiled; vertex inputs are bound to the
  // locations glslang assigned, so both programs read the same attributes.
  Result<void> AttachGlsl(GLuint program, const CompiledProgram& compiled) {
    const std::pair<GLenum, const StageSource*> stages[] = {
        {GL_VERTEX_SHADER, &compiled.vertex_source},
        {GL_FRAGMENT_SHADER, &compiled.fragment_source}};
    for (const auto& [kind, source] : stages) {
      const GLuint shader = gl_.CreateShader(kind);
      const char* text = source->text.c_str();
      gl_.ShaderSource(shader, 1, &text, nullptr);
      gl_.CompileShader(shader);
      GLint ok = GL_FALSE;
      gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
      if (ok != GL_TRUE) {
        const std::string log = ShaderLog(shader);
        gl_.DeleteShader(shader);
        return Fail(LocateMesaLog(source->path, log));
      }
      gl_.AttachShader(program, shader);
      gl_.DeleteShader(shader);  // freed with the program
    }
    for (const InputInfo& input : compiled.interface.inputs) {
      if (input.location >= 0) {
        gl_.BindAttribLocation(program, static_cast<GLuint>(input.location), input.name.c_str());
      }
    }
    return {};
  }

  // SPIR-V programs carry no names in GL: reflected locations and offsets, minus the uniforms
  // the driver removed (glslang reflects every uniform its code names; Mesa drops those that
  // cannot affect the output, and setting one of those is GL_INVALID_OPERATION).
  void SlotsFromReflection(LoadedProgram& program) {
    std::set<int> active;
    GLint count = 0;
    gl_.GetProgramInterfaceiv(program.gl_program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    for (GLint i = 0; i < count; ++i) {
      const GLenum property = GL_LOCATION;
      GLint location = -1;
      gl_.GetProgramResourceiv(program.gl_program, GL_UNIFORM, static_cast<GLuint>(i), 1, &property,
                               1, nullptr, &location);
      if (location >= 0) active.insert(location);
    }
    const ShaderInterface& interface = *program.interface;
    for (const UniformInfo& u : interface.uniforms) {
      UniformSlot slot;
      if (u.block >= 0) {
        slot.block = u.block;
        slot.offset = u.offset;
      } else if (active.count(u.location) > 0) {
        slot.location = u.location;
      }
      program.uniforms[u.name] = slot;
    }
    for (size_t i = 0; i < interface.blocks.size(); ++i) {
      program.blocks[static_cast<int>(i)] = {interface.blocks[i].binding, interface.blocks[i].size};
    }
  }

  // A GLSL program: every reflected uniform looked up by name in what Mesa linked; blocks get
  // the bindings glslang assigned.
  void SlotsByName(LoadedProgram& program) {
    const GLuint gl_program = program.gl_program;
    const ShaderInterface& interface = *program.interface;
    for (size_t i = 0; i < interface.blocks.size(); ++i) {
      const UniformBlockInfo& block = interface.blocks[i];
      const GLuint index = gl_.GetUniformBlockIndex(gl_program, block.name.c_str());
      if (index == GL_INVALID_INDEX) continue;
      GLint size = 0;
      gl_.GetActiveUniformBlockiv(gl_program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
      gl_.UniformBlockBinding(gl_program, index, static_cast<GLuint>(block.binding));
      program.blocks[static_cast<int>(i)] = {block.binding, size};
    }
    for (const UniformInfo& u : interface.uniforms) {
      UniformSlot slot;
      if (u.block < 0) {
        slot.location = gl_.GetUniformLocation(gl_program, u.name.c_str());
      } else if (program.blocks.count(u.block) > 0) {
        const char* name = u.name.c_str();
        GLuint index = GL_INVALID_INDEX;
        gl_.GetUniformIndices(gl_program, 1, &name, &index);
        if (index != GL_INVALID_INDEX) {
          GLint offset = -1;
          gl_.GetActiveUniformsiv(gl_program, 1, &index, GL_UNIFORM_OFFSET, &offset);
          slot.block = u.block;
          slot.offset = offset;
        }
      }
      program.uniforms[u.name] = slot;
    }
  }

  std::string ShaderLog(GLuint shader) const {
    GLint length = 0;
    gl_.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    gl_.GetShaderInfoLog(shader, length, nullptr, log.data());
    return log.c_str();
  }

  std::string ProgramLog(GLuint program) const {
    GLint length = 0;
    gl_.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    gl_.GetProgramInfoLog(program, length, nullptr, log.data());
    return log.c_str();
  }

  // The one place the framebuffer is made: an RGBA32F colour attachment, and a depth one with
  // depth_test; reused while the frame's size and depth test stay the same.
  Result<void> PrepareFramebuffer(const FrameSetup& frame) {
    if (frame.width <= 0 || frame.height <= 0) return Fail("render: empty framebuffer");
    const bool same = fbo_ != 0 && fb_width_ == frame.width && fb_height_ == frame.height &&
                      (depth_rb_ != 0) == frame.depth_test && fb_unorm8_ == frame.unorm8;
    if (!same) {
      ReleaseFramebuffer();
      gl_.GenFramebuffers(1, &fbo_);
      gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
      gl_.GenRenderbuffers(1, &color_rb_);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, color_rb_);
      gl_.RenderbufferStorage(GL_RENDERBUFFER, frame.unorm8 ? GL_RGBA8 : GL_RGBA32F, frame.width,
                              frame.height);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
      if (frame.depth_test) {
        gl_.GenRenderbuffers(1, &depth_rb_);
        gl_.BindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
        gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, frame.width, frame.height);
        gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                    depth_rb_);
      }
      const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
      if (status != GL_FRAMEBUFFER_COMPLETE) {
        return Fail("render: RGBA32F framebuffer incomplete (status " + std::to_string(status) +
                    ")");
      }
      fb_width_ = frame.width;
      fb_height_ = frame.height;
      fb_unorm8_ = frame.unorm8;
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.Viewport(0, 0, frame.width, frame.height);
    return CheckGl("creating the RGBA32F framebuffer");
  }

  void ReleaseFramebuffer() {
    if (fbo_ != 0) gl_.DeleteFramebuffers(1, &fbo_);
    if (color_rb_ != 0) gl_.DeleteRenderbuffers(1, &color_rb_);
    if (depth_rb_ != 0) gl_.DeleteRenderbuffers(1, &depth_rb_);
    fbo_ = color_rb_ = depth_rb_ = 0;
  }

  void SetDefaultBlockUniform(int location, const Value& value) {
    const std::vector<float> f = ToFloats(value);
    switch (value.type) {
      case ValueType::kFloat:
        gl_.Uniform1fv(location, 1, f.data());
        break;
      case ValueType::kInt:
        gl_.Uniform1i(location, static_cast<GLint>(value.v[0]));
        break;
      case ValueType::kVec2:
        gl_.Uniform2fv(location, 1, f.data());
        break;
      case ValueType::kVec3:
        gl_.Uniform3fv(location, 1, f.data());
        break;
      case ValueType::kVec4:
        gl_.Uniform4fv(location, 1, f.data());
        break;
      case ValueType::kMat3:
        gl_.UniformMatrix3fv(location, 1, GL_FALSE, f.data());
        break;
      case ValueType::kMat4:
        gl_.UniformMatrix4fv(location, 1, GL_FALSE, f.data());
        break;
    }
  }

  Result<void> SetUniforms(LoadedProgram& program, const ValueMap& uniforms) {
    std::map<int, std::vector<unsigned char>> blocks;
    for (const auto& [name, value] : uniforms) {
      const auto found = program.uniforms.find(name);
      if (found == program.uniforms.end()) {
        return Fail("render: the program has no uniform '" + name + "'");
      }
      const UniformSlot& slot = found->second;
      if (slot.block >= 0) {
        auto& bytes = blocks[slot.block];
        if (bytes.empty()) bytes.assign(static_cast<size_t>(program.blocks[slot.block].size), 0);
        WriteStd140(bytes, slot.offset, value);
        continue;
      }
      // A uniform the driver removed cannot change the image: nothing to set.
      if (slot.location < 0) continue;
      SetDefaultBlockUniform(slot.location, value);
      if (auto ok = CheckGl("setting uniform '" + name + "' (" + std::string(TypeName(value.type)) +
                            ", location " + std::to_string(slot.location) + ")");
          !ok) {
        return ok;
      }
    }
    for (auto& [index, bytes] : blocks) {
      GLuint& buffer = program.block_buffers[index];
      if (buffer == 0) gl_.GenBuffers(1, &buffer);
      gl_.BindBuffer(GL_UNIFORM_BUFFER, buffer);
      gl_.BufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(),
                     GL_DYNAMIC_DRAW);
      gl_.BindBufferBase(GL_UNIFORM_BUFFER, static_cast<GLuint>(program.blocks[index].binding),
                         buffer);
      if (auto ok =
              CheckGl("filling uniform block '" + program.interface->blocks[index].name + "'");
          !ok) {
        return ok;
      }
    }
    return {};
  }

  Result<void> UploadMesh(const Mesh& mesh, const std::vector<AttributeBinding>& attributes) {
    std::vector<float> interleaved;
    interleaved.reserve(mesh.vertices.size() * kFloatsPerVertex);
    for (const Vertex& v : mesh.vertices) {
      interleaved.insert(interleaved.end(),
                         {v.position.x, v.position.y, v.position.z, v.position.w, v.normal.x,
                          v.normal.y, v.normal.z, v.color.r, v.color.g, v.color.b, v.color.a});
    }
    gl_.BindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                   interleaved.data(), GL_DYNAMIC_DRAW);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                   mesh.indices.data(), GL_DYNAMIC_DRAW);
    for (GLuint location = 0; location < kMaxAttributes; ++location) {
      gl_.DisableVertexAttribArray(location);
      gl_.VertexAttrib4fv(location, kCurrentAttribute.data());  // an input no binding feeds
    }
    for (const AttributeBinding& binding : attributes) {
      const auto location = static_cast<GLuint>(binding.location);
      gl_.EnableVertexAttribArray(location);
      gl_.VertexAttribPointer(location, AttributeSize(binding.attribute), GL_FLOAT, GL_FALSE,
                              kFloatsPerVertex * sizeof(float),
                              reinterpret_cast<const void*>(static_cast<std::uintptr_t>(
                                  AttributeOffset(binding.attribute) * sizeof(float))));
    }
    return CheckGl("uploading the vertex buffers");
  }

  const GlApi gl_;
  GLuint vao_ = 0;
  GLuint buffers_[2] = {};  // vertices, indices
  GLuint fbo_ = 0;
  GLuint color_rb_ = 0;
  GLuint depth_rb_ = 0;
  int fb_width_ = 0;
  int fb_height_ = 0;
  bool fb_unorm8_ = false;
  std::map<ProgramHandle, LoadedProgram> programs_;
  ProgramHandle next_handle_ = 1;
  RenderTimes times_;  // of the last Draw
};

namespace {

// The renderer whose context this thread last made current. OSMesa and EGL share Mesa's
// dispatch (libglapi), so binding one changes what the other's entry points reach, even where
// the other's own "current context" still names it.
thread_local GlContextRenderer* current_renderer = nullptr;

}  // namespace

GlContextRenderer::GlContextRenderer() = default;
GlContextRenderer::~GlContextRenderer() {
  if (current_renderer == this) current_renderer = nullptr;
}

Result<void> GlContextRenderer::Activate() {
  if (current_renderer == this) return {};
  if (current_renderer != nullptr) current_renderer->ReleaseCurrent();
  current_renderer = nullptr;
  if (auto ok = MakeCurrent(); !ok) return ok;
  current_renderer = this;
  return {};
}

Result<void> GlContextRenderer::InitGl(GlProcLoader loader) {
  if (auto ok = Activate(); !ok) return ok;
  auto api = LoadGlApi(loader);
  if (!api) return std::unexpected(api.error());
  gl_ = std::make_unique<GlBackend>(*api);
  renderer_ = gl_->String(GL_RENDERER);
  version_ = gl_->String(GL_VERSION);
  return gl_->Init();
}

void GlContextRenderer::ReleaseGl() {
  // Without its context the objects cannot be deleted; destroying the context frees them.
  if (gl_ != nullptr && Activate()) gl_.reset();
  current_renderer = nullptr;  // the subclass destroys the context next
}

Result<ProgramHandle> GlContextRenderer::LoadProgram(const CompiledProgram& program,
                                                     Frontend frontend) {
  if (auto ok = Activate(); !ok) return std::unexpected(ok.error());
  return gl_->LoadProgram(program, frontend);
}

void GlContextRenderer::UnloadProgram(ProgramHandle program) {
  if (Activate()) gl_->UnloadProgram(program);
}

Result<std::vector<float>> GlContextRenderer::Render(ProgramHandle program, const FrameSetup& frame,
                                                     const std::vector<DrawCall>& draws) {
  if (auto ok = Activate(); !ok) return std::unexpected(ok.error());
  return gl_->Render(program, frame, draws);
}

RenderTimes GlContextRenderer::last_render_times() const {
  return gl_ ? gl_->last_render_times() : RenderTimes{};
}

}  // namespace shadecheck
