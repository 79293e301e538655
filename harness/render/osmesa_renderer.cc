// OSMesa back end: one core-profile 4.5 context, SPIR-V programs, an RGBA32F framebuffer object.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <chrono>
#include <cstring>
#include <map>
#include <set>

#include "harness/render/renderer.h"

namespace shadecheck {
namespace {

// Floats per interleaved vertex: position (4), normal (3), colour (4).
constexpr int kFloatsPerVertex = 11;
// std140: a mat3 is stored as three columns, each padded to a vec4.
constexpr int kStd140Mat3ColumnStride = 4;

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

// Fails with the first pending GL error, naming the step that raised it.
Result<void> CheckGl(std::string_view step) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return {};
  while (glGetError() != GL_NO_ERROR) {
  }
  return Fail("render: " + GlErrorName(error) + " after " + std::string(step));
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

void SetDefaultBlockUniform(int location, const Value& value) {
  const std::vector<float> f = ToFloats(value);
  switch (value.type) {
    case ValueType::kFloat:
      glUniform1fv(location, 1, f.data());
      break;
    case ValueType::kInt:
      glUniform1i(location, static_cast<GLint>(value.v[0]));
      break;
    case ValueType::kVec2:
      glUniform2fv(location, 1, f.data());
      break;
    case ValueType::kVec3:
      glUniform3fv(location, 1, f.data());
      break;
    case ValueType::kVec4:
      glUniform4fv(location, 1, f.data());
      break;
    case ValueType::kMat3:
      glUniformMatrix3fv(location, 1, GL_FALSE, f.data());
      break;
    case ValueType::kMat4:
      glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
      break;
  }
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

class OsMesaRenderer final : public Renderer {
 public:
  ~OsMesaRenderer() override {
    if (context_ == nullptr) return;
    for (auto& [handle, program] : programs_) glDeleteProgram(program.gl_program);
    ReleaseFramebuffer();
    if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
    if (buffers_[0] != 0) glDeleteBuffers(3, buffers_);
    OSMesaDestroyContext(context_);
  }

  Result<void> Init() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      return Fail("render: OSMesaCreateContextAttribs failed to create a core 4.5 context");
    }
    // The window-system buffer is never drawn to; rendering goes to a framebuffer object.
    if (!OSMesaMakeCurrent(context_, dummy_buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
      return Fail("render: OSMesaMakeCurrent failed");
    }
    specialize_ = reinterpret_cast<PFNGLSPECIALIZESHADERPROC>(
        OSMesaGetProcAddress("glSpecializeShader"));
    if (specialize_ == nullptr) {
      return Fail("render: the OSMesa context lacks glSpecializeShader (GL_ARB_gl_spirv)");
    }
    renderer_ = String(GL_RENDERER);
    version_ = String(GL_VERSION);
    glGenVertexArrays(1, &vao_);
    glGenBuffers(3, buffers_);
    return CheckGl("creating the vertex array");
  }

  std::string name() const override { return "osmesa"; }
  std::string gl_renderer() const override { return renderer_; }
  std::string gl_version() const override { return version_; }
  RenderTimes last_render_times() const override { return times_; }

  Result<ProgramHandle> LoadProgram(const CompiledProgram& compiled) override {
    const GLuint program = glCreateProgram();
    const std::pair<GLenum, const std::vector<std::uint32_t>*> stages[] = {
        {GL_VERTEX_SHADER, &compiled.vertex_spirv}, {GL_FRAGMENT_SHADER, &compiled.fragment_spirv}};
    for (const auto& [kind, spirv] : stages) {
      const GLuint shader = glCreateShader(kind);
      glShaderBinary(1, &shader, GL_SHADER_BINARY_FORMAT_SPIR_V, spirv->data(),
                     static_cast<GLsizei>(spirv->size() * sizeof(std::uint32_t)));
      specialize_(shader, "main", 0, nullptr, nullptr);
      GLint ok = GL_FALSE;
      glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
      if (ok != GL_TRUE) {
        const std::string log = ShaderLog(shader);
        glDeleteShader(shader);
        glDeleteProgram(program);
        return Fail("render: glSpecializeShader failed: " + log);
      }
      glAttachShader(program, shader);
      glDeleteShader(shader);  // freed with the program
    }
    glLinkProgram(program);
    GLint linked = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
      const std::string log = ProgramLog(program);
      glDeleteProgram(program);
      return Fail("render: glLinkProgram failed: " + log);
    }
    if (auto ok = CheckGl("loading the SPIR-V program"); !ok) {
      glDeleteProgram(program);
      return std::unexpected(ok.error());
    }
    const ProgramHandle handle = next_handle_++;
    programs_[handle] = LoadedProgram{program, &compiled.interface, {}, ActiveLocations(program)};
    return handle;
  }

