// Raw GL for the `diffuse` scene: what a hand-written program would do, to hold the framework's
// frame time against (`shadelab bench --vs-raw`).
#include "raw_reference.h"

#include "base/image.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <vector>

#include <epoxy/gl.h>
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

// The shaders' one include (#include "common/color.glsl"), pasted in.
std::string source(const std::string& dir, const std::string& file) {
  std::string text = readAll(dir + "/" + file);
  size_t at = text.find("#include \"");
  if (at != std::string::npos) {
    size_t end = text.find('"', at + 10);
    std::string name = text.substr(at + 10, end - at - 10);
    text.replace(at, end + 1 - at, readAll(dir + "/" + name));
  }
  return text;
}

GLuint program(const std::string& dir, const std::string& name) {
  GLuint p = glCreateProgram();
  for (auto [type, ext] :
       {std::pair{GL_VERTEX_SHADER, ".vert"}, std::pair{GL_FRAGMENT_SHADER, ".frag"}}) {
    std::string text = source(dir, name + ext);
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
  GLuint vao = 0, buffers[4] = {};
  GLsizei count = 0;
};

RawMesh upload(const Mesh& m) {
  RawMesh r;
  glGenVertexArrays(1, &r.vao);
  glBindVertexArray(r.vao);
  glGenBuffers(4, r.buffers);
  auto attribute = [&](int i, const void* data, size_t bytes, int size) {
    glBindBuffer(GL_ARRAY_BUFFER, r.buffers[i]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(GLuint(i));
    glVertexAttribPointer(GLuint(i), size, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  attribute(0, m.positions.data(), m.positions.size() * sizeof(glm::vec3), 3);
  attribute(1, m.normals.data(), m.normals.size() * sizeof(glm::vec3), 3);
  attribute(2, m.uvs.data(), m.uvs.size() * sizeof(glm::vec2), 2);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r.buffers[3]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(),
               GL_STATIC_DRAW);
  r.count = GLsizei(m.indices.size());
  glBindVertexArray(0);
  return r;
}

GLuint texture(const Texture* t) {
  GLuint id;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  Image8 level = t ? convertChannels(t->image, 3) : Image8::create(1, 1, 3, 255);
  int levels = 0;
  for (;; ++levels) {  // the same CPU mipmaps the framework makes
    glTexImage2D(GL_TEXTURE_2D, levels, GL_SRGB8, level.width, level.height, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, level.pixels.data());
    if (level.width == 1 && level.height == 1) break;
    level = halve(level, true);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  levels ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (levels) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 8.0f);  // as Texture2D
  return id;
}

}  // namespace

Result<RawFrames> rawDiffuseFrames(const Scene& scene, glm::ivec2 size, int msaa, int frames,
                                   const std::string& shaderDir) {
  GLuint diffuse = program(shaderDir, "diffuse"), post = program(shaderDir, "post");
  GLint linked = 0;
  glGetProgramiv(diffuse, GL_LINK_STATUS, &linked);
  if (!linked) return makeError("raw reference: diffuse shaders do not link");

  struct Draw {
    RawMesh mesh;
    glm::mat4 world;
    glm::vec3 color;
    GLuint texture;
  };
  std::vector<Draw> draws;
  traverse(scene.root, [&](const Node& n, const glm::mat4& world) {
    if (n.mesh < 0) return;
    const Material& m = scene.materials[size_t(n.material)];
    draws.push_back({upload(scene.meshes[size_t(n.mesh)]), world, m.color,
                     texture(m.texture >= 0 ? &scene.textures[size_t(m.texture)] : nullptr)});
  });

  // Targets: multisampled HDR color + depth, a resolved HDR texture, the 8-bit output.
  GLuint fbo[3], rb[2], tex[2];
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
  GLuint quadVao, quadVbo;
  glGenVertexArrays(1, &quadVao);
  glBindVertexArray(quadVao);
  glGenBuffers(1, &quadVbo);
  glBindBuffer(GL_ARRAY_BUFFER, quadVbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 16, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<void*>(8));

  glm::mat4 viewProj = scene.camera.projection(float(size.x) / float(size.y)) * scene.camera.view();
  const PointLight& light = scene.lights.at(0);
  auto loc = [](GLuint p, const char* n) { return glGetUniformLocation(p, n); };
  std::vector<double> times;
  for (int f = 0; f <= frames; ++f) {  // frame 0 warms up (shader compilation)
    auto t0 = std::chrono::steady_clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
    glViewport(0, 0, size.x, size.y);
    glClearColor(scene.background.x, scene.background.y, scene.background.z, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(diffuse);
    glUniform3fv(loc(diffuse, "lightPos"), 1, glm::value_ptr(light.position));
    glUniform3fv(loc(diffuse, "lightColor"), 1, glm::value_ptr(light.color));
    glUniform4f(loc(diffuse, "clipPlane"), 0, 0, 0, 1);
    glUniform1i(loc(diffuse, "pixels"), 0);
    for (const Draw& d : draws) {
      glm::mat4 transform = viewProj * d.world;
      glm::mat3 normalToWorld = glm::transpose(glm::inverse(glm::mat3(d.world)));
      glUniformMatrix4fv(loc(diffuse, "transform"), 1, GL_FALSE, glm::value_ptr(transform));
      glUniformMatrix4fv(loc(diffuse, "toWorld"), 1, GL_FALSE, glm::value_ptr(d.world));
      glUniformMatrix3fv(loc(diffuse, "normalToWorld"), 1, GL_FALSE, glm::value_ptr(normalToWorld));
      glUniform3fv(loc(diffuse, "materialColor"), 1, glm::value_ptr(d.color));
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, d.texture);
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
    glUniform1i(loc(post, "pixels"), 0);
    glBindVertexArray(quadVao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glFinish();
    if (f > 0)
      times.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  RawFrames result;
  Image8 rgba = Image8::create(size.x, size.y, 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[2]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, rgba.pixels.data());
  flipVertical(rgba);
  result.image = convertChannels(rgba, 3);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (Draw& d : draws) {
    glDeleteVertexArrays(1, &d.mesh.vao);
    glDeleteBuffers(4, d.mesh.buffers);
    glDeleteTextures(1, &d.texture);
  }
  glDeleteVertexArrays(1, &quadVao);
  glDeleteBuffers(1, &quadVbo);
  glDeleteFramebuffers(3, fbo);
  glDeleteRenderbuffers(2, rb);
  glDeleteTextures(2, tex);
  glDeleteProgram(diffuse);
  glDeleteProgram(post);
  std::sort(times.begin(), times.end());
  result.medianMs = times[times.size() / 2];
  return result;
}

}  // namespace shadelab
