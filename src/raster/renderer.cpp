// Renderer: scene upload and the frame's passes.
#include "raster/renderer.h"

#include <glm/matrix.hpp>

namespace shadelab {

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
  auto post = r.loadProgram("post");
  if (!post) return post.error();
  r.post_ = std::move(*post);
  r.quad_ = ScreenQuad::create();
  Image8 white = Image8::create(1, 1, 3, 255);
  r.white_ = Texture2D::create({.image = &white, .mipmaps = false});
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
  // Nodes without a material draw with the default one.
  std::vector<std::string> shaders = {Material{}.shader};
  for (const Material& m : scene.materials) shaders.push_back(m.shader);
  auto programs = loadPrograms(shaders);
  if (!programs) return programs.error();
  programs_ = std::move(*programs);
  meshes_.clear();
  for (const Mesh& mesh : scene.meshes) meshes_.push_back(GpuMesh::create(mesh));
  textures_.clear();
  for (const Texture& t : scene.textures)
    textures_.push_back(Texture2D::create({.image = &t.image, .srgb = t.srgb}));
  return {};
}

Result<void> Renderer::reloadShaders() {
  std::vector<std::string> shaders = {"post"};
  for (const auto& [shader, program] : programs_) shaders.push_back(shader);
  auto programs = loadPrograms(shaders);
  if (!programs) return programs.error();
  post_ = std::move(programs->at("post"));
  programs->erase("post");
  programs_ = std::move(*programs);
  return {};
}

void Renderer::render(const Scene& scene) {
  passOpaque(scene);
  if (desc_.msaa > 1) hdr_.resolveTo(resolved_);
  passPost();
}

// Opaque geometry in linear HDR. Newell's teapot is open (lid gap, spout), so nothing is culled:
// the shaders light back faces with the flipped normal.
void Renderer::passOpaque(const Scene& scene) {
  hdr_.bind();
  glClearColor(scene.background.x, scene.background.y, scene.background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glm::mat4 viewProj =
      scene.camera.projection(float(desc_.width) / float(desc_.height)) * scene.camera.view();

  // The lecture's single world-space light: the first one that is on (or a black one).
  PointLight light{.color = glm::vec3(0.0f)};
  for (const PointLight& l : scene.lights)
    if (l.enabled) {
      light = l;
      break;
    }
  for (auto& [name, program] : programs_) {
    program.bind();
    program.set("lightPos", light.position);
    program.set("lightColor", light.color);
    program.set("cameraPos", scene.camera.eye);
  }
  traverse(scene.root, [&](const Node& node, const glm::mat4& world) {
    drawNode(scene, node, world, viewProj);
  });
  glDisable(GL_DEPTH_TEST);
}

void Renderer::drawNode(const Scene& scene, const Node& node, const glm::mat4& world,
                        const glm::mat4& viewProj) {
  if (node.mesh < 0) return;
  assert(size_t(node.mesh) < meshes_.size() && "upload() the scene before render()");
  const Material& material =
      node.material >= 0 ? scene.materials[size_t(node.material)] : Material{};
  auto it = programs_.find(material.shader);
  assert(it != programs_.end() && "upload() the scene after changing its materials");
  Program& program = it->second;
  program.bind();
  program.set("transform", viewProj * world);
  program.set("toWorld", world);
  program.set("normalToWorld", glm::transpose(glm::inverse(glm::mat3(world))));
  program.set("materialColor", material.color);
  assert(material.texture < int(textures_.size()));
  const Texture2D& texture = material.texture >= 0 ? textures_[size_t(material.texture)] : white_;
  texture.bind(0);
  program.set("pixels", 0);
  meshes_[size_t(node.mesh)].draw();
}

// Resolved linear HDR -> output: clamp and sRGB-encode (shaders/post.frag).
void Renderer::passPost() {
  output_.bind();
  post_.bind();
  (desc_.msaa > 1 ? resolved_ : hdr_).colorTexture().bind(0);
  post_.set("pixels", 0);
  quad_.draw();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image8 Renderer::readback() const {
  return convertChannels(output_.readPixels(), 3);
}

}  // namespace shadelab
