// Renderer: scene upload, the uniform blocks, and the opaque, sky and post passes.
#include "raster/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <glm/matrix.hpp>

#include "base/color.h"

namespace shadelab {

namespace {

const Material kDefaultMaterial{};

// Every program gets the same block bindings and sampler units (one sampler type per unit).
ProgramDesc programDesc(const std::string& shaderDir, const ProgramFiles& files) {
  auto binding = [](BlockBinding b) { return GLuint(b); };
  return {.shaderDir = shaderDir,
          .vertex = files.vertex,
          .fragment = files.fragment,
          .blockBindings = {{"ViewBlock", binding(BlockBinding::View)},
                            {"LightsBlock", binding(BlockBinding::Lights)},
                            {"MaterialBlock", binding(BlockBinding::Material)},
                            {"ShadowBlock", binding(BlockBinding::Shadow)}},
          .samplerUnits = {{"pixels", SHADELAB_UNIT_PIXELS},
                           {"environment", SHADELAB_UNIT_ENVIRONMENT},
                           {"reflection", SHADELAB_UNIT_REFLECTION},
                           {"normalMap", SHADELAB_UNIT_NORMAL_MAP},
                           {"strands", SHADELAB_UNIT_STRANDS},
                           {"emissiveMap", SHADELAB_UNIT_EMISSIVE},
                           {"shadowMaps", SHADELAB_UNIT_SHADOW_MAPS},
                           {"shadowDepths", SHADELAB_UNIT_SHADOW_DEPTHS},
                           {"sceneSamples", SHADELAB_UNIT_SCENE_SAMPLES}},
          .defines = files.defines};
}

// A custom shader's own uniform, converted to the type the shader declares it with (a scene
// file's 4 may be an int or a float); a uniform the program lacks is ignored, as GL does.
void setCustomUniform(Program& program, const std::string& name, const UniformValue& value) {
  GLenum type = program.uniformType(name);
  auto scalar = [](const UniformValue& v) {
    return std::visit(
        [](auto x) -> float {
          if constexpr (std::is_same_v<decltype(x), glm::vec3>)
            return x.x;
          else
            return float(x);
        },
        v);
  };
  if (type == GL_FLOAT_VEC3) {
    if (auto* v = std::get_if<glm::vec3>(&value))
      program.set(name, *v);
    else
      program.set(name, glm::vec3(scalar(value)));
  } else if (type == GL_INT || type == GL_BOOL) {
    program.set(name, int(std::lround(scalar(value))));
  } else if (type == GL_FLOAT) {
    program.set(name, scalar(value));
  }
}

}  // namespace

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

// The scene's target and the output. Linear: RGBA16F, a resolve of it and an RGBA8 output for
// the post pass. Srgb: an sRGB8 target that GL encodes on write, the output itself or resolved
// into it. Display: the same in RGBA8, stored as the shaders write it.
Result<void> Renderer::ensureTargets(Target target, bool resolveDepth) {
  resolveDepth = resolveDepth && desc_.msaa > 1;
  if (sceneTarget_.id() && target == target_ && resolveDepth == resolveDepth_) return {};
  target_ = target;
  resolveDepth_ = resolveDepth;
  sceneTarget_ = Framebuffer();
  resolved_ = Framebuffer();
  output_ = Framebuffer();
  int w = desc_.width, h = desc_.height, msaa = desc_.msaa;
  bool linear = target == Target::Linear;
  GLenum sceneFormat = linear                   ? GLenum(GL_RGBA16F)
                       : target == Target::Srgb ? GLenum(GL_SRGB8_ALPHA8)
                                                : GLenum(GL_RGBA8);
  // Stencil only in the linear target, where stencil mirrors are drawn; the resolve's depth (for
  // fur's shells) in the scene's depth format, as the blit copying it requires.
  using Depth = FramebufferDesc::Depth;
  Depth depth = linear ? Depth::Depth24Stencil8 : Depth::Depth24;
  auto drawn = Framebuffer::create({.width = w,
                                    .height = h,
                                    .samples = msaa,
                                    .colorFormat = sceneFormat,
                                    .depth = depth,
                                    .sampledMsaa = resolvePass_});
  if (!drawn) return drawn.error();
  sceneTarget_ = std::move(*drawn);
  if (msaa > 1 && linear) {
    auto resolved =
        Framebuffer::create({.width = w, .height = h, .depth = resolveDepth ? depth : Depth::None});
    if (!resolved) return resolved.error();
    resolved_ = std::move(*resolved);
  }
  if (linear || msaa > 1) {
    auto output = Framebuffer::create({.width = w,
                                       .height = h,
                                       .colorFormat = linear ? GLenum(GL_RGBA8) : sceneFormat,
                                       .depth = resolveDepth && !linear ? depth : Depth::None});
    if (!output) return output.error();
    output_ = std::move(*output);
  }
  return {};
}

// The target a scene is drawn into (docs/architecture.md, "The frame").
Renderer::Target Renderer::targetFor(const Scene& scene, bool stencilMirrors) const {
  if (scene.output == Output::Display) return Target::Display;
  // ES has no switch for the encoding, and a blit from an sRGB target to the canvas decodes it.
  if (desc_.linearTarget || kGlEs || stencilMirrors) return Target::Linear;
  return Target::Srgb;
}

Result<Program> Renderer::loadProgram(const ProgramFiles& files) const {
  return Program::create(programDesc(desc_.shaderDir, files));
}

Result<std::map<ProgramFiles, Program>> Renderer::loadPrograms(
    const std::vector<ProgramFiles>& files) const {
  std::map<ProgramFiles, Program> programs;
  for (const ProgramFiles& f : files) {
    if (programs.count(f)) continue;
    auto program = loadProgram(f);
    if (!program) return program.error();
    programs.emplace(f, std::move(*program));
  }
  return programs;
}

// The normal map's channels a material's draw binds (the white texture without one).
static int normalMapChannels(const Material& m, const std::vector<Texture>& textures,
                             int whiteChannels) {
  return m.normalMap >= 0 ? textures[size_t(m.normalMap)].image.channels : whiteChannels;
}

Program& Renderer::programFor(const Material& material, int mirrorMode) {
  int channels = material.normalMap >= 0 ? textures_[size_t(material.normalMap)].channels()
                                         : white_.channels();
  auto it = programs_.find(
      programFiles(material, features_, {.normalMapChannels = channels, .mirrorMode = mirrorMode}));
  assert(it != programs_.end() && "upload() the scene after changing its materials' techniques");
  return it->second;
}

static FrameFeatures frameFeatures(const Scene& scene) {
  FrameFeatures f{.shadows = scene.shadows, .lightCount = 0, .debugView = int(scene.debugView)};
  for (const Light& l : scene.lights) {
    f.lightCount += l.enabled;
    f.lightTypes |= l.enabled && l.type != LightType::Point;
    f.softShadows |= l.enabled && l.radius > 0.0f;
  }
  return f;
}

std::vector<ProgramFiles> Renderer::sceneProgramFiles(const Scene& scene,
                                                      FrameFeatures features) const {
  std::vector<ProgramFiles> files = {programFiles(kDefaultMaterial, features)};
  // A mirror's surface: over its reflection (by the scene's method) from the front, alone from
  // behind or in another mirror's reflection.
  int mirrorFront = scene.mirrorMethod == MirrorMethod::Stencil ? SHADELAB_MIRROR_BLENDED
                                                                : SHADELAB_MIRROR_TEXTURE;
  for (const Material& m : scene.materials) {
    DrawFeatures draw{.normalMapChannels = normalMapChannels(m, scene.textures, white_.channels())};
    files.push_back(programFiles(m, features, draw));
    if (m.technique == Technique::PlanarMirror) {
      draw.mirrorMode = mirrorFront;
      files.push_back(programFiles(m, features, draw));
    }
  }
  return files;
}

// Lights changed after upload() (shadows turned on, a spot): the programs for them are made on
// first use. They are the same files with other defines, which upload() compiled with its own;
// should one still fail, the frame is drawn with upload()'s.
FrameFeatures Renderer::ensurePrograms(const Scene& scene) {
  FrameFeatures wanted = frameFeatures(scene);
  std::vector<ProgramFiles> missing;
  for (const ProgramFiles& f : sceneProgramFiles(scene, wanted))
    if (!programs_.count(f)) missing.push_back(f);
  if (missing.empty()) return wanted;
  auto programs = loadPrograms(missing);
  if (!programs) return uploadFeatures_;
  programs_.merge(*programs);
  return wanted;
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
    if (scene.materials[size_t(node.material)].technique != Technique::PlanarMirror) return;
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
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (scene.shadowSettings.mapSize < 16 || scene.shadowSettings.mapSize > maxSize)
    return makeError("shadow maps of {} px: expected 16 to {} (the driver's largest texture)",
                     scene.shadowSettings.mapSize, maxSize);
  meshes_.clear();
  meshBounds_.clear();
  for (const Mesh& mesh : scene.meshes) {
    meshes_.push_back(GpuMesh::create(mesh));
    meshBounds_.push_back(computeBounds(mesh));
  }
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
  RenderView direct{.view = scene.camera.view(),
                    .projection = scene.camera.projection(float(desc_.width) / float(desc_.height)),
                    .eye = scene.camera.eye};
  std::vector<Drawable> drawables = collect(scene);
  stats_ = {};
  features_ = ensurePrograms(scene);
  passShadows(scene, drawables);
  passDone("shadows");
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
  passDone("clear");  // the targets cleared, the materials uploaded
  ShadowDebug debug = scene.shadowSettings.debug;
  bool debugView = debug == ShadowDebug::Map || debug == ShadowDebug::Mask;
  // Fur's shells after the resolve (RendererDesc::furShellsAfterResolve): the resolve copies
  // depth too. A debug view replaces the picture: no fur drawn, no depth needed.
  bool furLate = resolveDepth_ && !debugView;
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
    passSky();
    passDone("sky");
    passFur(scene, direct, drawables, furLate ? FurLayers::Skin : FurLayers::All);
    passDone("fur");
    if (!furLate) {
      passShadowDebug(scene, drawables);
      passDone("debug");
    }
  }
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
  passSky();
  passFur(scene, view, drawables);
}

