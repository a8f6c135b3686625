// A cube map one draws into (a screen pass's Cube A): six square faces of one float texture,
// each with a framebuffer of its own.
#pragma once

#include <array>

#include "base/error.h"
#include "gpu/gl.h"

namespace shadelab {

class CubeTarget {
 public:
  CubeTarget() = default;
  // Faces of `size` x `size` in `format` (RGBA8 on WebGL2 where float targets are not drawable),
  // cleared to zero, linearly filtered and clamped. Fails past the driver's cube-map size.
  static Result<CubeTarget> create(int size, GLenum format = GL_RGBA16F);

  // Binds face `face` (GL's order: +x, -x, +y, -y, +z, -z) for drawing, the viewport all of it.
  void bindFace(int face) const;
  void bind(int unit) const;  // as a samplerCube
  void makeMipmaps() const;   // its levels, from the faces as they are now
  GLuint id() const { return texture_.id(); }
  int size() const { return size_; }

 private:
  TextureName texture_;
  std::array<FramebufferName, 6> faces_;
  int size_ = 0;
};

}  // namespace shadelab