  void UnloadProgram(ProgramHandle handle) override {
    const auto found = programs_.find(handle);
    if (found == programs_.end()) return;
    for (auto& [index, buffer] : found->second.block_buffers) glDeleteBuffers(1, &buffer);
    glDeleteProgram(found->second.gl_program);
    programs_.erase(found);
  }

  Result<std::vector<float>> Render(ProgramHandle handle, const FrameSetup& frame,
                                    const std::vector<DrawCall>& draws) override {
    const auto found = programs_.find(handle);
    if (found == programs_.end()) return Fail("render: unknown program handle");
    LoadedProgram& program = found->second;
    const auto start = std::chrono::steady_clock::now();
    if (auto ok = PrepareFramebuffer(frame); !ok) return std::unexpected(ok.error());

    glClearColor(static_cast<float>(frame.clear_color.r), static_cast<float>(frame.clear_color.g),
                 static_cast<float>(frame.clear_color.b), static_cast<float>(frame.clear_color.a));
    glClearDepth(frame.clear_depth);
    glProvokingVertex(frame.provoking_first ? GL_FIRST_VERTEX_CONVENTION
                                            : GL_LAST_VERTEX_CONVENTION);
    glClear(GL_COLOR_BUFFER_BIT | (frame.depth_test ? GL_DEPTH_BUFFER_BIT : 0));
    if (frame.depth_test) {
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
    } else {
      glDisable(GL_DEPTH_TEST);
    }
    glUseProgram(program.gl_program);
    glBindVertexArray(vao_);
    if (auto ok = CheckGl("clearing the framebuffer"); !ok) return std::unexpected(ok.error());

    for (const DrawCall& draw : draws) {
      if (auto ok = SetUniforms(program, draw.uniforms); !ok) return std::unexpected(ok.error());
      if (auto ok = UploadMesh(*draw.mesh, draw.attributes); !ok) {
        return std::unexpected(ok.error());
      }
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(draw.mesh->indices.size()),
                     GL_UNSIGNED_INT, nullptr);
      if (auto ok = CheckGl("glDrawElements"); !ok) return std::unexpected(ok.error());
    }

    // glReadPixels would wait for llvmpipe's draw anyway; finishing first splits the two times.
    glFinish();
    const auto drawn = std::chrono::steady_clock::now();
    std::vector<float> pixels(static_cast<size_t>(frame.width) * frame.height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, frame.width, frame.height, GL_RGBA, GL_FLOAT, pixels.data());
    if (auto ok = CheckGl("glReadPixels"); !ok) return std::unexpected(ok.error());
    times_ = {drawn - start, std::chrono::steady_clock::now() - drawn};
    return pixels;
  }

 private:
  struct LoadedProgram {
    GLuint gl_program = 0;
    const ShaderInterface* interface = nullptr;
    std::map<int, GLuint> block_buffers;  // block index -> uniform buffer
    std::set<int> active_locations;       // default-block uniform locations the driver kept
  };

  // The locations of the uniforms the linked program kept. glslang reflects every uniform its
  // code names; Mesa drops those that cannot affect the output, and setting one of those is
  // GL_INVALID_OPERATION. Locations only: a SPIR-V program carries no names in GL.
  static std::set<int> ActiveLocations(GLuint program) {
    std::set<int> locations;
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    for (GLint i = 0; i < count; ++i) {
      const GLenum property = GL_LOCATION;
      GLint location = -1;
      glGetProgramResourceiv(program, GL_UNIFORM, static_cast<GLuint>(i), 1, &property, 1,
                             nullptr, &location);
      if (location >= 0) locations.insert(location);
    }
    return locations;
  }

  static std::string String(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s != nullptr ? s : "";
  }

