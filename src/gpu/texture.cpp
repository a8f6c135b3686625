// 2D textures.
#include "gpu/texture.h"

#include <algorithm>

namespace shadelab {

bool isFloatFormat(GLenum f) {
  return f == GL_RGBA16F || f == GL_RGBA32F || f == GL_RGB16F || f == GL_RGB32F || f == GL_R32F ||
         f == GL_RG16F || f == GL_R16F;
}

namespace {

// GL 3.3 core has no one- or two-channel sRGB formats: such images are widened to RGB(A).
// Mipmaps are made here, not by glGenerateMipmap: sRGB-correct on every driver, the same bits
// everywhere, and llvmpipe's first glGenerateMipmap compiles shaders in every process.
int upload(const Image8& image, bool srgb, bool mipmaps) {
  Image8 level =
      srgb && image.channels < 3 ? convertChannels(image, image.channels == 2 ? 4 : 3) : image;
  static constexpr GLenum kLayout[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  static constexpr GLenum kLinear[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
  static constexpr GLenum kSrgb[] = {GL_R8, GL_RG8, GL_SRGB8, GL_SRGB8_ALPHA8};
  int c = level.channels - 1;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int i = 0;; ++i) {
    glTexImage2D(GL_TEXTURE_2D, i, GLint(srgb ? kSrgb[c] : kLinear[c]), level.width, level.height,
                 0, kLayout[c], GL_UNSIGNED_BYTE, level.pixels.data());
    if (!mipmaps || (level.width == 1 && level.height == 1)) return i;
    level = halve(level, srgb);
  }
}

}  // namespace

Texture2D Texture2D::create(const Texture2DDesc& desc) {
  GLuint id = 0;
  glGenTextures(1, &id);
  Texture2D texture;
  texture.name_ = TextureName(id);
  glBindTexture(GL_TEXTURE_2D, id);
  bool mipmaps = desc.mipmaps;
  if (desc.image) {
    texture.width_ = desc.image->width;
    texture.height_ = desc.image->height;
    texture.channels_ = desc.image->channels;
    int levels = upload(*desc.image, desc.srgb, mipmaps);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels);
  } else {
    texture.width_ = desc.width;
    texture.height_ = desc.height;
    bool isFloat = isFloatFormat(desc.format);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(desc.format), desc.width, desc.height, 0, GL_RGBA,
                 isFloat ? GL_FLOAT : GL_UNSIGNED_BYTE, nullptr);
    mipmaps = false;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(desc.wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(desc.wrap));
  if (desc.nearest) mipmaps = false;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, desc.nearest ? GL_NEAREST : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  desc.nearest ? GL_NEAREST
                  : mipmaps    ? GL_LINEAR_MIPMAP_LINEAR
                               : GL_LINEAR);
  bool anisotropic = hasGlExtension("GL_EXT_texture_filter_anisotropic") ||
                     hasGlExtension("GL_ARB_texture_filter_anisotropic");
  if (mipmaps && anisotropic && desc.anisotropy > 1.0f) {
    GLfloat maxAnisotropy = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &maxAnisotropy);
    texture.anisotropy_ = std::min(desc.anisotropy, maxAnisotropy);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, texture.anisotropy_);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

void Texture2D::setAnisotropic(bool on) const {
  if (anisotropy_ <= 1.0f) return;
  GLint bound = 0;  // the active unit's texture, bound again after
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, name_.id());
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, on ? anisotropy_ : 1.0f);
  glBindTexture(GL_TEXTURE_2D, GLuint(bound));
}

void Texture2D::bind(int unit) const {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, name_.id());
}

}  // namespace shadelab
