#include "bench/gl_texture.h"

namespace shadelab {

GLuint uploadTexture2D(const Image8& image, bool srgb, float anisotropy, bool mipmaps) {
  GLuint id;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  Image8 level =
      srgb && image.channels < 3 ? convertChannels(image, image.channels == 2 ? 4 : 3) : image;
  const GLenum layout[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  const GLenum linear[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
  const GLenum color[] = {GL_R8, GL_RG8, GL_SRGB8, GL_SRGB8_ALPHA8};
  int c = level.channels - 1, levels = 0;
  for (;; ++levels) {
    glTexImage2D(GL_TEXTURE_2D, levels, GLint(srgb ? color[c] : linear[c]), level.width,
                 level.height, 0, layout[c], GL_UNSIGNED_BYTE, level.pixels.data());
    if (!mipmaps || (level.width == 1 && level.height == 1)) break;
    level = halve(level, srgb);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (mipmaps && anisotropy > 1.0f)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
  return id;
}

}  // namespace shadelab
