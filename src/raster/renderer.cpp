// Renderer: creation, scene upload, shader reloads, and the frame as a sequence of passes.
#include "raster/renderer.h"

#include <algorithm>

#include <fmt/format.h>

#include "base/color.h"

namespace shadelab {

Result<Renderer> Renderer::create(const RendererDesc& desc) {
  Renderer r;
  r.desc_ = desc;
  r.desc_.msaa = resolveMsaa(desc.msaa);
  r.targets_ = FrameTargets::create(desc);
  if (auto ok = r.targets_.ensure(r.targets_.targetFor(Scene{}, false), false); !ok)
    return ok.error();
  r.gpu_ = SceneGpu::create(r.desc_);
  std::vector<ProgramFiles> files = r.targets_.programFiles();
  files.push_back(SkyPass::kProgram);
  auto programs = r.gpu_.loadPrograms(files);
  if (!programs) return programs.error();
  r.targets_.adopt(*programs);
  r.sky_ = SkyPass::create();
  r.sky_.adopt(*programs);
  auto shadows = ShadowPass::create();
  if (!shadows) return shadows.error();
  r.shadows_ = std::move(*shadows);
  r.shadowDebug_ = ShadowDebugPass::create();
  r.fur_ = FurPass(desc.furInstancing, desc.furCullBackShells);
  r.screen_ = ScreenPasses::create();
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

Result<void> Renderer::checkScene(const Scene& scene) const {
  if (scene.lights.size() > size_t(kMaxLights))
    return makeError("the scene has {} lights; the rasterizer draws at most {}",
                     scene.lights.size(), kMaxLights);
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    if (m.technique == Technique::Fur && m.fur.shells < 1)
      return makeError("material {}: fur needs at least 1 shell, not {}", i, m.fur.shells);
    if (m.technique == Technique::Custom && (m.vertexShader.empty() || m.fragmentShader.empty()))
      return makeError("material {}: a custom technique names a vertex and a fragment shader", i);
  }
  return {};
}

Result<void> Renderer::upload(const Scene& scene) {
  if (auto r = checkScene(scene); !r) return r.error();
  // Mirrors need flat meshes; find their planes before anything changes.
  auto planes = mirrorPlanes(scene);
  if (!planes) return planes.error();
  int mirrors = planes->count;
  if (mirrors > 255)
    return makeError("the scene has {} planar mirrors; the stencil buffer tells 255 apart",
                     mirrors);
  if (mirrors > 0 && scene.mirrorMethod == MirrorMethod::Texture)
    if (auto r = mirrors_.ensureTarget(desc_); !r) return r.error();
  // A stencil mirror blends the mirrored scene as the target holds it: a reflection brighter
  // than 1 (a lamp, the sun in the sky) must stay so until it is dimmed by the mirror's F.
  bool stencilMirrors = mirrors > 0 && scene.mirrorMethod == MirrorMethod::Stencil;
  bool fur = std::any_of(scene.materials.begin(), scene.materials.end(),
                         [](const Material& m) { return m.technique == Technique::Fur; });
  if (auto r = targets_.ensure(targets_.targetFor(scene, stencilMirrors),
                               fur && desc_.furShellsAfterResolve);
      !r)
    return r.error();
  if (auto r = gpu_.loadScene(scene); !r) return r.error();
  if (auto r = screen_.prepare(scene, gpu_, targets_); !r) return r.error();
  if (desc_.strictFeeds && !gpu_.warnings().empty())
    return makeError("{} (strict: nothing may be left unfed)", gpu_.warnings().front());
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (scene.shadowSettings.mapSize < 16 || scene.shadowSettings.mapSize > maxSize)
    return makeError("shadow maps of {} px: expected 16 to {} (the driver's largest texture)",
                     scene.shadowSettings.mapSize, maxSize);
  gpu_.uploadData(scene, std::move(planes->planes));
  return {};
}

Result<void> Renderer::reloadShaders() {
  std::vector<ProgramFiles> files = targets_.programFiles();
  files.push_back(SkyPass::kProgram);
  files.push_back(ShadowPass::kProgram);
  for (const ProgramFiles& f : gpu_.loadedFiles()) files.push_back(f);
  auto programs = gpu_.loadPrograms(files);
  if (!programs) return programs.error();
  targets_.adopt(*programs);
  sky_.adopt(*programs);
  shadows_.adopt(*programs);
  shadowDebug_.forgetPrograms();  // made again on first use
  gpu_.adoptPrograms(std::move(*programs));
  return {};
}

std::vector<std::string> Renderer::shaderFiles() const {
  std::vector<std::string> files;
  auto add = [&](const std::string& f) {
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  };
  for (const Program* p : targets_.programs())
    for (const std::string& f : p->files()) add(f);
  for (const std::string& f : sky_.program().files()) add(f);
  for (const std::string& f : gpu_.shaderFiles()) add(f);
  return files;
}

std::vector<std::string> Renderer::feedReport() const {
  return gpu_.feedReport();
}

void Renderer::render(const Scene& scene) {
  gpu_.beginFrame(scene);
  RenderView direct{.view = scene.camera.view(),
                    .projection = scene.camera.projection(float(desc_.width) / float(desc_.height)),
                    .eye = scene.camera.eye};
  std::vector<Drawable> drawables = gpu_.collect(scene);
  stats_ = {};
  RasterFrame frame{desc_, scene, drawables, gpu_, shadows_, stats_};
  shadows_.draw(frame);
  passDone("shadows");
  passClear(frame);
  passDone("clear");  // the targets cleared, the materials uploaded
  ShadowDebug debug = scene.shadowSettings.debug;
  bool debugView = debug == ShadowDebug::Map || debug == ShadowDebug::Mask;
  // Fur's shells after the resolve (RendererDesc::furShellsAfterResolve): the resolve copies
  // depth too. A debug view replaces the picture: no fur drawn, no depth needed.
  bool furLate = targets_.resolveDepth() && !debugView;
  passWorld(frame, direct, debugView, furLate);
  glFrontFace(GL_CCW);
  if (desc_.msaa > 1) targets_.resolve(furLate);
  passDone("resolve");
  if (furLate) {
    // The shells blend over the resolved picture, depth-tested against the resolved depth.
    targets_.resolved().bind();
    fur_.draw(frame, direct, FurPass::Layers::Shells);
    passDone("fur shells");
    shadowDebug_.draw(frame);
    passDone("debug");
    glFrontFace(GL_CCW);
  }
  glDisable(GL_DEPTH_TEST);
  if (!skipPasses_ && screen_.draw(scene, gpu_, targets_, nullptr, stats_)) passDone("passes");
  if (targets_.target() != FrameTargets::Target::Linear) {
#ifndef __EMSCRIPTEN__
    // Off again: the window's blit copies the output's bytes as they are.
    glDisable(GL_FRAMEBUFFER_SRGB);
#endif
    return;
  }
  targets_.post(stats_);
  passDone("post");
}

// The scene's target bound and cleared (the sRGB encoding switched on for an sRGB target), the
// fixed state set, the environment and the materials bound.
void Renderer::passClear(const RasterFrame& frame) {
  targets_.clear(frame.scene);
  // Newell's teapot is open (lid gap, spout), so nothing is culled: the shaders light back faces
  // with the flipped normal.
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  gpu_.bindFrame(frame.scene);
}

// The picture before the resolve: a shadow debug view, or the mirrors, opaque surfaces, the sky
// and fur (its skin alone when the shells come after the resolve), each pass timed.
void Renderer::passWorld(const RasterFrame& frame, const RenderView& direct, bool debugView,
                         bool furLate) {
  if (debugView) {
    frame.setView(direct);
    shadowDebug_.draw(frame);
    passDone("debug");
    return;
  }
  mirrors_.draw(frame, direct, targets_.scene(),
                [&](const RenderView& view) { drawWorld(frame, view); });
  passDone("mirrors");
  frame.setView(direct);
  passOpaque(frame, direct);  // drawWorld's passes, each timed
  passDone("opaque");
  sky_.draw(frame, direct);
  passDone("sky");
  fur_.draw(frame, direct, furLate ? FurPass::Layers::Skin : FurPass::Layers::All);
  passDone("fur");
  if (!furLate) {
    shadowDebug_.draw(frame);
    passDone("debug");
  }
}

// In the direct view the mirrors are skipped (the mirror pass drew them); in a mirror's view
// every other mirror is an opaque surface.
void Renderer::passOpaque(const RasterFrame& frame, const RenderView& view) {
  bool reflected = view.skipNode >= 0;
  for (size_t i = 0; i < frame.drawables.size(); ++i) {
    RasterPass pass = frame.drawables[i].pass;
    if (int(i) == view.skipNode || (pass == RasterPass::Mirror && !reflected) ||
        pass == RasterPass::Fur)
      continue;
    gpu_.draw(frame.drawables[i], view, SHADELAB_MIRROR_SURFACE, stats_);
  }
}

void Renderer::drawWorld(const RasterFrame& frame, const RenderView& view) {
  passOpaque(frame, view);
  sky_.draw(frame, view);
  fur_.draw(frame, view);
}

void Renderer::passDone(const char* pass) {
  if (passObserver_) passObserver_(pass);
}

Image8 Renderer::readback() const {
  return convertChannels(output().readPixels(), 3);
}

ImageF Renderer::readbackLinear() const {
  if (targets_.target() != FrameTargets::Target::Linear || screen_.drawn()) {
    Image8 srgb = readback();
    ImageF linear = ImageF::create(srgb.width, srgb.height, 3);
    for (size_t i = 0; i < srgb.pixels.size(); ++i)
      linear.pixels[i] = srgb8ToLinear(srgb.pixels[i]);
    return linear;
  }
  return targets_.linear().readPixelsLinear();
}

Image8 Renderer::passesOver(const Scene& scene, const ImageF& linear) {
  const Texture2D& given = screen_.give(linear);
  if (screen_
          .readsDepth()) {  // the depth is the scene's geometry: the rasterizer's is the tracer's
    skipPasses_ = true;
    render(scene);
    skipPasses_ = false;
  }
  if (screen_.draw(scene, gpu_, targets_, &given, stats_)) passDone("passes");
  return readback();
}

}  // namespace shadelab
