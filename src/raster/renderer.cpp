// Renderer: creation, scene upload, the uniform blocks, the frame as a sequence of passes.
#include "raster/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <glm/matrix.hpp>

#include "base/color.h"

namespace shadelab {

Result<Renderer> Renderer::create(const RendererDesc& desc) {
  Renderer r;
  r.desc_ = desc;
  r.desc_.msaa = resolveMsaa(desc.msaa);
  // The resolve pass needs the target as a multisample texture with that many samples (GL 3.3
  // asks drivers for one at least; ES 3.0 has none).
  GLint textureSamples = 0;
#ifndef __EMSCRIPTEN__
  glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &textureSamples);
#endif
  r.resolvePass_ = desc.resolvePass && r.desc_.msaa > 1 && textureSamples >= r.desc_.msaa;
  if (auto ok = r.ensureTargets(r.targetFor(Scene{}, false), false); !ok) return ok.error();
  const ProgramFiles post{"post.vert", "post.frag"}, sky{"sky.vert", "sky.frag"};
  std::vector<ProgramFiles> files = {post, sky};
  if (r.resolvePass_) files.push_back(r.resolveFiles());
  auto programs = r.loadPrograms(files);
  if (!programs) return programs.error();
  r.post_ = std::move(programs->at(post));
  r.sky_ = std::move(programs->at(sky));
  if (r.resolvePass_) r.resolve_ = std::move(programs->at(r.resolveFiles()));
  r.shadowBlock_ =
      Buffer::create({.target = GL_UNIFORM_BUFFER, .data = bytesOfValue(ShadowBlock{})});
  auto none = ShadowMaps::create(1, 1);
  if (!none) return none.error();
  r.noShadowMaps_ = std::move(*none);
  r.viewBlock_ = Buffer::create({.target = GL_UNIFORM_BUFFER, .data = bytesOfValue(ViewBlock{})});
  r.lightsBlock_ =
      Buffer::create({.target = GL_UNIFORM_BUFFER, .data = bytesOfValue(LightsBlock{})});
  r.materialBlocks_ = Buffer::create({.target = GL_UNIFORM_BUFFER});
  size_t align = uniformOffsetAlignment();
  r.materialStride_ = (sizeof(MaterialBlock) + align - 1) / align * align;
  r.quad_ = ScreenQuad::create();
  Image8 white = Image8::create(1, 1, 3, 255);
  r.white_ = Texture2D::create({.image = &white, .mipmaps = false});
  ImageF black = ImageF::create(1, 1, 3, 0.0f);
  r.black_ = Cubemap::create({.faces = {&black, &black, &black, &black, &black, &black}});
  // Reflections cross cube faces at every angle: filter across their edges.
#ifndef __EMSCRIPTEN__  // ES 3.0's cube maps are always seamless
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
#endif
  return r;
}

namespace {

// The plane of each mirror's mesh (indexed by mesh), and how many mirror nodes there are; an
// error where a mirror's mesh is not flat.
struct MirrorPlanes {
  std::vector<Plane> planes;
  int count = 0;
};

Result<MirrorPlanes> mirrorPlanes(const Scene& scene) {
  MirrorPlanes result{std::vector<Plane>(scene.meshes.size()), 0};
  std::string failure;
  traverse(scene.root, [&](const Node& node, const glm::mat4&) {
    if (node.mesh < 0 || node.material < 0 || !failure.empty()) return;
    if (scene.materials[size_t(node.material)].technique != Technique::PlanarMirror) return;
    ++result.count;
    auto plane = meshPlane(scene.meshes[size_t(node.mesh)]);
    if (!plane)
      failure = fmt::format("node '{}': {}", node.name, plane.error().message);
    else
      result.planes[size_t(node.mesh)] = *plane;
  });
  if (!failure.empty()) return makeError("{}", failure);
  return result;
}

}  // namespace

