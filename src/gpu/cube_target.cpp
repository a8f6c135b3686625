// Cube maps drawn into (gpu/cube_target.h).
#include "gpu/cube_target.h"

#include "gpu/framebuffer.h"

namespace shadelab {

Result<CubeTarget> CubeTarget::create(int size, GLenum format) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &maxSize);
  if (size < 1 || size > maxSize)
    return makeError("cube map of {0}x{0} per face is outside what the driver supports (1 to {1})",
                     size, maxSize);
  format = drawableColorFormat(format);
  bool half = format == GL_RGBA16F, full = format == GL_RGBA32F;
  CubeTarget cube;
  cube.size_ = size;
  GLuint id = 0;
  glGenTextures(1, &id);
  cube.texture_ = TextureName(id);
  glBindTexture(GL_TEXTURE_CUBE_MAP, id);
  for (int f = 0; f < 6; ++f)
    glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GLint(format), size, size, 0,
                 GL_RGBA,
                 half   ? GL_HALF_FLOAT
                 : full ? GL_FLOAT
                        : GL_UNSIGNED_BYTE,
                 nullptr);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  for (int f = 0; f < 6; ++f) {
    GLuint fb = 0;
    glGenFramebuffers(1, &fb);
    cube.faces_[size_t(f)] = FramebufferName(fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                           GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), id, 0);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      return makeError("cube map face {} ({}x{}) is incomplete as a target (status 0x{:x})", f,
                       size, size, status);
    }
    glViewport(0, 0, size, size);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return cube;
}

void CubeTarget::bindFace(int face) const {
  glBindFramebuffer(GL_FRAMEBUFFER, faces_[size_t(face)].id());
  glViewport(0, 0, size_, size_);
}

void CubeTarget::bind(int unit) const {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture_.id());
}

void CubeTarget::makeMipmaps() const {
  bind(0);
  glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
}

}  // namespace shadelab
