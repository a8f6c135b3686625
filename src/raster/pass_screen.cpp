// Screen passes (Scene::passes, docs/foreign-shaders.md) after the 3D picture — each a
// fragment shader over the screen quad into a floating-point buffer of its own, two of them so
// that a pass can read its previous frame; the last pass's buffer is the picture, copied as it
// is (display-referred) into an RGBA8 target.
#include "raster/pass_screen.h"

#include <algorithm>

namespace shadelab {

namespace {

constexpr const char* kScreenVertexShader = "screen.vert";
// The uniforms the passes set themselves: a cube-map pass's face (base/shader_dialect.h).
const std::vector<std::string> kPassUniforms = {"shadelab_cubeFace"};

// glslViewer's platform define (vera's Shader), which its shaders branch on.
#if defined(__EMSCRIPTEN__)
constexpr const char* kPlatformDefine = "PLATFORM_WEBGL 2";
#elif defined(__APPLE__)
constexpr const char* kPlatformDefine = "PLATFORM_OSX";
#elif defined(_WIN32)
constexpr const char* kPlatformDefine = "PLATFORM_WIN";
#else
constexpr const char* kPlatformDefine = "PLATFORM_LINUX";
#endif

}  // namespace

bool readsCube(const Scene& scene, const PassChannel& channel) {
  return channel.kind == PassChannel::Kind::Environment ||
         (channel.kind == PassChannel::Kind::Pass && scene.passes[size_t(channel.index)].cube > 0);
}

ProgramFiles screenPassFiles(const Scene& scene, const ScreenPass& pass) {
  ProgramFiles files{
      .vertex = kScreenVertexShader, .fragment = pass.fragment, .defines = pass.defines};
  files.defines.push_back(kPlatformDefine);
  if (pass.cube > 0) files.defines.push_back("SHADELAB_CUBE_PASS");
  for (size_t c = 0; c < pass.channels.size() && c < 4; ++c)
    if (pass.channels[c].kind == PassChannel::Kind::Volume)
      files.defines.push_back(fmt::format("SHADELAB_CHANNEL{}_3D", c));
  for (size_t c = 0; c < pass.channels.size() && c < 4; ++c) {
    std::string cube = fmt::format("SHADELAB_CHANNEL{}_CUBE", c);
    if (readsCube(scene, pass.channels[c]) &&
        std::find(files.defines.begin(), files.defines.end(), cube) == files.defines.end())
      files.defines.push_back(cube);
  }
  return files;
}

Material screenPassMaterial(const ScreenPass& pass) {
  return {.technique = Technique::Custom,
          .vertexShader = kScreenVertexShader,
          .fragmentShader = pass.fragment,
          .uniforms = pass.uniforms,
          .bind = pass.bind};
}

// A pass's two float targets (this frame's and the last), cleared: feedback starts from zero.
static Result<std::array<Framebuffer, 2>> passBuffers(int width, int height) {
  std::array<Framebuffer, 2> buffers;
  for (Framebuffer& b : buffers) {
    auto fb = Framebuffer::create({.width = width,
                                   .height = height,
                                   .colorFormat = GL_RGBA32F,
                                   .depth = FramebufferDesc::Depth::None});
    if (!fb) return fb.error();
    b = std::move(*fb);
    b.bind();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  return buffers;
}

ScreenPasses ScreenPasses::create() {
  ScreenPasses passes;
  passes.quad_ = ScreenQuad::create();
  return passes;
}

// A pass's two targets: picture-sized buffers, or cube maps of its size.
Result<void> ScreenPasses::addBuffers(const ScreenPass& pass, int width, int height) {
  buffers_.emplace_back();
  cubes_.emplace_back();
  if (pass.cube == 0) {
    auto buffers = passBuffers(width, height);
    if (!buffers) return buffers.error();
    buffers_.back() = std::move(*buffers);
    return {};
  }
  for (CubeTarget& cube : cubes_.back()) {
    auto made = CubeTarget::create(pass.cube);
    if (!made) return makeError("pass '{}': {}", pass.name, made.error().message);
    cube = std::move(*made);
  }
  return {};
}

// The passes' feeds, buffers and channel textures.
Result<void> ScreenPasses::prepare(const Scene& scene, SceneGpu& gpu, const FrameTargets& targets) {
  buffers_.clear();
  cubes_.clear();
  latest_.assign(scene.passes.size(), 0);
  drawn_ = false;
  int width = targets.desc().width, height = targets.desc().height;
  for (size_t i = 0; i < scene.passes.size(); ++i) {
    const ScreenPass& pass = scene.passes[i];
    Program* program = gpu.findProgram(screenPassFiles(scene, pass));
    if (!program) continue;
    Material material = screenPassMaterial(pass);
    auto feeds = resolveFeeds(*program, program->sources(), material, kPassUniforms, true);
    if (!feeds) return makeError("pass '{}': {}", pass.name, feeds.error().message);
    for (const std::string& w : feeds->warnings) gpu.warn(w);
    gpu.setFeeds(program->id(), -1 - int(i), std::move(*feeds));
    if (auto r = addBuffers(pass, width, height); !r) return r;
  }
  prepareChannels(scene);
  return prepareTargets(scene, targets);
}

// The scene's depth copy where a pass reads it, and the output.
Result<void> ScreenPasses::prepareTargets(const Scene& scene, const FrameTargets& targets) {
  int width = targets.desc().width, height = targets.desc().height;
  sceneDepth_ = Framebuffer();
  bool depth = false;
  for (const ScreenPass& pass : scene.passes)
    for (const PassChannel& c : pass.channels) depth |= c.kind == PassChannel::Kind::SceneDepth;
  if (depth) {  // in the scene target's depth format, as the copy (a blit) requires
    auto fb = Framebuffer::create({.width = width,
                                   .height = height,
                                   .colorFormat = GL_RGBA8,
                                   .depth = targets.target() == FrameTargets::Target::Linear
                                                ? FramebufferDesc::Depth::Depth24Stencil8
                                                : FramebufferDesc::Depth::Depth24,
                                   .depthTexture = true});
    if (!fb) return fb.error();
    sceneDepth_ = std::move(*fb);
  }
  if (!scene.passes.empty() && output_.width() != width) {
    auto out = Framebuffer::create({.width = width,
                                    .height = height,
                                    .colorFormat = GL_RGBA8,
                                    .depth = FramebufferDesc::Depth::None});
    if (!out) return out.error();
    output_ = std::move(*out);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return {};
}

// Each channel's texture bound to its unit (the 3D picture in linear light for "scene": the
// linear target before the post pass, or the sRGB output, decoded as it is sampled).
void ScreenPasses::bindChannels(const Scene& scene, size_t i, SceneGpu& gpu,
                                const FrameTargets& targets, const Texture2D* given,
                                FeedContext& context) const {
  const ScreenPass& pass = scene.passes[i];
  const std::array<SamplerName, 4>& samplers = samplers_[i];
  for (size_t c = 0; c < pass.channels.size() && c < 4; ++c) {
    const PassChannel& channel = pass.channels[c];
    const Texture2D* texture = &gpu.white();
    if (channel.kind == PassChannel::Kind::Pass && !readsCube(scene, channel))
      texture =
          &buffers_[size_t(channel.index)][size_t(latest_[size_t(channel.index)])].colorTexture();
    else if (channel.kind == PassChannel::Kind::Texture)
      texture = &channelTextures_.at(channelKey(scene, channel));
    else if (channel.kind == PassChannel::Kind::Keyboard)
      texture = &keyboard_;
    else if (given)
      texture = given;
    else
      texture = targets.target() == FrameTargets::Target::Linear ? &targets.linear().colorTexture()
                                                                 : &targets.output().colorTexture();
    GLint unit = SHADELAB_UNIT_CHANNEL0 + GLint(c);
    context.channelUnits[c] = unit;
    glBindSampler(GLuint(unit), samplers[c].id());
    if (channel.kind == PassChannel::Kind::Environment) {  // on the unit's cube-map target
      gpu.sky().bind(unit);
      context.channelSizes[c] = glm::vec3(gpu.sky().size(), gpu.sky().size(), 1.0f);
      continue;
    }
    if (channel.kind == PassChannel::Kind::Volume) {  // on the unit's 3D target
      const Volume& v = scene.volumes[size_t(channel.index)];
      glActiveTexture(GLenum(GL_TEXTURE0 + unit));
      glBindTexture(GL_TEXTURE_3D, volumes_[size_t(channel.index)].id());
      context.channelSizes[c] = glm::vec3(v.width, v.height, v.depth);
      continue;
    }
    if (readsCube(scene, channel)) {  // a cube-map pass's latest
      size_t p = size_t(channel.index);
      cubes_[p][size_t(latest_[p])].bind(unit);
      context.channelSizes[c] = glm::vec3(scene.passes[p].cube, scene.passes[p].cube, 1.0f);
      continue;
    }
    if (channel.kind == PassChannel::Kind::SceneDepth) {
      glActiveTexture(GLenum(GL_TEXTURE0 + unit));
      glBindTexture(GL_TEXTURE_2D, sceneDepth_.depthTexture());
      context.channelSizes[c] = glm::vec3(sceneDepth_.width(), sceneDepth_.height(), 1.0f);
      continue;
    }
    texture->bind(unit);
    context.channelSizes[c] = glm::vec3(texture->width(), texture->height(), 1.0f);
  }
}

// A pass's feeds, resolved anew where its shaders were loaded again (an edit); null where they
// no longer resolve (a warning).
const ProgramFeeds* ScreenPasses::feedsFor(Program& program, const Scene& scene, size_t i,
                                           SceneGpu& gpu) {
  if (const ProgramFeeds* feeds = gpu.findFeeds(program.id(), -1 - int(i))) return feeds;
  const ScreenPass& pass = scene.passes[i];
  Material material = screenPassMaterial(pass);
  auto resolved = resolveFeeds(program, program.sources(), material, kPassUniforms, true);
  if (!resolved) {
    gpu.warn(fmt::format("pass '{}': {}", pass.name, resolved.error().message));
    return nullptr;
  }
  gpu.setFeeds(program.id(), -1 - int(i), std::move(*resolved));
  return gpu.findFeeds(program.id(), -1 - int(i));
}

// One pass into its other buffer (a cube-map pass: each face, shadelab_cubeFace telling which),
// which is then its latest; its levels made where a channel reads it mipmapped.
bool ScreenPasses::drawPass(const Scene& scene, size_t i, SceneGpu& gpu,
                            const FrameTargets& targets, const Texture2D* given,
                            RenderStats& stats) {
  const ScreenPass& pass = scene.passes[i];
  Program& program = gpu.program(screenPassFiles(scene, pass));
  glm::vec2 size = pass.cube ? glm::vec2(float(pass.cube))
                             : glm::vec2(targets.desc().width, targets.desc().height);
  FeedContext context{.scene = &scene, .lights = &gpu.frameLights(), .resolution = size};
  Material material = screenPassMaterial(pass);
  context.material = &material;
  bindChannels(scene, i, gpu, targets, given, context);
  program.bind();
  for (const auto& [name, value] : pass.uniforms) setCustomUniform(program, name, value);
  const ProgramFeeds* feeds = feedsFor(program, scene, i, gpu);
  if (!feeds) return false;
  applyFeeds(*feeds, context);
  size_t write = size_t(1 - latest_[i]);
  for (int face = 0; face < (pass.cube ? 6 : 1); ++face) {
    if (pass.cube) {
      cubes_[i][write].bindFace(face);
      program.set("shadelab_cubeFace", face);
    } else {
      buffers_[i][write].bind();
    }
    quad_.draw();
    stats.countQuad();
  }
  latest_[i] = int(write);
  if (mipmapped_[i] && pass.cube) {
    cubes_[i][write].makeMipmaps();
  } else if (mipmapped_[i]) {  // a channel reads it mipmapped: its levels, made from this frame
    buffers_[i][write].colorTexture().bind(0);
    glGenerateMipmap(GL_TEXTURE_2D);
  }
  return true;
}

bool ScreenPasses::draw(const Scene& scene, SceneGpu& gpu, const FrameTargets& targets,
                        const Texture2D* given, RenderStats& stats) {
  drawn_ = false;
  if (scene.passes.empty() || buffers_.size() != scene.passes.size()) return false;
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
#ifndef __EMSCRIPTEN__
  glDisable(GL_FRAMEBUFFER_SRGB);  // a pass writes what it computes
#endif
  if (sceneDepth_.id()) targets.scene().resolveTo(sceneDepth_, Framebuffer::Resolve::DepthOnly);
  showKeys(scene.inputs.keys);
  keyboardAll_.bind(SHADELAB_UNIT_KEYBOARD);
  for (size_t i = 0; i < scene.passes.size(); ++i)
    if (!drawPass(scene, i, gpu, targets, given, stats)) return false;
  int width = targets.desc().width, height = targets.desc().height;
  const Framebuffer& last = buffers_.back()[size_t(latest_.back())];
  glBindFramebuffer(GL_READ_FRAMEBUFFER, last.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, output_.id());
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (int c = 0; c < 4; ++c) {
    gpu.white().bind(SHADELAB_UNIT_CHANNEL0 + c);
    glBindSampler(GLuint(SHADELAB_UNIT_CHANNEL0 + c), 0);
  }
  drawn_ = true;
  return true;
}

const Texture2D& ScreenPasses::give(const ImageF& linear) {
  if (given_.width() != linear.width || given_.height() != linear.height)
    given_ = Texture2D::create({.width = linear.width,
                                .height = linear.height,
                                .format = GL_RGBA32F,
                                .srgb = false,
                                .mipmaps = false,
                                .anisotropy = 1.0f,
                                .wrap = GL_CLAMP_TO_EDGE});
  ImageF rgba = convertChannels(linear, 4);
  flipVertical(rgba);  // GL's rows from the bottom, as a framebuffer's
  given_.bind(0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, linear.width, linear.height, GL_RGBA, GL_FLOAT,
                  rgba.pixels.data());
  return given_;
}

}  // namespace shadelab