  static std::string ShaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    return log.c_str();
  }

  static std::string ProgramLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    return log.c_str();
  }

  Result<void> PrepareFramebuffer(const FrameSetup& frame) {
    if (frame.width <= 0 || frame.height <= 0) return Fail("render: empty framebuffer");
    const bool same = fbo_ != 0 && fb_width_ == frame.width && fb_height_ == frame.height &&
                      (depth_rb_ != 0) == frame.depth_test;
    if (!same) {
      ReleaseFramebuffer();
      glGenFramebuffers(1, &fbo_);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
      glGenRenderbuffers(1, &color_rb_);
      glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, frame.width, frame.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
      if (frame.depth_test) {
        glGenRenderbuffers(1, &depth_rb_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, frame.width, frame.height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                  depth_rb_);
      }
      const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
      if (status != GL_FRAMEBUFFER_COMPLETE) {
        return Fail("render: RGBA32F framebuffer incomplete (status " + std::to_string(status) +
                    ")");
      }
      fb_width_ = frame.width;
      fb_height_ = frame.height;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, frame.width, frame.height);
    return CheckGl("creating the RGBA32F framebuffer");
  }

  void ReleaseFramebuffer() {
    if (fbo_ != 0) glDeleteFramebuffers(1, &fbo_);
    if (color_rb_ != 0) glDeleteRenderbuffers(1, &color_rb_);
    if (depth_rb_ != 0) glDeleteRenderbuffers(1, &depth_rb_);
    fbo_ = color_rb_ = depth_rb_ = 0;
  }

  Result<void> SetUniforms(LoadedProgram& program, const ValueMap& uniforms) {
    const ShaderInterface& interface = *program.interface;
    std::map<int, std::vector<unsigned char>> blocks;
    for (const auto& [name, value] : uniforms) {
      const UniformInfo* info = interface.FindUniform(name);
      if (info == nullptr) return Fail("render: the program has no uniform '" + name + "'");
      if (info->block >= 0) {
        auto& bytes = blocks[info->block];
        if (bytes.empty()) {
          bytes.assign(static_cast<size_t>(interface.blocks.at(info->block).size), 0);
        }
        WriteStd140(bytes, info->offset, value);
        continue;
      }
      // A uniform the driver removed cannot change the image: nothing to set.
      if (program.active_locations.count(info->location) == 0) continue;
      SetDefaultBlockUniform(info->location, value);
      if (auto ok = CheckGl("setting uniform '" + name + "' (" +
                            std::string(TypeName(value.type)) + ", location " +
                            std::to_string(info->location) + ")");
          !ok) {
        return ok;
      }
    }
    for (auto& [index, bytes] : blocks) {
      GLuint& buffer = program.block_buffers[index];
      if (buffer == 0) glGenBuffers(1, &buffer);
      glBindBuffer(GL_UNIFORM_BUFFER, buffer);
      glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(),
                   GL_DYNAMIC_DRAW);
      glBindBufferBase(GL_UNIFORM_BUFFER, static_cast<GLuint>(interface.blocks[index].binding),
                       buffer);
      if (auto ok = CheckGl("filling uniform block '" + interface.blocks[index].name + "'"); !ok) {
        return ok;
      }
    }
    return {};
  }

  Result<void> UploadMesh(const Mesh& mesh, const std::vector<AttributeBinding>& attributes) {
    std::vector<float> interleaved;
    interleaved.reserve(mesh.vertices.size() * kFloatsPerVertex);
    for (const Vertex& v : mesh.vertices) {
      interleaved.insert(interleaved.end(), {v.position.x, v.position.y, v.position.z,
                                             v.position.w, v.normal.x, v.normal.y, v.normal.z,
                                             v.color.r, v.color.g, v.color.b, v.color.a});
    }
    glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                 interleaved.data(), GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_DYNAMIC_DRAW);
    for (GLuint location = 0; location < kMaxAttributes; ++location) {
      glDisableVertexAttribArray(location);
    }
    for (const AttributeBinding& binding : attributes) {
      const auto location = static_cast<GLuint>(binding.location);
      glEnableVertexAttribArray(location);
      glVertexAttribPointer(location, AttributeSize(binding.attribute), GL_FLOAT, GL_FALSE,
                            kFloatsPerVertex * sizeof(float),
                            reinterpret_cast<const void*>(static_cast<std::uintptr_t>(
                                AttributeOffset(binding.attribute) * sizeof(float))));
    }
    return CheckGl("uploading the vertex buffers");
  }

  // Attribute locations cleared before each draw (GL guarantees at least 16).
  static constexpr GLuint kMaxAttributes = 16;

  OSMesaContext context_ = nullptr;
  unsigned char dummy_buffer_[4] = {};
  PFNGLSPECIALIZESHADERPROC specialize_ = nullptr;
  std::string renderer_;
  std::string version_;
  GLuint vao_ = 0;
  GLuint buffers_[3] = {};
  GLuint fbo_ = 0;
  GLuint color_rb_ = 0;
  GLuint depth_rb_ = 0;
  int fb_width_ = 0;
  int fb_height_ = 0;
  RenderTimes times_;
  std::map<ProgramHandle, LoadedProgram> programs_;
  ProgramHandle next_handle_ = 1;
};

}  // namespace

Result<std::unique_ptr<Renderer>> CreateOsMesaRenderer() {
  auto renderer = std::make_unique<OsMesaRenderer>();
  if (auto ok = renderer->Init(); !ok) return std::unexpected(ok.error());
  return std::unique_ptr<Renderer>(std::move(renderer));
}

}  // namespace shadecheck
