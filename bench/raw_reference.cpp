// Raw GL for the lit scenes: what a hand-written program would do, to hold the framework's
// frame time against (`shadelab bench --vs-raw`).
#include "raw_reference.h"

#include "app/bench_stats.h"
#include "base/image.h"

#include <algorithm>
#include <array>
#include <chrono>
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

GLuint program(const std::string& dir, const std::string& name) {
  GLuint p = glCreateProgram();
  for (auto [type, ext] :
       {std::pair{GL_VERTEX_SHADER, ".vert"}, std::pair{GL_FRAGMENT_SHADER, ".frag"}}) {
    std::set<std::string> seen;
    std::string text = source(dir, name + ext, seen);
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
  attribute(0, m.positions.data(), m.positions.size() * sizeof(glm::vec3), 3);
  attribute(1, m.normals.data(), m.normals.size() * sizeof(glm::vec3), 3);
  attribute(2, m.uvs.data(), m.uvs.size() * sizeof(glm::vec2), 2);
  if (!m.tangents.empty())
    attribute(3, m.tangents.data(), m.tangents.size() * sizeof(glm::vec4), 4);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r.buffers[4]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(),
               GL_STATIC_DRAW);
  r.count = GLsizei(m.indices.size());
  glBindVertexArray(0);
  return r;
}

