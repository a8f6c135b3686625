// Cube-map textures from six linear HDR faces (RGB16F, CPU-built mipmaps).
#pragma once

#include <array>

#include "base/image.h"
#include "gpu/gl.h"

namespace shadelab {

struct CubemapDesc {
  // By GL face order (+x, -x, +y, -y, +z, -z): square, same size, 3 channels, top row first.
  std::array<const ImageF*, 6> faces{};
  bool mipmaps = true;
};

class Cubemap {
 public:
  Cubemap() = default;
  // Seamless filtering across faces needs GL_TEXTURE_CUBE_MAP_SEAMLESS enabled (the Renderer does).
  static Cubemap create(const CubemapDesc& desc);

  void bind(int unit) const;
  GLuint id() const { return name_.id(); }
  int size() const { return size_; }

 private:
  TextureName name_;
  int size_ = 0;
};

}  // namespace shadelab