// Opaque geometry in linear HDR. In the direct view the mirrors are skipped (passMirrors drew
// them); in a mirror's view every other mirror is an opaque surface.
void Renderer::passOpaque(const RenderView& view, const std::vector<Drawable>& drawables) {
  bool reflected = view.skipNode >= 0;
  for (size_t i = 0; i < drawables.size(); ++i) {
    RasterPass pass = drawables[i].pass;
    if (int(i) == view.skipNode || (pass == RasterPass::Mirror && !reflected) ||
        pass == RasterPass::Fur)
      continue;
    draw(drawables[i], view, SHADELAB_MIRROR_SURFACE);
  }
}

// mirrorMode: how a planar mirror's surface goes over its reflection (SHADELAB_MIRROR_*,
// compiled into its program).
void Renderer::draw(const Drawable& d, const RenderView& view, int mirrorMode) {
  Program& program = programFor(*d.material, mirrorMode);
  program.bind();
  setTransforms(program, view.projection * view.view, view.mirror * d.world);
  bindMaterial(d);
  for (const auto& [name, value] : d.material->uniforms) setCustomUniform(program, name, value);
  if (d.material->cullBackFaces) glEnable(GL_CULL_FACE);  // the winding follows setFrontFace
  meshes_[size_t(d.node->mesh)].draw();
  if (d.material->cullBackFaces) glDisable(GL_CULL_FACE);
  count(meshes_[size_t(d.node->mesh)]);
}