Result<void> Renderer::upload(const Scene& scene) {
  if (scene.lights.size() > size_t(kMaxLights))
    return makeError("the scene has {} lights; the rasterizer draws at most {}",
                     scene.lights.size(), kMaxLights);
  // Mirrors need flat meshes; find their planes before anything changes.
  auto planes = mirrorPlanes(scene);
  if (!planes) return planes.error();
  int mirrors = planes->count;
  if (mirrors > 255)
    return makeError("the scene has {} planar mirrors; the stencil buffer tells 255 apart",
                     mirrors);
  if (mirrors > 0 && scene.mirrorMethod == MirrorMethod::Texture)
    if (auto r = ensureReflectionTarget(); !r) return r.error();
  // A stencil mirror blends the mirrored scene as the target holds it: a reflection brighter
  // than 1 (a lamp, the sun in the sky) must stay so until it is dimmed by the mirror's F.
  bool stencilMirrors = mirrors > 0 && scene.mirrorMethod == MirrorMethod::Stencil;
  bool fur = std::any_of(scene.materials.begin(), scene.materials.end(),
                         [](const Material& m) { return m.technique == Technique::Fur; });
  if (auto r = ensureTargets(targetFor(scene, stencilMirrors), fur && desc_.furShellsAfterResolve);
      !r)
    return r.error();

  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    if (m.technique == Technique::Fur && m.fur.shells < 1)
      return makeError("material {}: fur needs at least 1 shell, not {}", i, m.fur.shells);
    if (m.technique == Technique::Custom && (m.vertexShader.empty() || m.fragmentShader.empty()))
      return makeError("material {}: a custom technique names a vertex and a fragment shader", i);
  }
  // Nodes without a material draw with the default one.
  uploadFeatures_ = frameFeatures(scene);
  auto programs = loadPrograms(sceneProgramFiles(scene, uploadFeatures_));
  if (!programs) return programs.error();
  programs_ = std::move(*programs);
  if (auto r = resolveSceneFeeds(scene); !r) return r.error();
  if (auto r = preparePasses(scene); !r) return r.error();
  if (desc_.strictFeeds && !warnings_.empty())
    return makeError("{} (strict: nothing may be left unfed)", warnings_.front());
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (scene.shadowSettings.mapSize < 16 || scene.shadowSettings.mapSize > maxSize)
    return makeError("shadow maps of {} px: expected 16 to {} (the driver's largest texture)",
                     scene.shadowSettings.mapSize, maxSize);
  meshPlanes_ = std::move(planes->planes);
  uploadData(scene);
  return {};
}

