// FrameTargets: the frame's targets (by the scene's output), the MSAA resolve, the post pass
// that encodes a linear target.
#include "raster/frame_targets.h"

#include "base/color.h"

namespace shadelab {

FrameTargets FrameTargets::create(const RendererDesc& desc) {
  FrameTargets t;
  t.desc_ = desc;
  t.desc_.msaa = resolveMsaa(desc.msaa);
  // The resolve pass needs the target as a multisample texture with that many samples (GL 3.3
  // asks drivers for one at least; ES 3.0 has none).
  GLint textureSamples = 0;
#ifndef __EMSCRIPTEN__
  glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &textureSamples);
#endif
  t.resolvePass_ = desc.resolvePass && t.desc_.msaa > 1 && textureSamples >= t.desc_.msaa;
  t.quad_ = ScreenQuad::create();
  return t;
}

std::vector<ProgramFiles> FrameTargets::programFiles() const {
  std::vector<ProgramFiles> files = {kPost};
  if (resolvePass_) files.push_back(resolveFiles());
  return files;
}

void FrameTargets::adopt(std::map<ProgramFiles, Program>& programs) {
  post_ = std::move(programs.at(kPost));
  programs.erase(kPost);
  if (!resolvePass_) return;
  resolve_ = std::move(programs.at(resolveFiles()));
  programs.erase(resolveFiles());
}

std::vector<const Program*> FrameTargets::programs() const {
  if (resolvePass_) return {&post_, &resolve_};
  return {&post_};
}

// The scene's target and the output. Linear: RGBA16F, a resolve of it and an RGBA8 output for
// the post pass. Srgb: an sRGB8 target that GL encodes on write, the output itself or resolved
// into it. Display: the same in RGBA8, stored as the shaders write it.
Result<void> FrameTargets::ensure(Target target, bool resolveDepth) {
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
FrameTargets::Target FrameTargets::targetFor(const Scene& scene, bool stencilMirrors) const {
  if (scene.output == Output::Display) return Target::Display;
  // ES has no switch for the encoding, and a blit from an sRGB target to the canvas decodes it.
  if (desc_.linearTarget || kGlEs || stencilMirrors) return Target::Linear;
  return Target::Srgb;
}

ProgramFiles FrameTargets::resolveFiles() const {
  return {"post.vert", "resolve.frag", {fmt::format("{} {}", variant::samples, desc_.msaa)}};
}

// The resolve as a pass of our own (shaders/resolve.frag: the mean of each pixel's samples,
// in linear light) where there is one: on llvmpipe the driver's blit is compiled at its first
// use in every process, and this shader comes from the driver's shader cache (docs/
// architecture.md has the cost). Depth, for fur's shells, is still copied by a blit.
void FrameTargets::resolve(bool depthToo) const {
  using Resolve = Framebuffer::Resolve;
  const Framebuffer& target = resolved();
  if (!resolvePass_) {
    sceneTarget_.resolveTo(target, depthToo ? Resolve::ColorAndDepth : Resolve::Color);
    return;
  }
#ifndef __EMSCRIPTEN__  // ES 3.0 has no multisample textures: never a resolve pass there
  target.bind();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  resolve_.bind();
  glActiveTexture(GL_TEXTURE0 + SHADELAB_UNIT_SCENE_SAMPLES);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, sceneTarget_.msaaColorTexture());
  glActiveTexture(GL_TEXTURE0);
  quad_.draw();
  if (depthToo) sceneTarget_.resolveTo(target, Resolve::DepthOnly);
  glEnable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
#endif
}

// Resolved linear HDR -> output: clamp and sRGB-encode (shaders/post.frag).
void FrameTargets::post(RenderStats& stats) const {
  output_.bind();
  post_.bind();
  linear().colorTexture().bind(SHADELAB_UNIT_PIXELS);
  quad_.draw();
  stats.countQuad();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// The scene's target bound and cleared (the sRGB encoding switched on for an sRGB target).
void FrameTargets::clear(const Scene& scene) const {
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
}

}  // namespace shadelab