// As the framework uploads a texture: CPU mipmaps, sRGB for color, anisotropy as asked.
GLuint texture(const Image8& image, bool srgb, float anisotropy, bool mipmaps) {
  GLuint id;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  Image8 level =
      srgb && image.channels < 3 ? convertChannels(image, image.channels == 2 ? 4 : 3) : image;
  const GLenum layout[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  const GLenum linear[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
  const GLenum color[] = {GL_R8, GL_RG8, GL_SRGB8, GL_SRGB8_ALPHA8};
  int c = level.channels - 1, levels = 0;
  for (;; ++levels) {
    glTexImage2D(GL_TEXTURE_2D, levels, GLint(srgb ? color[c] : linear[c]), level.width,
                 level.height, 0, layout[c], GL_UNSIGNED_BYTE, level.pixels.data());
    if (!mipmaps || (level.width == 1 && level.height == 1)) break;
    level = halve(level, srgb);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (mipmaps && anisotropy > 1.0f)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
  return id;
}

// The uniforms a lit program reads, looked up once.
struct Uniforms {
  GLint transform, toWorld, normalToWorld, clipPlane, pixels, normalMap, materialColor, lightPos,
      lightColor, lightCount, ambient, cameraPos, specularColor, shininess, blinnPhong,
      hasNormalMap, normalMapChannels, normalDecode, normalGreenDown, normalStrength, debugView;
  std::array<std::array<GLint, 3>, 8> lights;
  explicit Uniforms(GLuint p) {
    auto at = [p](const std::string& name) { return glGetUniformLocation(p, name.c_str()); };
    transform = at("transform"), toWorld = at("toWorld"), normalToWorld = at("normalToWorld");
    clipPlane = at("clipPlane"), pixels = at("pixels"), normalMap = at("normalMap");
    materialColor = at("materialColor"), lightPos = at("lightPos"), lightColor = at("lightColor");
    lightCount = at("lightCount"), ambient = at("ambient"), cameraPos = at("cameraPos");
    specularColor = at("specularColor"), shininess = at("shininess");
    blinnPhong = at("blinnPhong"), hasNormalMap = at("hasNormalMap");
    normalMapChannels = at("normalMapChannels"), normalDecode = at("normalDecode");
    normalGreenDown = at("normalGreenDown"), normalStrength = at("normalStrength");
    debugView = at("debugView");
    for (int i = 0; i < 8; ++i)
      lights[size_t(i)] = {at(fmt::format("lights[{}].position", i)),
                           at(fmt::format("lights[{}].diffuse", i)),
                           at(fmt::format("lights[{}].specular", i))};
  }
};

}  // namespace

std::string rawUnsupported(const Scene& scene) {
  if (!scene.environment.empty()) return "it has a sky";
  for (const Material& m : scene.materials) {
    if (m.shader != "diffuse" && m.shader != "phong" && m.shader != "normalmap")
      return fmt::format("a material uses the '{}' shader", m.shader);
    if (m.planarMirror) return "it has a planar mirror";
    if (m.fur.shells > 0) return "it has fur";
  }
  return "";
}

struct RawReference::State {
  std::map<std::string, std::pair<GLuint, Uniforms>> programs;
  GLuint post = 0, white = 0, fbo[3] = {}, rb[2] = {}, tex[2] = {}, quadVao = 0, quadVbo = 0;
  GLint postPixels = -1;
  std::vector<GLuint> textures;
  struct Draw {
    RawMesh mesh;
    glm::mat4 world;
    const Material* material;
  };
  std::vector<Draw> draws;
  glm::ivec2 size;
  const Scene* scene = nullptr;

  Result<void> setUp(const Scene& scene, int msaa, const std::string& shaderDir);
  void frame();
  ~State();
};

Result<void> RawReference::State::setUp(const Scene& scene, int msaa,
                                        const std::string& shaderDir) {
  for (const Material& m : scene.materials)
    if (!programs.contains(m.shader)) {
      GLuint p = program(shaderDir, m.shader);
      GLint linked = 0;
      glGetProgramiv(p, GL_LINK_STATUS, &linked);
      if (!linked) return makeError("raw reference: {} shaders do not link", m.shader);
      programs.emplace(m.shader, std::pair{p, Uniforms(p)});
    }
  post = program(shaderDir, "post");
  postPixels = glGetUniformLocation(post, "pixels");

  for (const Texture& t : scene.textures)
    textures.push_back(texture(t.image, t.srgb, t.anisotropy, true));
  white = texture(Image8::create(1, 1, 3, 255), true, 1.0f, false);

  traverse(scene.root, [&](const Node& n, const glm::mat4& world) {
    if (n.mesh < 0) return;
    draws.push_back(
        {upload(scene.meshes[size_t(n.mesh)]), world, &scene.materials[size_t(n.material)]});
  });

  // Targets: multisampled HDR color + depth, a resolved HDR texture, the 8-bit output.
  glGenFramebuffers(3, fbo);
  glGenRenderbuffers(2, rb);
  glGenTextures(2, tex);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, msaa, GL_RGBA16F, size.x, size.y);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, msaa, GL_DEPTH24_STENCIL8, size.x, size.y);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  for (int i = 0; i < 2; ++i) {
    glBindTexture(GL_TEXTURE_2D, tex[i]);
    glTexImage2D(GL_TEXTURE_2D, 0, i == 0 ? GL_RGBA16F : GL_RGBA8, size.x, size.y, 0, GL_RGBA,
                 i == 0 ? GL_FLOAT : GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1 + i]);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[i], 0);
  }
  const float quad[] = {-1, -1, 0, 0, 1, -1, 1, 0, -1, 1, 0, 1, 1, 1, 1, 1};
  glGenVertexArrays(1, &quadVao);
  glBindVertexArray(quadVao);
  glGenBuffers(1, &quadVbo);
  glBindBuffer(GL_ARRAY_BUFFER, quadVbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 16, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<void*>(8));

  return {};
}

