// Raw GL for the lit scenes: what a hand-written program would do, to hold the framework's
// frame time against (`shadelab bench --vs-raw`).
#include "bench/raw_reference.h"
#include "bench/gl_texture.h"

#include "base/image.h"
#include "base/timing.h"
#include "gpu/framebuffer.h"
#include "raster/blocks.h"
#include "raster/techniques.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

namespace shadelab {

namespace {

std::string readAll(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The shaders' includes (#include "common/....glsl", each once), pasted in.
std::string source(const std::string& dir, const std::string& file, std::set<std::string>& seen) {
  std::string text = readAll(dir + "/" + file);
  for (size_t at; (at = text.find("#include \"")) != std::string::npos;) {
    size_t end = text.find('"', at + 10);
    std::string name = text.substr(at + 10, end - at - 10);
    text.replace(at, end + 1 - at, seen.insert(name).second ? source(dir, name, seen) : "");
  }
  return text;
}

// The program's defines go after the #version line, as the framework puts its variants'.
GLuint program(const std::string& dir, const ProgramFiles& files) {
  std::string defines;
  for (const std::string& d : files.defines)
    defines += "#define " + d + (d.find(' ') == std::string::npos ? " 1\n" : "\n");
  GLuint p = glCreateProgram();
  for (auto [type, file] :
       {std::pair{GL_VERTEX_SHADER, files.vertex}, std::pair{GL_FRAGMENT_SHADER, files.fragment}}) {
    std::set<std::string> seen;
    std::string text = source(dir, file, seen);
    size_t line = text.find('\n') + 1;
    text.insert(line, defines + "#line 2\n");
    const char* c = text.c_str();
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &c, nullptr);
    glCompileShader(s);
    glAttachShader(p, s);
    glDeleteShader(s);
  }
  glLinkProgram(p);
  return p;
}

struct RawMesh {
  GLuint vao = 0, buffers[5] = {};
  GLsizei count = 0;
};

RawMesh upload(const Mesh& m) {
  RawMesh r;
  glGenVertexArrays(1, &r.vao);
  glBindVertexArray(r.vao);
  glGenBuffers(5, r.buffers);
  auto attribute = [&](int i, const void* data, size_t bytes, int size) {
    glBindBuffer(GL_ARRAY_BUFFER, r.buffers[i]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(GLuint(i));
    glVertexAttribPointer(GLuint(i), size, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  attribute(SHADELAB_ATTRIBUTE_POSITION, m.positions.data(), m.positions.size() * sizeof(glm::vec3),
            3);
  attribute(SHADELAB_ATTRIBUTE_NORMAL, m.normals.data(), m.normals.size() * sizeof(glm::vec3), 3);
  attribute(SHADELAB_ATTRIBUTE_UV, m.uvs.data(), m.uvs.size() * sizeof(glm::vec2), 2);
  if (!m.tangents.empty())
    attribute(SHADELAB_ATTRIBUTE_TANGENT, m.tangents.data(), m.tangents.size() * sizeof(glm::vec4),
              4);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r.buffers[4]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(),
               GL_STATIC_DRAW);
  r.count = GLsizei(m.indices.size());
  glBindVertexArray(0);
  return r;
}

// The per-draw uniforms a lit program reads, looked up once; the rest are uniform blocks.
struct Uniforms {
  GLint transform, toWorld, normalToWorld;
  explicit Uniforms(GLuint p) {
    transform = glGetUniformLocation(p, "transform");
    toWorld = glGetUniformLocation(p, "toWorld");
    normalToWorld = glGetUniformLocation(p, "normalToWorld");
    // Blocks to binding points and samplers to units, as the framework's programs have them.
    const std::pair<const char*, BlockBinding> blocks[] = {
        {"ViewBlock", BlockBinding::View},
        {"LightsBlock", BlockBinding::Lights},
        {"MaterialBlock", BlockBinding::Material},
        {"ShadowBlock", BlockBinding::Shadow}};
    for (auto [name, binding] : blocks)
      if (GLuint i = glGetUniformBlockIndex(p, name); i != GL_INVALID_INDEX)
        glUniformBlockBinding(p, i, GLuint(binding));
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "pixels"), SHADELAB_UNIT_PIXELS);
    glUniform1i(glGetUniformLocation(p, "normalMap"), SHADELAB_UNIT_NORMAL_MAP);
    glUniform1i(glGetUniformLocation(p, "emissiveMap"), SHADELAB_UNIT_EMISSIVE);
    glUniform1i(glGetUniformLocation(p, "shadowMaps"), SHADELAB_UNIT_SHADOW_MAPS);
    glUseProgram(0);
  }
};

}  // namespace

std::string rawUnsupported(const Scene& scene) {
  if (!scene.environment.empty()) return "it has a sky";
  if (scene.shadows) return "it has shadows";
  for (const Material& m : scene.materials) {
    Technique t = m.technique;
    if (t != Technique::Diffuse && t != Technique::Phong && t != Technique::BlinnPhong &&
        t != Technique::NormalMap)
      return fmt::format("a material uses the '{}' technique", techniqueName(t));
  }
  return "";
}

struct RawReference::State {
  std::map<Technique, std::pair<GLuint, Uniforms>> programs;
  GLuint blocks[2] = {};                  // view + lights; every material's block, `stride` apart
  GLuint shadowBlock = 0, shadowMap = 0;  // shadows off: a block saying so, a 1-texel map
  size_t align = 256, stride = 0;
  GLuint white = 0, fbo[2] = {}, rb[2] = {}, resolved = 0;
  int samples = 1;
  std::vector<GLuint> textures;
  struct Draw {
    RawMesh mesh;
    glm::mat4 world;
    const Material* material;
    size_t materialIndex;
  };
  std::vector<Draw> draws;
  glm::ivec2 size;
  const Scene* scene = nullptr;