// The per-draw matrices (slide 25's two and the normals'), and the winding that goes with them.
void Renderer::setTransforms(Program& program, const glm::mat4& viewProj, const glm::mat4& world) {
  setFrontFace(world);
  program.set("transform", viewProj * world);
  program.set("toWorld", world);
  program.set("normalToWorld", glm::transpose(glm::inverse(glm::mat3(world))));
}

// A mirroring transform — the mirror pass's reflection, or a node's own negative scale —
// reverses its triangles' winding: the front face follows it, so that gl_FrontFacing (which the
// shaders light an open mesh's inside by) and the fur's culling stay right.
void Renderer::setFrontFace(const glm::mat4& world) {
  glFrontFace(glm::determinant(glm::mat3(world)) < 0.0f ? GL_CW : GL_CCW);
}

void Renderer::count(const GpuMesh& mesh, int instances) {
  ++stats_.drawCalls;
  stats_.triangles += uint64_t(mesh.indexCount / 3) * uint64_t(instances);
}

void Renderer::bindMaterial(const Drawable& d) {
  const Material& m = *d.material;
  materialBlocks_.bindUniform(GLuint(BlockBinding::Material),
                              size_t(d.materialSlot) * materialStride_, sizeof(MaterialBlock));
  assert(m.texture < int(textures_.size()) && m.normalMap < int(textures_.size()));
  (m.texture >= 0 ? textures_[size_t(m.texture)] : white_).bind(kUnitTexture);
  (m.normalMap >= 0 ? textures_[size_t(m.normalMap)] : white_).bind(kUnitNormalMap);
  assert(m.emissiveMap < int(textures_.size()));
  if (m.emissiveMap >= 0) textures_[size_t(m.emissiveMap)].bind(kUnitEmissive);
  if (m.technique == Technique::Fur)
    (m.fur.strands >= 0 ? textures_[size_t(m.fur.strands)] : white_).bind(kUnitStrands);
}