// One frame as a hand-written program draws it: clear, lit surfaces, resolve, post.
void RawReference::State::frame() {
  glm::mat4 viewProj =
      scene->camera.projection(float(size.x) / float(size.y)) * scene->camera.view();
  std::vector<PointLight> lights;
  for (const PointLight& l : scene->lights)
    if (l.enabled && lights.size() < 8) lights.push_back(l);
  PointLight first = lights.empty() ? PointLight{.color = glm::vec3(0.0f)} : lights[0];
  glm::vec3 eye = scene->camera.eye;
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  glViewport(0, 0, size.x, size.y);
  glClearColor(scene->background.x, scene->background.y, scene->background.z, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  for (auto& [name, entry] : programs) {
    auto& [p, u] = entry;
    glUseProgram(p);
    glUniform3fv(u.lightPos, 1, glm::value_ptr(first.position));
    glUniform3fv(u.lightColor, 1, glm::value_ptr(first.color));
    glUniform1i(u.lightCount, int(lights.size()));
    for (size_t i = 0; i < lights.size(); ++i) {
      glUniform3fv(u.lights[i][0], 1, glm::value_ptr(lights[i].position));
      glUniform3fv(u.lights[i][1], 1, glm::value_ptr(lights[i].color));
      glUniform3fv(u.lights[i][2], 1, glm::value_ptr(lights[i].specular));
    }
    glUniform3fv(u.ambient, 1, glm::value_ptr(scene->ambient));
    glUniform3fv(u.cameraPos, 1, glm::value_ptr(eye));
    glUniform4f(u.clipPlane, 0, 0, 0, 1);
    glUniform1i(u.pixels, 0);
    glUniform1i(u.normalMap, 3);
    glUniform1i(u.debugView, int(scene->debugView));
  }
  for (const Draw& d : draws) {
    const Material& m = *d.material;
    auto& [p, u] = programs.at(m.shader);
    glUseProgram(p);
    glm::mat4 transform = viewProj * d.world;
    glm::mat3 normalToWorld = glm::transpose(glm::inverse(glm::mat3(d.world)));
    glUniformMatrix4fv(u.transform, 1, GL_FALSE, glm::value_ptr(transform));
    glUniformMatrix4fv(u.toWorld, 1, GL_FALSE, glm::value_ptr(d.world));
    glUniformMatrix3fv(u.normalToWorld, 1, GL_FALSE, glm::value_ptr(normalToWorld));
    glUniform3fv(u.materialColor, 1, glm::value_ptr(m.color));
    glUniform3fv(u.specularColor, 1, glm::value_ptr(m.specular));
    glUniform1f(u.shininess, m.shininess);
    glUniform1i(u.blinnPhong, int(m.blinnPhong));
    bool mapped = m.normalMap >= 0;
    glUniform1i(u.hasNormalMap, int(mapped));
    glUniform1i(u.normalMapChannels,
                mapped ? scene->textures[size_t(m.normalMap)].image.channels : 3);
    glUniform1i(u.normalDecode, int(m.normalDecode));
    glUniform1i(u.normalGreenDown, int(m.normalGreenDown));
    glUniform1f(u.normalStrength, m.normalStrength);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, mapped ? textures[size_t(m.normalMap)] : white);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m.texture >= 0 ? textures[size_t(m.texture)] : white);
    glBindVertexArray(d.mesh.vao);
    glDrawElements(GL_TRIANGLES, d.mesh.count, GL_UNSIGNED_INT, nullptr);
  }
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
  glBlitFramebuffer(0, 0, size.x, size.y, 0, 0, size.x, size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[2]);
  glUseProgram(post);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glUniform1i(postPixels, 0);
  glBindVertexArray(quadVao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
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
  glDeleteVertexArrays(1, &quadVao);
  glDeleteBuffers(1, &quadVbo);
  glDeleteFramebuffers(3, fbo);
  glDeleteRenderbuffers(2, rb);
  glDeleteTextures(2, tex);
  for (auto& [name, entry] : programs) glDeleteProgram(entry.first);
  glDeleteProgram(post);
}

Result<std::unique_ptr<RawReference>> RawReference::create(const Scene& scene, glm::ivec2 size,
                                                           int msaa, const std::string& shaderDir) {
  if (std::string why = rawUnsupported(scene); !why.empty())
    return makeError("the raw-GL reference cannot draw this scene: {}", why);
  std::unique_ptr<RawReference> r(new RawReference);
  r->state_ = std::make_unique<State>();
  r->state_->size = size;
  r->state_->scene = &scene;
  if (auto ok = r->state_->setUp(scene, msaa, shaderDir); !ok) return ok.error();
  return r;
}

RawReference::~RawReference() = default;

void RawReference::frame() {
  state_->frame();
}

Image8 RawReference::readback() const {
  glm::ivec2 size = state_->size;
  Image8 rgba = Image8::create(size.x, size.y, 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, state_->fbo[2]);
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
    auto t0 = std::chrono::steady_clock::now();
    double c0 = threadCpuMs();
    (*raw)->frame();
    glFinish();
    if (f == 0) continue;
    times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(threadCpuMs() - c0);
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu.begin(), cpu.end());
  return RawFrames{.medianMs = times[times.size() / 2],
                   .medianCpuMs = cpu[cpu.size() / 2],
                   .image = (*raw)->readback()};
}

}  // namespace shadelab