  Result<void> setUp(const Scene& scene, int msaa, const std::string& shaderDir);
  void createTargets(int msaa);
  void frame();
  void setBlocks(const glm::mat4& view, const glm::mat4& projection);
  void drawOne(const Draw& d, const glm::mat4& viewProj);
  ~State();
};

Result<void> RawReference::State::setUp(const Scene& scene, int msaa,
                                        const std::string& shaderDir) {
  for (const Material& m : scene.materials)
    if (!programs.contains(m.technique)) {
      // The variant the framework compiles (the light loop's length, the material's choices).
      FrameFeatures features{.lightCount = 0};
      for (const Light& l : scene.lights) features.lightCount += l.enabled;
      int channels = m.normalMap >= 0 ? scene.textures[size_t(m.normalMap)].image.channels : 4;
      ProgramFiles files = programFiles(m, features, {.normalMapChannels = channels});
      std::string name(techniqueName(m.technique));
      GLuint p = program(shaderDir, files);
      GLint linked = 0;
      glGetProgramiv(p, GL_LINK_STATUS, &linked);
      if (!linked) return makeError("raw reference: {} shaders do not link", name);
      programs.emplace(m.technique, std::pair{p, Uniforms(p)});
    }
  GLint alignment = 256;
  glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
  align = size_t(alignment);
  stride = (sizeof(MaterialBlock) + align - 1) / align * align;
  glGenBuffers(2, blocks);
  ShadowBlock none;
  glGenBuffers(1, &shadowBlock);
  glBindBuffer(GL_UNIFORM_BUFFER, shadowBlock);
  glBufferData(GL_UNIFORM_BUFFER, sizeof none, &none, GL_STATIC_DRAW);
  glGenTextures(1, &shadowMap);
  glBindTexture(GL_TEXTURE_2D_ARRAY, shadowMap);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT24, 1, 1, 1, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  std::vector<std::byte> materials(stride * scene.materials.size());
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    MaterialBlock b =
        materialBlock(m, m.normalMap >= 0 ? scene.textures[size_t(m.normalMap)].image.channels : 3);
    std::memcpy(materials.data() + i * stride, &b, sizeof b);
  }
  glBindBuffer(GL_UNIFORM_BUFFER, blocks[1]);
  glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(materials.size()), materials.data(), GL_STATIC_DRAW);

  for (const Texture& t : scene.textures)
    textures.push_back(uploadTexture2D(t.image, t.srgb, t.anisotropy, true));
  white = uploadTexture2D(Image8::create(1, 1, 3, 255), true, 1.0f, false);

  traverse(scene.root, [&](const Node& n, const glm::mat4& world) {
    if (n.mesh < 0) return;
    draws.push_back({upload(scene.meshes[size_t(n.mesh)]), world,
                     &scene.materials[size_t(n.material)], size_t(n.material)});
  });

  createTargets(msaa);
  return {};
}

