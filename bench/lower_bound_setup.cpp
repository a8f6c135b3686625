// A lower-bound program made for a scene (bench/lower_bound.h): its programs, one per material
// and view, its meshes, textures and targets.
#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "bench/lower_bound_state.h"

namespace shadelab {

namespace {

using namespace lower_bound;

const Material kNoMaterial{};

}  // namespace

Result<void> LowerBound::State::setUp() {
  for (const Light& l : scene->lights) lights += l.enabled;
  for (const Texture& t : scene->textures) textures.push_back(uploadTexture(t));
  // Without anisotropy: on a 1x1 texture (untextured materials) llvmpipe's anisotropic path
  // made the diffuse floor several times slower.
  Texture whiteTexture{.image = Image8::create(1, 1, 3, 255), .anisotropy = 1.0f};
  white = uploadTexture(whiteTexture);
  traverse(scene->root, [&](const Node& n, const glm::mat4&) {
    if (n.mesh >= 0 && n.material >= 0 &&
        scene->materials[size_t(n.material)].technique == Technique::PlanarMirror)
      mirrorMaterial = &scene->materials[size_t(n.material)];
  });
  if (auto r = setUpSky(); !r) return r;
  std::string failure;
  traverse(scene->root, [&](const Node& n, const glm::mat4&) {
    if (n.mesh >= 0) addDraw(n, failure);
  });
  if (!failure.empty()) return makeError("floor: a generated shader fails: {}", failure);
  return createTargets();
}

// The sky's programs, direct and (with a mirror) reflected.
Result<void> LowerBound::State::setUpSky() {
  if (!scene->environment.empty()) {
    sky = uploadSky(scene->environment);
    skySize = float(scene->environment.faces[0].width);
    std::string log;
    auto skyFor = [&](bool reflected) {
      std::string head = "#version 330 core\n";
      if (reflected) head += "#define REFLECTED\n" + reflectanceMacro(*mirrorMaterial);
      GLuint p = compile(kSkyVertex, head + kSkyFragment, log);
      glUseProgram(p);
      glUniform1i(glGetUniformLocation(p, "sky"), 1);
      glUniform1f(glGetUniformLocation(p, "skyIntensity"), scene->environment.intensity);
      return p;
    };
    skyProgram = skyFor(false);
    skyFromClip = glGetUniformLocation(skyProgram, "skyFromClip");
    if (mirrorMaterial) {
      skyReflected = skyFor(true);
      skyReflectedFromClip = glGetUniformLocation(skyReflected, "skyFromClip");
      skyMirrorNormal = glGetUniformLocation(skyReflected, "mirrorNormal");
    }
    if (!log.empty()) return makeError("floor: the sky's shaders: {}", log);
    glGenVertexArrays(1, &emptyVao);
  }
  return {};
}

// The program for material m in `variant`, made on first use; a compile error into `failure`.
size_t LowerBound::State::programFor(const Material* m, Variant variant, std::string& failure) {
  auto key = std::pair{m, variant};
  if (auto it = programOf.find(key); it != programOf.end()) return it->second;
  int channels = m->normalMap >= 0 ? scene->textures[size_t(m->normalMap)].image.channels : 3;
  std::string log;
  sceneW = isSceneW(*m);
  bool fur = m->technique == Technique::Fur;
  std::string fragment =
      sceneW ? sceneWFragment(*m)
      : fur  ? furFragment(*m, lights)
             : fragmentSource(*m, lights, channels, skySize, variant, mirrorMaterial);
  std::string vertex = fur ? furVertex(*m) : kVertex;
  if (variant == Variant::Reflected) vertex.insert(vertex.find('\n') + 1, "#define CLIP\n");
  Program p{.id = compile(vertex, fragment, log)};
  if (!log.empty()) failure = log;
  for (auto [location, name] : {std::pair{&p.clip, "clip"},
                                {&p.world, "world"},
                                {&p.normalWorld, "normalWorld"},
                                {&p.eye, "eye"},
                                {&p.ambient, "ambient"},
                                {&p.lightPos, "lightPos"},
                                {&p.lightColor, "lightColor"},
                                {&p.lightSpecular, "lightSpecular"},
                                {&p.clipPlane, "clipPlane"},
                                {&p.mirrorNormal, "mirrorNormal"},
                                {&p.pastToWorld, "pastToWorld"},
                                {&p.shellBase, "shellBase"}})
    *location = glGetUniformLocation(p.id, name);
  glUseProgram(p.id);
  glUniform1i(glGetUniformLocation(p.id, "albedoMap"), 0);
  glUniform1i(glGetUniformLocation(p.id, "normalMap"), 2);
  glUniform1i(glGetUniformLocation(p.id, "strands"), 3);
  glUniform1i(glGetUniformLocation(p.id, "sky"), 1);
  glUniform1f(glGetUniformLocation(p.id, "skyIntensity"), scene->environment.intensity);
  programOf[key] = programs.size();
  programs.push_back(p);
  return programs.size() - 1;
}

// Node n's draw: its programs (direct and in the mirror), its mesh in buffers.
void LowerBound::State::addDraw(const Node& n, std::string& failure) {
  const Material* m = n.material >= 0 ? &scene->materials[size_t(n.material)] : &kNoMaterial;
  bool isMirror = m->technique == Technique::PlanarMirror;
  size_t direct = programFor(m, isMirror ? Variant::MirrorOver : Variant::Direct, failure);
  size_t reflected = isMirror         ? programFor(m, Variant::MirrorAlone, failure)
                     : mirrorMaterial ? programFor(m, Variant::Reflected, failure)
                                      : direct;
  const Mesh& mesh = scene->meshes[size_t(n.mesh)];
  Draw d{.node = &n,
         .material = m,
         .program = direct,
         .reflected = reflected,
         .fur = m->technique == Technique::Fur,
         .shells = std::max(1, m->fur.shells),
         .mirror = isMirror};
  if (isMirror) {
    auto plane = meshPlane(mesh);
    if (!plane) failure = plane.error().message;
    if (plane) d.plane = *plane;
  }
  glGenVertexArrays(1, &d.vao);
  glBindVertexArray(d.vao);
  glGenBuffers(5, d.buffers);
  auto attribute = [&](int i, const void* data, size_t bytes, int components) {
    glBindBuffer(GL_ARRAY_BUFFER, d.buffers[i]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(GLuint(i));
    glVertexAttribPointer(GLuint(i), components, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  attribute(0, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3), 3);
  attribute(1, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3), 3);
  attribute(2, mesh.uvs.data(), mesh.uvs.size() * sizeof(glm::vec2), 2);
  if (m->technique == Technique::NormalMap && !mesh.tangents.empty())
    attribute(3, mesh.tangents.data(), mesh.tangents.size() * sizeof(glm::vec4), 4);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.buffers[4]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(),
               GL_STATIC_DRAW);
  d.count = GLsizei(mesh.indices.size());
  glBindVertexArray(0);
  draws.push_back(d);
}

Result<void> LowerBound::State::createTargets() {
  // The target: sRGB8 color (multisampled, and then a single-sampled one to resolve into) and
  // 24-bit depth.
  glGenFramebuffers(2, fbo);
  glGenRenderbuffers(3, rb);
  furLate =
      msaa > 1 && std::any_of(draws.begin(), draws.end(), [](const Draw& d) { return d.fur; });
  glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  auto storage = [&](GLenum format) {
    if (msaa > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, msaa, format, size.x, size.y);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, format, size.x, size.y);
  };
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  GLenum colorFormat = sceneW ? GLenum(GL_RGBA8) : GLenum(GL_SRGB8_ALPHA8);
  floatTarget = mirrorMaterial != nullptr;
  storage(floatTarget ? GLenum(GL_RGBA16F) : colorFormat);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  // Stencil only for a mirror (marking its pixels).
  storage(mirrorMaterial ? GLenum(GL_DEPTH24_STENCIL8) : GLenum(GL_DEPTH_COMPONENT24));
  glFramebufferRenderbuffer(GL_FRAMEBUFFER,
                            mirrorMaterial ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                            GL_RENDERBUFFER, rb[1]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return makeError("floor: the {}x{} target ({} samples) is incomplete", size.x, size.y, msaa);
  if (msaa > 1 || floatTarget) {
    glGenTextures(1, &resolved);
    glBindTexture(GL_TEXTURE_2D, resolved);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(colorFormat), size.x, size.y, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolved, 0);
    if (furLate) {  // the shells are depth-tested against the resolved depth
      glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.x, size.y);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[2]);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      return makeError("floor: the {}x{} resolve target is incomplete", size.x, size.y);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return {};
}

}  // namespace shadelab
