// Renderer: scene upload, per-view uniforms, and the opaque, sky and post passes.
#include "raster/renderer.h"

#include <algorithm>
#include <array>
#include <span>

#include <fmt/format.h>
#include <glm/matrix.hpp>

namespace shadelab {

namespace {

const Material kDefaultMaterial{};

struct LightUniformNames {
  std::string position, diffuse, specular;
};
const std::array<LightUniformNames, kMaxLights>& lightUniformNames() {
  static const auto names = [] {
    std::array<LightUniformNames, kMaxLights> n;
    for (int i = 0; i < kMaxLights; ++i)
      n[size_t(i)] = {fmt::format("lights[{}].position", i), fmt::format("lights[{}].diffuse", i),
                      fmt::format("lights[{}].specular", i)};
    return n;
  }();
  return names;
}

}  // namespace

GpuMesh GpuMesh::create(const Mesh& mesh) {
  GpuMesh g;
  g.vao = VertexArray::create();
  g.positions = Buffer::create({.data = bytesOf(mesh.positions)});
  g.vao.setAttribute(0, g.positions, 3);
  g.normals = Buffer::create({.data = bytesOf(mesh.normals)});
  g.vao.setAttribute(1, g.normals, 3);
  g.uvs = Buffer::create({.data = bytesOf(mesh.uvs)});
  g.vao.setAttribute(2, g.uvs, 2);
  if (!mesh.tangents.empty()) {
    g.tangents = Buffer::create({.data = bytesOf(mesh.tangents)});
    g.vao.setAttribute(3, g.tangents, 4);
  }
  g.indices = Buffer::create({.target = GL_ELEMENT_ARRAY_BUFFER, .data = bytesOf(mesh.indices)});
  g.vao.setIndices(g.indices);
  g.indexCount = GLsizei(mesh.indices.size());
  return g;
}

void GpuMesh::draw() const {
  vao.bind();
  glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void GpuMesh::drawInstanced(int instances) const {
  vao.bind();
  glDrawElementsInstanced(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr, instances);
  glBindVertexArray(0);
}

Result<Renderer> Renderer::create(const RendererDesc& desc) {
  Renderer r;
  r.desc_ = desc;
  auto hdr =
      Framebuffer::create({.width = desc.width, .height = desc.height, .samples = desc.msaa});
  if (!hdr) return hdr.error();
  r.hdr_ = std::move(*hdr);
  if (desc.msaa > 1) {
    auto resolved =
        Framebuffer::create({.width = desc.width, .height = desc.height, .depthStencil = false});
    if (!resolved) return resolved.error();
    r.resolved_ = std::move(*resolved);
  }
  auto output = Framebuffer::create(
      {.width = desc.width, .height = desc.height, .colorFormat = GL_RGBA8, .depthStencil = false});
  if (!output) return output.error();
  r.output_ = std::move(*output);
  auto programs = r.loadPrograms({"post", "sky"});
  if (!programs) return programs.error();
  r.post_ = std::move(programs->at("post"));
  r.sky_ = std::move(programs->at("sky"));
  r.quad_ = ScreenQuad::create();
  Image8 white = Image8::create(1, 1, 3, 255);
  r.white_ = Texture2D::create({.image = &white, .mipmaps = false});
  ImageF black = ImageF::create(1, 1, 3, 0.0f);
  r.black_ = Cubemap::create({.faces = {&black, &black, &black, &black, &black, &black}});
  // Reflections cross cube faces at every angle: filter across their edges.
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  return r;
}

Result<Program> Renderer::loadProgram(const std::string& shader) const {
  return Program::create(
      {.shaderDir = desc_.shaderDir, .vertex = shader + ".vert", .fragment = shader + ".frag"});
}

Result<std::map<std::string, Program>> Renderer::loadPrograms(
    const std::vector<std::string>& shaders) const {
  std::map<std::string, Program> programs;
  for (const std::string& shader : shaders) {
    if (programs.count(shader)) continue;
    auto program = loadProgram(shader);
    if (!program) return program.error();
    programs.emplace(shader, std::move(*program));
  }
  return programs;
}

Result<void> Renderer::upload(const Scene& scene) {
  if (scene.lights.size() > size_t(kMaxLights))
    return makeError("the scene has {} lights; the rasterizer draws at most {}",
                     scene.lights.size(), kMaxLights);
  // Mirrors need flat meshes; find their planes before anything changes.
  std::vector<Plane> planes(scene.meshes.size());
  int mirrors = 0;
  std::string failure;
  traverse(scene.root, [&](const Node& node, const glm::mat4&) {
    if (node.mesh < 0 || node.material < 0 || !failure.empty()) return;
    if (!scene.materials[size_t(node.material)].planarMirror) return;
    ++mirrors;
    auto plane = meshPlane(scene.meshes[size_t(node.mesh)]);
    if (!plane)
      failure = fmt::format("node '{}': {}", node.name, plane.error().message);
    else
      planes[size_t(node.mesh)] = *plane;
  });
  if (!failure.empty()) return makeError("{}", failure);
  if (mirrors > 255)
    return makeError("the scene has {} planar mirrors; the stencil buffer tells 255 apart",
                     mirrors);
  if (mirrors > 0 && scene.mirrorMethod == MirrorMethod::Texture)
    if (auto r = ensureReflectionTarget(); !r) return r.error();

  // Nodes without a material draw with the default one.
  std::vector<std::string> shaders = {kDefaultMaterial.shader};
  for (const Material& m : scene.materials) shaders.push_back(m.shader);
  auto programs = loadPrograms(shaders);
  if (!programs) return programs.error();
  programs_ = std::move(*programs);
  meshes_.clear();
  for (const Mesh& mesh : scene.meshes) meshes_.push_back(GpuMesh::create(mesh));
  meshPlanes_ = std::move(planes);
  textures_.clear();
  for (const Texture& t : scene.textures)
    textures_.push_back(
        Texture2D::create({.image = &t.image, .srgb = t.srgb, .anisotropy = t.anisotropy}));
  hasEnvironment_ = !scene.environment.empty();
  environment_ = Cubemap();
  if (hasEnvironment_) {
    std::array<const ImageF*, 6> faces;
    for (size_t f = 0; f < 6; ++f) faces[f] = &scene.environment.faces[f];
    environment_ = Cubemap::create({.faces = faces});
  }
  return {};
}

Result<void> Renderer::ensureReflectionTarget() {
  if (reflection_.id()) return {};
  if (desc_.msaa > 1) {
    auto msaa =
        Framebuffer::create({.width = desc_.width, .height = desc_.height, .samples = desc_.msaa});
    if (!msaa) return msaa.error();
    reflectionMsaa_ = std::move(*msaa);
  }
  auto target = Framebuffer::create(
      {.width = desc_.width, .height = desc_.height, .depthStencil = desc_.msaa == 1});
  if (!target) return target.error();
  reflection_ = std::move(*target);
  return {};
}

Result<void> Renderer::reloadShaders() {
  std::vector<std::string> shaders = {"post", "sky"};
  for (const auto& [shader, program] : programs_) shaders.push_back(shader);
  auto programs = loadPrograms(shaders);
  if (!programs) return programs.error();
  post_ = std::move(programs->at("post"));
  sky_ = std::move(programs->at("sky"));
  programs->erase("post");
  programs->erase("sky");
  programs_ = std::move(*programs);
  return {};
}

std::vector<std::string> Renderer::shaderFiles() const {
  std::vector<std::string> files;
  auto add = [&](const Program& p) {
    for (const std::string& f : p.files())
      if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  };
  add(post_);
  add(sky_);
  for (const auto& [name, program] : programs_) add(program);
  return files;
}

std::vector<Renderer::Drawable> Renderer::collect(const Scene& scene) const {
  std::vector<Drawable> drawables;
  traverse(scene.root, [&](const Node& node, const glm::mat4& world) {
    if (node.mesh < 0) return;
    assert(size_t(node.mesh) < meshes_.size() && "upload() the scene before render()");
    const Material* m =
        node.material >= 0 ? &scene.materials[size_t(node.material)] : &kDefaultMaterial;
    Drawable d{.node = &node,
               .world = world,
               .material = m,
               .mirror = m->planarMirror,
               .fur = m->fur.shells > 0};
    if (d.mirror) d.plane = transformPlane(meshPlanes_[size_t(node.mesh)], world);
    drawables.push_back(d);
  });
  return drawables;
}

void Renderer::render(const Scene& scene) {
  RenderView direct{.view = scene.camera.view(),
                    .projection = scene.camera.projection(float(desc_.width) / float(desc_.height)),
                    .eye = scene.camera.eye};
  std::vector<Drawable> drawables = collect(scene);
  stats_ = {};
  hdr_.bind();
  glClearColor(scene.background.x, scene.background.y, scene.background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  // Newell's teapot is open (lid gap, spout), so nothing is culled: the shaders light back faces
  // with the flipped normal.
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  (hasEnvironment_ ? environment_ : black_).bind(kUnitEnvironment);
  white_.bind(kUnitReflection);
  passMirrors(scene, direct, drawables);
  setViewUniforms(scene, direct);
  drawWorld(scene, direct, drawables);
  glDisable(GL_DEPTH_TEST);
  if (desc_.msaa > 1) hdr_.resolveTo(resolved_);
  passPost();
}

// Per view: lights (the enabled ones, mirrored with the world), camera, clip plane, samplers.
void Renderer::setViewUniforms(const Scene& scene, const RenderView& view) {
  std::vector<PointLight> lights;
  for (const PointLight& l : scene.lights)
    if (l.enabled && lights.size() < size_t(kMaxLights)) {
      lights.push_back(l);
      lights.back().position = glm::vec3(view.mirror * glm::vec4(l.position, 1.0f));
    }
  // Slide 27's single light: the first one that is on (or a black one).
  PointLight first = lights.empty() ? PointLight{.color = glm::vec3(0.0f)} : lights[0];
  const auto& names = lightUniformNames();
  for (auto& [name, program] : programs_) {
    program.bind();
    program.set("lightPos", first.position);
    program.set("lightColor", first.color);
    program.set("lightCount", int(lights.size()));
    for (size_t i = 0; i < lights.size(); ++i) {
      program.set(names[i].position, lights[i].position);
      program.set(names[i].diffuse, lights[i].color);
      program.set(names[i].specular, lights[i].specular);
    }
    program.set("ambient", scene.ambient);
    program.set("cameraPos", view.eye);
    program.set("clipPlane", view.clipPlane);
    program.set("viewportSize", glm::vec2(desc_.width, desc_.height));
    program.set("environmentIntensity", hasEnvironment_ ? scene.environment.intensity : 0.0f);
    program.set("environmentSize", float(hasEnvironment_ ? environment_.size() : 1));
    program.set("pixels", kUnitTexture);
    program.set("environment", kUnitEnvironment);
    program.set("reflection", kUnitReflection);
    program.set("normalMap", kUnitNormalMap);
    program.set("strands", kUnitStrands);
    program.set("debugView", int(scene.debugView));
  }
}

void Renderer::drawWorld(const Scene& scene, const RenderView& view,
                         const std::vector<Drawable>& drawables) {
  passOpaque(view, drawables);
  passSky(scene, view);
  passFur(scene, view, drawables);
}

// Opaque geometry in linear HDR. In the direct view the mirrors are skipped (passMirrors drew
// them); in a mirror's view every other mirror is an opaque surface.
void Renderer::passOpaque(const RenderView& view, const std::vector<Drawable>& drawables) {
  bool reflected = view.skipNode >= 0;
  for (size_t i = 0; i < drawables.size(); ++i) {
    if (int(i) == view.skipNode || (drawables[i].mirror && !reflected) || drawables[i].fur)
      continue;
    draw(drawables[i], view, 2);
  }
}

// mirrorMode (shaders/mirror.frag): 0 = surface over the stencil reflection, 1 = surface mixed
// with the reflection texture, 2 = the surface alone.
void Renderer::draw(const Drawable& d, const RenderView& view, int mirrorMode) {
  const Material& material = *d.material;
  auto it = programs_.find(material.shader);
  assert(it != programs_.end() && "upload() the scene after changing its materials");
  Program& program = it->second;
  program.bind();
  glm::mat4 world = view.mirror * d.world;
  program.set("transform", view.projection * view.view * world);
  program.set("toWorld", world);
  program.set("normalToWorld", glm::transpose(glm::inverse(glm::mat3(world))));
  program.set("mirrorMode", mirrorMode);
  setMaterialUniforms(program, material);
  meshes_[size_t(d.node->mesh)].draw();
  count(meshes_[size_t(d.node->mesh)]);
}

void Renderer::count(const GpuMesh& mesh, int instances) {
  ++stats_.drawCalls;
  stats_.triangles += uint64_t(mesh.indexCount / 3) * uint64_t(instances);
}

void Renderer::setMaterialUniforms(Program& program, const Material& material) {
  program.set("materialColor", material.color);
  program.set("specularColor", material.specular);
  program.set("shininess", material.shininess);
  program.set("blinnPhong", int(material.blinnPhong));
  program.set("reflectivity", material.reflectivity);
  program.set("fresnel", int(material.fresnel));
  program.set("transmission", material.transmission);
  program.set("ior", material.ior);
  program.set("glossiness", material.glossiness);
  assert(material.texture < int(textures_.size()));
  (material.texture >= 0 ? textures_[size_t(material.texture)] : white_).bind(kUnitTexture);
  assert(material.normalMap < int(textures_.size()));
  bool mapped = material.normalMap >= 0;
  const Texture2D& normalMap = mapped ? textures_[size_t(material.normalMap)] : white_;
  normalMap.bind(kUnitNormalMap);
  program.set("hasNormalMap", int(mapped));
  program.set("normalMapChannels", normalMap.channels());
  program.set("normalDecode", int(material.normalDecode));
  program.set("normalGreenDown", int(material.normalGreenDown));
  program.set("normalStrength", material.normalStrength);
}

// Shell fur (slides 54-60), after the sky so the strands blend over it: each fur node's shells,
// inner to outer, blended, shell i drawn with the node's pose i / lagShells steps ago.
void Renderer::passFur(const Scene& scene, const RenderView& view,
                       const std::vector<Drawable>& drawables) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (size_t i = 0; i < drawables.size(); ++i) {
    const Drawable& d = drawables[i];
    if (!d.fur || int(i) == view.skipNode) continue;
    const Material& material = *d.material;
    const Fur& fur = material.fur;
    Program& program = programs_.find(material.shader)->second;
    program.bind();
    // The lecture's ring of previous matrices; steps it does not hold repeat the oldest it has.
    std::array<glm::mat4, kFurHistory> past;
    auto it = scene.pastWorlds.find(d.node->name);
    for (size_t k = 0; k < past.size(); ++k) {
      bool known = it != scene.pastWorlds.end() && !it->second.empty();
      glm::mat4 world = !known ? d.world : it->second[std::min(k, it->second.size() - 1)];
      past[k] = view.mirror * world;
    }
    program.set("viewProj", view.projection * view.view);
    program.set("pastToWorld", std::span<const glm::mat4>(past));
    program.set("shellOffset", fur.length / float(fur.shells));
    program.set("shellCount", fur.shells);
    program.set("lagShells", std::max(1, fur.lagShells));
    program.set("furGravity", fur.gravity);
    program.set("strandScale", fur.strandScale);
    program.set("rootShade", fur.rootShade);
    setMaterialUniforms(program, material);
    (fur.strands >= 0 ? textures_[size_t(fur.strands)] : white_).bind(kUnitStrands);
    const GpuMesh& mesh = meshes_[size_t(d.node->mesh)];
    auto drawShells = [&](int first, int n) {
      if (n <= 0) return;
      if (desc_.furInstancing) {
        program.set("shellBase", first);
        mesh.drawInstanced(n);
        count(mesh, n);
        return;
      }
      for (int shell = first; shell < first + n; ++shell) {
        program.set("shellBase", shell);
        mesh.draw();
        count(mesh);
      }
    };
    if (desc_.furCullBackShells) {
      drawShells(0, 1);  // the skin, both sides (the teapot is open)
      glEnable(GL_CULL_FACE);
      drawShells(1, fur.shells - 1);
      glDisable(GL_CULL_FACE);
    } else {
      drawShells(0, fur.shells);
    }
  }
  glDisable(GL_BLEND);
}

// The sky where nothing was drawn: a screen quad at the far plane, each pixel looking up its
// view direction (mirrored in a mirror's view).
void Renderer::passSky(const Scene& scene, const RenderView& view) {
  if (!hasEnvironment_) return;
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  sky_.bind();
  glm::mat4 rotation = glm::mat4(glm::mat3(view.view * view.mirror));
  sky_.set("skyTransform", glm::inverse(view.projection * rotation));
  sky_.set("environmentIntensity", scene.environment.intensity);
  sky_.set("environment", kUnitEnvironment);
  quad_.draw();
  stats_.drawCalls += 1;
  stats_.triangles += 2;
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

// Resolved linear HDR -> output: clamp and sRGB-encode (shaders/post.frag).
void Renderer::passPost() {
  output_.bind();
  post_.bind();
  (desc_.msaa > 1 ? resolved_ : hdr_).colorTexture().bind(0);
  post_.set("pixels", 0);
  quad_.draw();
  stats_.drawCalls += 1;
  stats_.triangles += 2;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image8 Renderer::readback() const {
  return convertChannels(output_.readPixels(), 3);
}

ImageF Renderer::readbackLinear() const {
  return (desc_.msaa > 1 ? resolved_ : hdr_).readPixelsLinear();
}

}  // namespace shadelab
