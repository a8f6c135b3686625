// Cube maps.
#include "gpu/cubemap.h"

#include <algorithm>
#include <cassert>

namespace shadelab {

namespace {

// Half floats end at 65504: brighter texels (a sun in an HDR file) are held there, not turned
// into infinity.
void uploadFace(GLenum target, int level, const ImageF& face) {
  assert(face.channels == 3 && face.width == face.height);
  std::vector<float> clamped(face.pixels.size());
  std::transform(face.pixels.begin(), face.pixels.end(), clamped.begin(),
                 [](float v) { return std::clamp(v, 0.0f, 65504.0f); });
  glTexImage2D(target, level, GL_RGB16F, face.width, face.height, 0, GL_RGB, GL_FLOAT,
               clamped.data());
}

}  // namespace

Cubemap Cubemap::create(const CubemapDesc& desc) {
  GLuint id = 0;
  glGenTextures(1, &id);
  Cubemap cube;
  cube.name_ = TextureName(id);
  cube.size_ = desc.faces[0]->width;
  glBindTexture(GL_TEXTURE_CUBE_MAP, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  int levels = 0;
  for (int f = 0; f < 6; ++f) {
    assert(desc.faces[size_t(f)] && desc.faces[size_t(f)]->width == cube.size_);
    ImageF level = *desc.faces[size_t(f)];
    for (int i = 0;; ++i) {
      uploadFace(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), i, level);
      levels = i;
      if (!desc.mipmaps || level.width == 1) break;
      level = halve(level);
    }
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, levels);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER,
                  desc.mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  return cube;
}

void Cubemap::bind(int unit) const {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_CUBE_MAP, name_.id());
}

}  // namespace shadelab
