// Renderer: screen passes (Scene::passes, docs/foreign-shaders.md) after the 3D picture — each a
// fragment shader over the screen quad into a floating-point buffer of its own, two of them so
// that a pass can read its previous frame; the last pass's buffer is the picture, copied as it
// is (display-referred) into an RGBA8 target.
#include "raster/renderer.h"

namespace shadelab {

namespace {

constexpr const char* kScreenVertexShader = "screen.vert";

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

ProgramFiles Renderer::passFiles(const ScreenPass& pass) {
  ProgramFiles files{
      .vertex = kScreenVertexShader, .fragment = pass.fragment, .defines = pass.defines};
  files.defines.push_back(kPlatformDefine);
  return files;
}

Material Renderer::passMaterial(const ScreenPass& pass) {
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

// The passes' feeds (their errors fail upload(), their warnings are the scene's) and buffers,
// cleared: feedback starts from zero.
Result<void> Renderer::preparePasses(const Scene& scene) {
  passBuffers_.clear();
  passLatest_.assign(scene.passes.size(), 0);
  passesDrawn_ = false;
  for (size_t i = 0; i < scene.passes.size(); ++i) {
    const ScreenPass& pass = scene.passes[i];
    auto it = programs_.find(passFiles(pass));
    if (it == programs_.end()) continue;
    Material material = passMaterial(pass);
    auto feeds = resolveFeeds(it->second, it->second.sources(), material, {}, /*screen=*/true);
    if (!feeds) return makeError("pass '{}': {}", pass.name, feeds.error().message);
    for (const std::string& w : feeds->warnings) warnings_.push_back(w);
    feeds_[{it->second.id(), -1 - int(i)}] = std::move(*feeds);
    auto buffers = passBuffers(desc_.width, desc_.height);
    if (!buffers) return buffers.error();
    passBuffers_.push_back(std::move(*buffers));
  }
  // A texture channel shows the image upright, as Shadertoy's do (its textures' vflip): row 0
  // of the image, its top, at the top of the channel.
  channelTextures_.clear();
  for (const ScreenPass& pass : scene.passes)
    for (const PassChannel& c : pass.channels)
      if (c.kind == PassChannel::Kind::Texture && !channelTextures_.count(c.index)) {
        const Texture& t = scene.textures[size_t(c.index)];
        Image8 upright = t.image;
        flipVertical(upright);
        channelTextures_.emplace(c.index, Texture2D::create({.image = &upright, .srgb = t.srgb}));
      }
  sceneDepth_ = Framebuffer();
  bool depth = false;
  for (const ScreenPass& pass : scene.passes)
    for (const PassChannel& c : pass.channels) depth |= c.kind == PassChannel::Kind::SceneDepth;
  if (depth) {  // in the scene target's depth format, as the copy (a blit) requires
    auto fb = Framebuffer::create({.width = desc_.width,
                                   .height = desc_.height,
                                   .colorFormat = GL_RGBA8,
                                   .depth = target_ == Target::Linear
                                                ? FramebufferDesc::Depth::Depth24Stencil8
                                                : FramebufferDesc::Depth::Depth24,
                                   .depthTexture = true});
    if (!fb) return fb.error();
    sceneDepth_ = std::move(*fb);
  }
  if (!scene.passes.empty() && passOutput_.width() != desc_.width) {
    auto out = Framebuffer::create({.width = desc_.width,
                                    .height = desc_.height,
                                    .colorFormat = GL_RGBA8,
                                    .depth = FramebufferDesc::Depth::None});
    if (!out) return out.error();
    passOutput_ = std::move(*out);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return {};
}

// The 3D picture in linear light, for the "scene" channel: the linear target before the post
// pass, or the sRGB output (decoded as it is sampled).
const Texture2D& Renderer::scenePicture() const {
  if (pictureGiven_) return givenPicture_;
  if (target_ == Target::Linear) return (desc_.msaa > 1 ? resolved_ : sceneTarget_).colorTexture();
  return output().colorTexture();
}

void Renderer::passScreen(const Scene& scene) {
  passesDrawn_ = false;
  if (scene.passes.empty() || passBuffers_.size() != scene.passes.size()) return;
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
#ifndef __EMSCRIPTEN__
  glDisable(GL_FRAMEBUFFER_SRGB);  // a pass writes what it computes
#endif
  if (sceneDepth_.id()) sceneTarget_.resolveTo(sceneDepth_, Framebuffer::Resolve::DepthOnly);
  for (size_t i = 0; i < scene.passes.size(); ++i) {
    const ScreenPass& pass = scene.passes[i];
    Program& program = programs_.at(passFiles(pass));
    FeedContext context{.scene = &scene,
                        .lights = &frameLights_,
                        .resolution = glm::vec2(desc_.width, desc_.height)};
    Material material = passMaterial(pass);
    context.material = &material;
    for (size_t c = 0; c < pass.channels.size() && c < 4; ++c) {
      const PassChannel& channel = pass.channels[c];
      const Texture2D* texture = &white_;
      if (channel.kind == PassChannel::Kind::Pass)
        texture = &passBuffers_[size_t(channel.index)][size_t(passLatest_[size_t(channel.index)])]
                       .colorTexture();
      else if (channel.kind == PassChannel::Kind::Texture)
        texture = &channelTextures_.at(channel.index);
      else
        texture = &scenePicture();
      GLint unit = SHADELAB_UNIT_CHANNEL0 + GLint(c);
      context.channelUnits[c] = unit;
      if (channel.kind == PassChannel::Kind::SceneDepth) {
        glActiveTexture(GLenum(GL_TEXTURE0 + unit));
        glBindTexture(GL_TEXTURE_2D, sceneDepth_.depthTexture());
        context.channelSizes[c] = glm::vec3(sceneDepth_.width(), sceneDepth_.height(), 1.0f);
        continue;
      }
      texture->bind(unit);
      context.channelSizes[c] = glm::vec3(texture->width(), texture->height(), 1.0f);
    }
    int write = 1 - passLatest_[i];
    passBuffers_[i][size_t(write)].bind();
    program.bind();
    for (const auto& [name, value] : pass.uniforms) setCustomUniform(program, name, value);
    applyFeeds(feeds_.at({program.id(), -1 - int(i)}), context);
    quad_.draw();
    stats_.drawCalls += 1;
    stats_.triangles += 2;
    passLatest_[i] = write;
  }
  const Framebuffer& last = passBuffers_.back()[size_t(passLatest_.back())];
  glBindFramebuffer(GL_READ_FRAMEBUFFER, last.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, passOutput_.id());
  glBlitFramebuffer(0, 0, desc_.width, desc_.height, 0, 0, desc_.width, desc_.height,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (int c = 0; c < 4; ++c) white_.bind(SHADELAB_UNIT_CHANNEL0 + c);
  passesDrawn_ = true;
  passDone("passes");
}

Image8 Renderer::passesOver(const Scene& scene, const ImageF& linear) {
  if (givenPicture_.width() != linear.width || givenPicture_.height() != linear.height)
    givenPicture_ = Texture2D::create({.width = linear.width,
                                       .height = linear.height,
                                       .format = GL_RGBA32F,
                                       .srgb = false,
                                       .mipmaps = false,
                                       .anisotropy = 1.0f,
                                       .wrap = GL_CLAMP_TO_EDGE});
  ImageF rgba = convertChannels(linear, 4);
  flipVertical(rgba);  // GL's rows from the bottom, as a framebuffer's
  givenPicture_.bind(0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, linear.width, linear.height, GL_RGBA, GL_FLOAT,
                  rgba.pixels.data());
  if (sceneDepth_.id()) {  // the depth is the scene's geometry: the rasterizer's is the tracer's
    skipPasses_ = true;
    render(scene);
    skipPasses_ = false;
  }
  pictureGiven_ = true;
  passScreen(scene);
  pictureGiven_ = false;
  return readback();
}

}  // namespace shadelab
