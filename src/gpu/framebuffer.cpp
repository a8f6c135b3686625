// Framebuffers and the screen quad.
#include "gpu/framebuffer.h"

#include <algorithm>
#include <array>

namespace shadelab {

int resolveMsaa(int requested) {
  if (requested != 0) return requested;
  GLint maxSamples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  return std::max(1, std::min(kDefaultMsaa, int(maxSamples)));
}

// WebGL2 renders into float targets only with EXT_color_buffer_float (or _half_float): without
// either, the linear target is RGBA8 — clamped to 0..1 and 8-bit before the post pass (darker
// gradients band, lights above 1 clip).
GLenum drawableColorFormat(GLenum format) {
  if (kGlEs && isFloatFormat(format) && !hasGlExtension("GL_EXT_color_buffer_float") &&
      !hasGlExtension("GL_EXT_color_buffer_half_float"))
    return GL_RGBA8;
  return format;
}

namespace {

RenderbufferName makeRenderbuffer(const FramebufferDesc& desc, GLenum format) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (desc.samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, desc.samples, format, desc.width,
                                     desc.height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, desc.width, desc.height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return RenderbufferName(rb);
}

#ifndef __EMSCRIPTEN__
// A multisampled color texture, for a resolve pass that reads the samples.
TextureName multisampleTexture(const FramebufferDesc& desc, GLenum format) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture);
  // Fixed sample locations: the depth renderbuffer beside it has them.
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, desc.samples, format, desc.width, desc.height,
                          GL_TRUE);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  return TextureName(texture);
}
#endif

// A depth (and stencil) texture of the target's size, read as the nearest texel.
TextureName makeDepthTexture(const FramebufferDesc& desc, bool stencil) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  TextureName name(texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24, desc.width,
               desc.height, 0, stencil ? GL_DEPTH_STENCIL : GL_DEPTH_COMPONENT,
               stencil ? GL_UNSIGNED_INT_24_8 : GL_UNSIGNED_INT, nullptr);
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
    glTexParameteri(GL_TEXTURE_2D, p, GL_NEAREST);
  for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T})
    glTexParameteri(GL_TEXTURE_2D, p, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return name;
}

}  // namespace

Result<Framebuffer> Framebuffer::create(const FramebufferDesc& desc) {
  GLint maxSize = 0, maxSamples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (desc.width < 1 || desc.height < 1 || desc.width > maxSize || desc.height > maxSize)
    return makeError("render target {}x{} is outside what the driver supports (1 to {} per side)",
                     desc.width, desc.height, maxSize);
  if (desc.samples < 1 || desc.samples > maxSamples)
    return makeError("{} samples per pixel requested; the driver supports 1 to {}", desc.samples,
                     maxSamples);

  GLenum colorFormat = drawableColorFormat(desc.colorFormat);

  Framebuffer fb;
  fb.width_ = desc.width;
  fb.height_ = desc.height;
  fb.samples_ = desc.samples;
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  fb.name_ = FramebufferName(id);
  glBindFramebuffer(GL_FRAMEBUFFER, id);
  if (desc.samples > 1 && desc.sampledMsaa && !kGlEs) {
#ifndef __EMSCRIPTEN__
    fb.colorMsaaTexture_ = multisampleTexture(desc, colorFormat);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                           fb.colorMsaaTexture_.id(), 0);
#endif
  } else if (desc.samples > 1) {
    fb.colorMsaa_ = makeRenderbuffer(desc, colorFormat);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              fb.colorMsaa_.id());
  } else {
    fb.color_ = Texture2D::create({.width = desc.width,
                                   .height = desc.height,
                                   .format = colorFormat,
                                   .mipmaps = false,
                                   .anisotropy = 1.0f,
                                   .wrap = GL_CLAMP_TO_EDGE});
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, fb.color_.id(), 0);
  }
  if (desc.depth != FramebufferDesc::Depth::None && desc.depthTexture && desc.samples == 1) {
    bool stencil = desc.depth == FramebufferDesc::Depth::Depth24Stencil8;
    fb.depthTexture_ = makeDepthTexture(desc, stencil);
    glFramebufferTexture2D(GL_FRAMEBUFFER,
                           stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                           GL_TEXTURE_2D, fb.depthTexture_.id(), 0);
  } else if (desc.depth != FramebufferDesc::Depth::None) {
    bool stencil = desc.depth == FramebufferDesc::Depth::Depth24Stencil8;
    fb.depth_ = makeRenderbuffer(desc, stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER,
                              stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                              GL_RENDERBUFFER, fb.depth_.id());
  }
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return makeError("render target {}x{} ({} samples) is incomplete (status 0x{:x})", desc.width,
                     desc.height, desc.samples, status);
  return fb;
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, name_.id());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolveTo(const Framebuffer& target, Resolve what) const {
  bool depth = what != Resolve::Color;
  assert(!depth || (depth_.id() && (target.depth_.id() || target.depthTexture_.id())));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, name_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.id());
  GLbitfield mask =
      (what != Resolve::DepthOnly ? GL_COLOR_BUFFER_BIT : 0u) | (depth ? GL_DEPTH_BUFFER_BIT : 0u);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, target.width_, target.height_, mask, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

namespace {

template <class T>
ImageT<T> readColor(GLuint framebuffer, int width, int height, int channels, GLenum format,
                    GLenum type) {
  ImageT<T> image = ImageT<T>::create(width, height, channels);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, format, type, image.pixels.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  flipVertical(image);  // GL reads the bottom row first
  return image;
}

}  // namespace

void Framebuffer::blitToWindow(glm::ivec2 windowSize) const {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glViewport(0, 0, windowSize.x, windowSize.y);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, name_.id());
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, windowSize.x, windowSize.y, GL_COLOR_BUFFER_BIT,
                    GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image8 Framebuffer::readPixels() const {
  return readColor<uint8_t>(name_.id(), width_, height_, 4, GL_RGBA, GL_UNSIGNED_BYTE);
}

ImageF Framebuffer::readPixelsLinear() const {
  // RGBA, the one float format ES 3.0 (with EXT_color_buffer_float) is sure to read.
  ImageF rgba = readColor<float>(name_.id(), width_, height_, 4, GL_RGBA, GL_FLOAT);
  ImageF rgb = ImageF::create(width_, height_, 3);
  for (size_t i = 0, n = size_t(width_) * size_t(height_); i < n; ++i)
    for (size_t c = 0; c < 3; ++c) rgb.pixels[i * 3 + c] = rgba.pixels[i * 4 + c];
  return rgb;
}

ScreenQuad ScreenQuad::create() {
  // x, y, u, v as a triangle strip.
  static constexpr std::array<float, 16> kVertices = {-1, -1, 0, 0, 1, -1, 1, 0,
                                                      -1, 1,  0, 1, 1, 1,  1, 1};
  ScreenQuad quad;
  quad.vertices_ = Buffer::create({.data = std::as_bytes(std::span(kVertices))});
  quad.vao_ = VertexArray::create();
  quad.vao_.setAttribute(0, quad.vertices_, 2, 4 * sizeof(float), 0);
  quad.vao_.setAttribute(1, quad.vertices_, 2, 4 * sizeof(float), 2 * sizeof(float));
  return quad;
}

void ScreenQuad::draw() const {
  vao_.bind();
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
}

}  // namespace shadelab