void Renderer::uploadData(const Scene& scene) {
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

Result<void> Renderer::ensureReflectionTarget() {
  if (reflection_.id()) return {};
  if (desc_.msaa > 1) {
    auto msaa =
        Framebuffer::create({.width = desc_.width, .height = desc_.height, .samples = desc_.msaa});
    if (!msaa) return msaa.error();
    reflectionMsaa_ = std::move(*msaa);
  }
  auto target =
      Framebuffer::create({.width = desc_.width,
                           .height = desc_.height,
                           .depth = desc_.msaa == 1 ? FramebufferDesc::Depth::Depth24Stencil8
                                                    : FramebufferDesc::Depth::None});
  if (!target) return target.error();
  reflection_ = std::move(*target);
  return {};
}

Result<void> Renderer::reloadShaders() {
  const ProgramFiles post{"post.vert", "post.frag"}, sky{"sky.vert", "sky.frag"};
  std::vector<ProgramFiles> files = {post, sky, kShadowProgram};
  if (resolvePass_) files.push_back(resolveFiles());
  for (const auto& [f, program] : programs_) files.push_back(f);
  auto programs = loadPrograms(files);
  if (!programs) return programs.error();
  post_ = std::move(programs->at(post));
  sky_ = std::move(programs->at(sky));
  shadowProgram_ = std::move(programs->at(kShadowProgram));
  if (resolvePass_) {
    resolve_ = std::move(programs->at(resolveFiles()));
    programs->erase(resolveFiles());
  }
  programs->erase(post);
  programs->erase(sky);
  programs->erase(kShadowProgram);
  debugPrograms_.clear();  // made again on first use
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
  if (resolvePass_) add(resolve_);
  for (const auto& [name, program] : programs_) add(program);
  return files;
}

std::vector<Renderer::Drawable> Renderer::collect(const Scene& scene) const {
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

void Renderer::render(const Scene& scene) {
  frameScene_ = &scene;
  frameLights_ = exposedLights(scene.lights, scene.exposure);
  RenderView direct{.view = scene.camera.view(),
                    .projection = scene.camera.projection(float(desc_.width) / float(desc_.height)),
                    .eye = scene.camera.eye};
  std::vector<Drawable> drawables = collect(scene);
  stats_ = {};
  features_ = ensurePrograms(scene);
  passShadows(scene, drawables);
  passDone("shadows");
  passClear(scene);
  passDone("clear");  // the targets cleared, the materials uploaded
  ShadowDebug debug = scene.shadowSettings.debug;
  bool debugView = debug == ShadowDebug::Map || debug == ShadowDebug::Mask;
  // Fur's shells after the resolve (RendererDesc::furShellsAfterResolve): the resolve copies
  // depth too. A debug view replaces the picture: no fur drawn, no depth needed.
  bool furLate = resolveDepth_ && !debugView;
  passWorld(scene, direct, drawables, debugView, furLate);
  glFrontFace(GL_CCW);
  bool linear = target_ == Target::Linear;
  const Framebuffer& resolved = linear ? resolved_ : output_;
  if (desc_.msaa > 1) resolveSamples(resolved, furLate);
  passDone("resolve");
  if (furLate) {
    // The shells blend over the resolved picture, depth-tested against the resolved depth.
    resolved.bind();
    passFur(scene, direct, drawables, FurLayers::Shells);
    passDone("fur shells");
    passShadowDebug(scene, drawables);
    passDone("debug");
    glFrontFace(GL_CCW);
  }
  glDisable(GL_DEPTH_TEST);
  if (!skipPasses_) passScreen(scene);
  if (!linear) {
#ifndef __EMSCRIPTEN__
    // Off again: the window's blit copies the output's bytes as they are.
    glDisable(GL_FRAMEBUFFER_SRGB);
#endif
    return;
  }
  passPost();
  passDone("post");
}

// The scene's target bound and cleared (the sRGB encoding switched on for an sRGB target), the
// fixed state set, the environment and the materials bound.
void Renderer::passClear(const Scene& scene) {
#ifndef __EMSCRIPTEN__  // ES has no switch: never Target::Srgb there
  // Every write to the sRGB target (the clear color too) is encoded, every blend and the
  // resolve are done in linear light.
  if (target_ == Target::Srgb) glEnable(GL_FRAMEBUFFER_SRGB);
#endif
  sceneTarget_.bind();
  glm::vec3 clear = scene.background;  // linear; a display target takes it encoded
  if (target_ == Target::Display)
    clear = {linearToSrgb(clear.x), linearToSrgb(clear.y), linearToSrgb(clear.z)};
  glClearColor(clear.x, clear.y, clear.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  // Newell's teapot is open (lid gap, spout), so nothing is culled: the shaders light back faces
  // with the flipped normal.
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  (hasEnvironment_ ? environment_ : black_).bind(kUnitEnvironment);
  white_.bind(kUnitReflection);
  uploadMaterials(scene);
}

// The picture before the resolve: a shadow debug view, or the mirrors, opaque surfaces, the sky
// and fur (its skin alone when the shells come after the resolve), each pass timed.
void Renderer::passWorld(const Scene& scene, const RenderView& direct,
                         const std::vector<Drawable>& drawables, bool debugView, bool furLate) {
  if (debugView) {
    setView(scene, direct);
    passShadowDebug(scene, drawables);
    passDone("debug");
  } else {
    passMirrors(scene, direct, drawables);
    passDone("mirrors");
    setView(scene, direct);
    passOpaque(direct, drawables);  // drawWorld's passes, each timed
    passDone("opaque");
    passSky(direct);
    passDone("sky");
    passFur(scene, direct, drawables, furLate ? FurLayers::Skin : FurLayers::All);
    passDone("fur");
    if (!furLate) {
      passShadowDebug(scene, drawables);
      passDone("debug");
    }
  }
}

void Renderer::passDone(const char* pass) {
  if (passObserver_) passObserver_(pass);
}

// Per view: the view block (camera, clip plane, sky) and the lights block (the lights that are
// on, exposed, mirrored with the world), bound for every program.
void Renderer::setView(const Scene& scene, const RenderView& view) {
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
  setShadowView(view);
}

void Renderer::uploadMaterials(const Scene& scene) {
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

void Renderer::drawWorld(const Scene& scene, const RenderView& view,
                         const std::vector<Drawable>& drawables) {
  passOpaque(view, drawables);
  passSky(view);
  passFur(scene, view, drawables);
}

}  // namespace shadelab
