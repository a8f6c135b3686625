// 2D textures: from an 8-bit image (sRGB, mipmaps, anisotropic filtering) or empty render targets.
#pragma once

#include "base/image.h"
#include "gpu/gl.h"

namespace shadelab {

// Whether `format` is a floating-point internal format (RGBA16F, R32F, ...).
bool isFloatFormat(GLenum format);

struct Texture2DDesc {
  const Image8* image = nullptr;  // 1-4 channels; null: an empty texture of width x height
  int width = 0;                  // used when image is null
  int height = 0;
  GLenum format = GL_RGBA8;  // internal format when image is null
  bool srgb = true;          // image holds color: sampling decodes sRGB to linear
  bool mipmaps = true;
  float anisotropy = 8.0f;  // clamped to the driver's maximum; 1 turns it off
  bool nearest = false;     // the nearest texel, no mipmaps (hard-edged cells)
  GLenum wrap = GL_REPEAT;
};

class Texture2D {
 public:
  Texture2D() = default;
  static Texture2D create(const Texture2DDesc& desc);

  void bind(int unit) const;
  GLuint id() const { return name_.id(); }
  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }  // of the image it was made from (0: a target)
  // Anisotropic filtering off (1 sample) or back at the texture's own (where it has any): the
  // tracer's records pass filters along the footprint itself (llvmpipe's anisotropic filter
  // takes the footprint from the fragment's neighbours even for textureGrad).
  void setAnisotropic(bool on) const;

 private:
  TextureName name_;
  int width_ = 0;
  int height_ = 0;
  int channels_ = 0;
  float anisotropy_ = 1.0f;
};

}  // namespace shadelab
