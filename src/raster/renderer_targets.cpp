// Renderer: the frame's targets (by the scene's output), the MSAA resolve, the post pass that
// encodes a linear target, and reading the picture back.
#include "raster/renderer.h"

#include "base/color.h"

namespace shadelab {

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

ProgramFiles Renderer::resolveFiles() const {
  return {"post.vert", "resolve.frag", {fmt::format("{} {}", variant::samples, desc_.msaa)}};
}

// The resolve as a pass of our own (shaders/resolve.frag: the mean of each pixel's samples,
// in linear light) where there is one: on llvmpipe the driver's blit is compiled at its first
// use in every process, and this shader comes from the driver's shader cache (docs/
// architecture.md has the cost). Depth, for fur's shells, is still copied by a blit.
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
  if (target_ != Target::Linear || passesDrawn_) {
    Image8 srgb = readback();
    ImageF linear = ImageF::create(srgb.width, srgb.height, 3);
    for (size_t i = 0; i < srgb.pixels.size(); ++i)
      linear.pixels[i] = srgb8ToLinear(srgb.pixels[i]);
    return linear;
  }
  return (desc_.msaa > 1 ? resolved_ : sceneTarget_).readPixelsLinear();
}

}  // namespace shadelab