// The sky where nothing was drawn: a screen quad at the far plane, each pixel looking up its
// view direction (mirrored in a mirror's view).
void Renderer::passSky() {
  if (!hasEnvironment_) return;
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  sky_.bind();  // the view block holds its transform and intensity
  quad_.draw();
  stats_.drawCalls += 1;
  stats_.triangles += 2;
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

ProgramFiles Renderer::resolveFiles() const {
  return {"post.vert", "resolve.frag", {fmt::format("SHADELAB_SAMPLES {}", desc_.msaa)}};
}

// The resolve as a pass of our own (shaders/resolve.frag: the mean of each pixel's samples,
// in linear light) where there is one: on llvmpipe the driver's blit is compiled at its first
// use in every process, 40 ms of `render diffuse`'s 0.38 s, and this shader comes from the
// driver's shader cache. Depth, for fur's shells, is still copied by a blit.
void Renderer::resolveSamples(const Framebuffer& target, bool depthToo) {
  using Resolve = Framebuffer::Resolve;
  if (!resolvePass_) {
    sceneTarget_.resolveTo(target, depthToo ? Resolve::ColorAndDepth : Resolve::Color);
    return;
  }
#ifndef __EMSCRIPTEN__  // ES 3.0 has no multisample textures: never a resolve pass there
  target.bind();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  resolve_.bind();
  glActiveTexture(GL_TEXTURE0 + kUnitSceneSamples);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, sceneTarget_.msaaColorTexture());
  glActiveTexture(GL_TEXTURE0);
  quad_.draw();
  if (depthToo) sceneTarget_.resolveTo(target, Resolve::DepthOnly);
  glEnable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
#endif
}

// Resolved linear HDR -> output: clamp and sRGB-encode (shaders/post.frag).
void Renderer::passPost() {
  output_.bind();
  post_.bind();
  (desc_.msaa > 1 ? resolved_ : sceneTarget_).colorTexture().bind(kUnitTexture);
  quad_.draw();
  stats_.drawCalls += 1;
  stats_.triangles += 2;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image8 Renderer::readback() const {
  return convertChannels(output().readPixels(), 3);
}

ImageF Renderer::readbackLinear() const {
  if (target_ != Target::Linear) {
    Image8 srgb = readback();
    ImageF linear = ImageF::create(srgb.width, srgb.height, 3);
    for (size_t i = 0; i < srgb.pixels.size(); ++i)
      linear.pixels[i] = srgb8ToLinear(srgb.pixels[i]);
    return linear;
  }
  return (desc_.msaa > 1 ? resolved_ : sceneTarget_).readPixelsLinear();
}

}  // namespace shadelab
