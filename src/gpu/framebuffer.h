// Render targets: color + depth-stencil, optionally multisampled (resolved by a blit).
#pragma once

#include <cassert>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/image.h"
#include "gpu/buffer.h"
#include "gpu/gl.h"
#include "gpu/texture.h"

namespace shadelab {

// Samples per pixel: `requested`, or for 0 the default — 4, or the driver's most where it has
// fewer (Mesa's softpipe has 1). Needs a current context.
inline constexpr int kDefaultMsaa = 4;
int resolveMsaa(int requested);

// The color format a target is made in: `format`, or RGBA8 where the context cannot draw into
// float formats (WebGL2 without EXT_color_buffer_float or _half_float).
GLenum drawableColorFormat(GLenum format);

struct FramebufferDesc {
  int width = 0;
  int height = 0;
  int samples = 1;                  // 1: color is a texture; more: renderbuffers, resolve to read
  GLenum colorFormat = GL_RGBA16F;  // linear HDR by default (RGBA8 on WebGL2 without
                                    // EXT_color_buffer_float or _half_float)
  // The depth buffer: none, 24 bits, or 24 bits and 8 of stencil (where planar mirrors mark
  // their pixels). Without stencil a depth write need not keep the stencil bits (cheaper on
  // llvmpipe: docs/architecture.md).
  enum class Depth { None, Depth24, Depth24Stencil8 };
  Depth depth = Depth::Depth24Stencil8;
  // With samples > 1: color a multisample texture (a shader can fetch its samples, as the
  // renderer's resolve pass does) instead of a renderbuffer. Not on ES 3.0 (WebGL2).
  bool sampledMsaa = false;
  // Single-sampled: the depth buffer a texture (nearest, clamped) that a shader samples, depth
  // in r (the "scene.depth" channel), instead of a renderbuffer.
  bool depthTexture = false;
};

class Framebuffer {
 public:
  Framebuffer() = default;
  // Fails when the size or sample count is beyond the driver's limits, or it is incomplete.
  static Result<Framebuffer> create(const FramebufferDesc& desc);

  // Binds for drawing and sets the viewport to the whole target.
  void bind() const;
  // Copies (and resolves) color, depth or both into `target`, which must be single-sampled and
  // the same size (depth: both have depth buffers of one format; each pixel takes one sample's
  // depth, which one the driver chooses).
  enum class Resolve { Color, ColorAndDepth, DepthOnly };
  void resolveTo(const Framebuffer& target, Resolve what = Resolve::Color) const;
  // Single-sampled targets only.
  const Texture2D& colorTexture() const { return assert(samples_ == 1), color_; }
  // RGBA8 contents, top row first; single-sampled targets only (GL cannot read MSAA directly).
  Image8 readPixels() const;
  // RGB as floats (linear HDR targets), top row first; single-sampled targets only.
  ImageF readPixelsLinear() const;
  // Clears the window's framebuffer (0) and scales this target's color onto all of it.
  void blitToWindow(glm::ivec2 windowSize) const;

  GLuint id() const { return name_.id(); }
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  // The multisample color texture of a target made with `sampledMsaa` (0 otherwise).
  GLuint msaaColorTexture() const { return colorMsaaTexture_.id(); }
  // The depth texture of a target made with `depthTexture` (0 otherwise).
  GLuint depthTexture() const { return depthTexture_.id(); }

 private:
  FramebufferName name_;
  Texture2D color_;
  RenderbufferName colorMsaa_;
  TextureName colorMsaaTexture_;  // sampledMsaa
  RenderbufferName depth_;
  TextureName depthTexture_;
  int width_ = 0, height_ = 0, samples_ = 1;
};

// The course template's post-processing quad: four vertices covering the viewport, with UVs.
class ScreenQuad {
 public:
  ScreenQuad() = default;
  static ScreenQuad create();
  // Draws with whatever program is bound: location 0 = vPosition (xy), 1 = vUV.
  void draw() const;

 private:
  Buffer vertices_;
  VertexArray vao_;
};

}  // namespace shadelab