// The framework's targets for these scenes: sRGB8 color that GL encodes on write (multisampled
// and a texture it resolves into, or the one texture at 1 sample) and depth-stencil.
void RawReference::State::createTargets(int msaa) {
  samples = msaa;
  glGenFramebuffers(2, fbo);
  glGenRenderbuffers(2, rb);
  glGenTextures(1, &resolved);
  glBindTexture(GL_TEXTURE_2D, resolved);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, size.x, size.y, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  if (msaa > 1) {
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, msaa, GL_SRGB8_ALPHA8, size.x, size.y);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  } else {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolved, 0);
  }
  // One sample is plain storage: "multisampled" storage of 1 sample is far slower to draw into
  // on llvmpipe, which made the framework look twice as fast at --msaa 1.
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  if (msaa > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, msaa, GL_DEPTH24_STENCIL8, size.x, size.y);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, size.x, size.y);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolved, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// One frame as a hand-written program draws it: clear, lit surfaces, resolve.
void RawReference::State::frame() {
  glm::mat4 projection = scene->camera.projection(float(size.x) / float(size.y));
  glm::mat4 view = scene->camera.view();
  glm::mat4 viewProj = projection * view;
  setBlocks(view, projection);
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glViewport(0, 0, size.x, size.y);
  glClearColor(scene->background.x, scene->background.y, scene->background.z, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  for (const Draw& d : draws) drawOne(d, viewProj);
  glDisable(GL_DEPTH_TEST);
  if (samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
    glBlitFramebuffer(0, 0, size.x, size.y, 0, 0, size.x, size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glDisable(GL_FRAMEBUFFER_SRGB);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// The view and lights blocks, as a hand-written program with these shaders fills them.
void RawReference::State::setBlocks(const glm::mat4& view, const glm::mat4& projection) {
  glm::mat4 viewProj = projection * view;
  ViewBlock v{.viewMatrix = view,
              .projection = projection,
              .viewProj = viewProj,
              .cameraPos = scene->camera.eye,
              .time = scene->time,
              .viewportSize = glm::vec2(size),
              .debugView = int32_t(scene->debugView)};
  LightsBlock l =
      lightsBlock(exposedLights(scene->lights, scene->exposure), scene->ambient, glm::mat4(1.0f));
  size_t lightsAt = (sizeof v + align - 1) / align * align;
  std::vector<std::byte> perView(lightsAt + sizeof l);
  std::memcpy(perView.data(), &v, sizeof v);
  std::memcpy(perView.data() + lightsAt, &l, sizeof l);
  glBindBuffer(GL_UNIFORM_BUFFER, blocks[0]);
  glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(perView.size()), perView.data(), GL_STREAM_DRAW);
  glBindBufferRange(GL_UNIFORM_BUFFER, GLuint(BlockBinding::View), blocks[0], 0, sizeof v);
  glBindBufferRange(GL_UNIFORM_BUFFER, GLuint(BlockBinding::Lights), blocks[0], GLintptr(lightsAt),
                    sizeof l);
  glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(BlockBinding::Shadow), shadowBlock);
  glActiveTexture(GL_TEXTURE0 + SHADELAB_UNIT_SHADOW_MAPS);
  glBindTexture(GL_TEXTURE_2D_ARRAY, shadowMap);
  glActiveTexture(GL_TEXTURE0);
}

void RawReference::State::drawOne(const Draw& d, const glm::mat4& viewProj) {
  const Material& m = *d.material;
  auto& [p, u] = programs.at(m.technique);
  glUseProgram(p);
  glm::mat4 transform = viewProj * d.world;
  glm::mat3 normalToWorld = glm::transpose(glm::inverse(glm::mat3(d.world)));
  glUniformMatrix4fv(u.transform, 1, GL_FALSE, glm::value_ptr(transform));
  glUniformMatrix4fv(u.toWorld, 1, GL_FALSE, glm::value_ptr(d.world));
  glUniformMatrix3fv(u.normalToWorld, 1, GL_FALSE, glm::value_ptr(normalToWorld));
  glBindBufferRange(GL_UNIFORM_BUFFER, GLuint(BlockBinding::Material), blocks[1],
                    GLintptr(d.materialIndex * stride), sizeof(MaterialBlock));
  bool mapped = m.normalMap >= 0;
  glActiveTexture(GL_TEXTURE0 + SHADELAB_UNIT_NORMAL_MAP);
  glBindTexture(GL_TEXTURE_2D, mapped ? textures[size_t(m.normalMap)] : white);
  glActiveTexture(GL_TEXTURE0 + SHADELAB_UNIT_EMISSIVE);
  glBindTexture(GL_TEXTURE_2D, m.emissiveMap >= 0 ? textures[size_t(m.emissiveMap)] : white);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, m.texture >= 0 ? textures[size_t(m.texture)] : white);
  glVertexAttrib4f(SHADELAB_ATTRIBUTE_COLOR, 1.0f, 1.0f, 1.0f,
                   1.0f);  // vertex colors: the built-in scenes have none
  glBindVertexArray(d.mesh.vao);
  glDrawElements(GL_TRIANGLES, d.mesh.count, GL_UNSIGNED_INT, nullptr);
}

RawReference::State::~State() {
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (Draw& d : draws) {
    glDeleteVertexArrays(1, &d.mesh.vao);
    glDeleteBuffers(5, d.mesh.buffers);
  }
  glDeleteTextures(GLsizei(textures.size()), textures.data());
  glDeleteTextures(1, &white);
  glDeleteTextures(1, &shadowMap);
  glDeleteBuffers(1, &shadowBlock);
  glDeleteFramebuffers(2, fbo);
  glDeleteRenderbuffers(2, rb);
  glDeleteTextures(1, &resolved);
  glDeleteBuffers(2, blocks);
  for (auto& [name, entry] : programs) glDeleteProgram(entry.first);
}

Result<std::unique_ptr<RawReference>> RawReference::create(const Scene& scene, glm::ivec2 size,
                                                           int msaa, const std::string& shaderDir) {
  if (std::string why = rawUnsupported(scene); !why.empty())
    return makeError("the raw-GL reference cannot draw this scene: {}", why);
  std::unique_ptr<RawReference> r(new RawReference);
  r->state_ = std::make_unique<State>();
  r->state_->size = size;
  r->state_->scene = &scene;
  if (auto ok = r->state_->setUp(scene, resolveMsaa(msaa), shaderDir); !ok) return ok.error();
  return r;
}

RawReference::~RawReference() = default;

void RawReference::frame() {
  state_->frame();
}

Image8 RawReference::readback() const {
  glm::ivec2 size = state_->size;
  Image8 rgba = Image8::create(size.x, size.y, 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, state_->fbo[1]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, rgba.pixels.data());
  flipVertical(rgba);
  return convertChannels(rgba, 3);
}

Result<RawFrames> rawFrames(const Scene& scene, glm::ivec2 size, int msaa, int frames,
                            const std::string& shaderDir) {
  auto raw = RawReference::create(scene, size, msaa, shaderDir);
  if (!raw) return raw.error();
  std::vector<double> times, cpu;
  for (int f = 0; f <= frames; ++f) {  // frame 0 warms up (shader compilation)
    auto t0 = Clock::now();
    double c0 = threadCpuMs();
    (*raw)->frame();
    glFinish();
    if (f == 0) continue;
    times.push_back(msSince(t0));
    cpu.push_back(threadCpuMs() - c0);
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu.begin(), cpu.end());
  return RawFrames{.medianMs = times[times.size() / 2],
                   .medianCpuMs = cpu[cpu.size() / 2],
                   .image = (*raw)->readback()};
}

}  // namespace shadelab
