// SceneGpu: the blocks and default textures, the scene's data uploaded, its drawables collected,
// and the per-frame blocks (view, lights, materials).
#include "raster/scene_gpu.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <glm/matrix.hpp>

namespace shadelab {

SceneGpu SceneGpu::create(const RendererDesc& desc) {
  SceneGpu g;
  g.desc_ = desc;
  g.viewBlock_ = Buffer::create({.target = GL_UNIFORM_BUFFER, .data = bytesOfValue(ViewBlock{})});
  g.lightsBlock_ =
      Buffer::create({.target = GL_UNIFORM_BUFFER, .data = bytesOfValue(LightsBlock{})});
  g.materialBlocks_ = Buffer::create({.target = GL_UNIFORM_BUFFER});
  size_t align = uniformOffsetAlignment();
  g.materialStride_ = (sizeof(MaterialBlock) + align - 1) / align * align;
  Image8 white = Image8::create(1, 1, 3, 255);
  g.white_ = Texture2D::create({.image = &white, .mipmaps = false});
  ImageF black = ImageF::create(1, 1, 3, 0.0f);
  g.black_ = Cubemap::create({.faces = {&black, &black, &black, &black, &black, &black}});
  return g;
}

Result<void> SceneGpu::loadScene(const Scene& scene) {
  // Nodes without a material draw with the default one.
  uploadFeatures_ = frameFeatures(scene);
  auto programs = loadPrograms(sceneProgramFiles(scene, uploadFeatures_));
  if (!programs) return programs.error();
  programs_ = std::move(*programs);
  return resolveSceneFeeds(scene);
}

std::vector<ProgramFiles> SceneGpu::loadedFiles() const {
  std::vector<ProgramFiles> files;
  for (const auto& [f, program] : programs_) files.push_back(f);
  return files;
}

std::vector<std::string> SceneGpu::shaderFiles() const {
  std::vector<std::string> files;
  for (const auto& [name, program] : programs_)
    for (const std::string& f : program.files()) files.push_back(f);
  return files;
}

void SceneGpu::uploadData(const Scene& scene, std::vector<Plane> meshPlanes) {
  meshPlanes_ = std::move(meshPlanes);
  meshes_.clear();
  meshBounds_.clear();
  for (const Mesh& mesh : scene.meshes) {
    meshes_.push_back(GpuMesh::create(mesh));
    meshBounds_.push_back(computeBounds(mesh));
  }
  textures_.clear();
  for (const Texture& t : scene.textures)
    textures_.push_back(Texture2D::create(
        {.image = &t.image, .srgb = t.srgb, .anisotropy = t.anisotropy, .nearest = t.nearest}));
  hasEnvironment_ = !scene.environment.empty();
  environment_ = Cubemap();
  if (hasEnvironment_) {
    std::array<const ImageF*, 6> faces;
    for (size_t f = 0; f < 6; ++f) faces[f] = &scene.environment.faces[f];
    environment_ = Cubemap::create({.faces = faces});
  }
}

std::vector<Drawable> SceneGpu::collect(const Scene& scene) const {
  std::vector<Drawable> drawables;
  traverse(scene.root, [&](const Node& node, const glm::mat4& world) {
    if (node.mesh < 0) return;
    assert(size_t(node.mesh) < meshes_.size() && "upload() the scene before render()");
    bool own = node.material >= 0;
    const Material* m = own ? &scene.materials[size_t(node.material)] : &kDefaultMaterial;
    Drawable d{.node = &node,
               .world = world,
               .material = m,
               .materialSlot = own ? node.material : int(scene.materials.size()),
               .pass = rasterPass(m->technique)};
    if (d.pass == RasterPass::Mirror)
      d.plane = transformPlane(meshPlanes_[size_t(node.mesh)], world);
    drawables.push_back(d);
  });
  return drawables;
}

Bounds SceneGpu::worldBounds(const std::vector<Drawable>& drawables) const {
  Bounds all{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (const Drawable& d : drawables) {
    const Bounds& b = meshBounds_[size_t(d.node->mesh)];
    for (int c = 0; c < 8; ++c) {
      glm::vec3 w(d.world * glm::vec4(b.corner(c), 1.0f));
      all.min = glm::min(all.min, w);
      all.max = glm::max(all.max, w);
    }
  }
  if (!(all.max.x >= all.min.x)) all = {glm::vec3(-1.0f), glm::vec3(1.0f)};
  return all;
}

void SceneGpu::beginFrame(const Scene& scene) {
  frameScene_ = &scene;
  frameLights_ = exposedLights(scene.lights, scene.exposure);
  features_ = ensurePrograms(scene);
}

void SceneGpu::bindFrame(const Scene& scene) {
  (hasEnvironment_ ? environment_ : black_).bind(SHADELAB_UNIT_ENVIRONMENT);
  white_.bind(SHADELAB_UNIT_REFLECTION);
  uploadMaterials(scene);
}

// Per view: the view block (camera, clip plane, sky) and the lights block (the lights that are
// on, exposed, mirrored with the world), bound for every program.
void SceneGpu::setView(const Scene& scene, const RenderView& view) {
  ViewBlock v{
      .viewMatrix = view.view,
      .projection = view.projection,
      .viewProj = view.projection * view.view,
      .skyTransform = glm::inverse(view.projection * glm::mat4(glm::mat3(view.view * view.mirror))),
      .clipPlane = view.clipPlane,
      .cameraPos = view.eye,
      .time = scene.time,
      .viewportSize = glm::vec2(desc_.width, desc_.height),
      .environmentIntensity = hasEnvironment_ ? scene.environment.intensity : 0.0f,
      .environmentSize = float(hasEnvironment_ ? environment_.size() : 1),
      .debugView = int32_t(scene.debugView)};
  viewBlock_.update(bytesOfValue(v), GL_DYNAMIC_DRAW);
  viewBlock_.bindUniform(GLuint(BlockBinding::View));
  LightsBlock lights =
      lightsBlock(exposedLights(scene.lights, scene.exposure), scene.ambient, view.mirror);
  lightsBlock_.update(bytesOfValue(lights), GL_DYNAMIC_DRAW);
  lightsBlock_.bindUniform(GLuint(BlockBinding::Lights));
}

// One MaterialBlock per material (and the default one, last), bound per draw.
void SceneGpu::uploadMaterials(const Scene& scene) {
  std::vector<std::byte> bytes(materialStride_ * (scene.materials.size() + 1));
  auto put = [&](size_t slot, const Material& m) {
    assert(m.normalMap < int(textures_.size()));
    int channels = m.normalMap >= 0 ? textures_[size_t(m.normalMap)].channels() : white_.channels();
    MaterialBlock block = materialBlock(m, channels);
    std::memcpy(bytes.data() + slot * materialStride_, &block, sizeof block);
  };
  for (size_t i = 0; i < scene.materials.size(); ++i) put(i, scene.materials[i]);
  put(scene.materials.size(), kDefaultMaterial);
  materialBlocks_.update(bytes, GL_DYNAMIC_DRAW);
}

}  // namespace shadelab
