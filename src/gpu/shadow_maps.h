// Shadow maps: one depth texture array (a layer per spot or directional light, six per point
// light) that shaders sample with depth comparison (sampler2DArrayShadow, in GLSL 330 and
// GLSL ES 3.00 alike), and the framebuffer that renders into one layer at a time. Soft shadows
// also read the depths themselves (a blocker search): the same texture on a second unit through
// a sampler object without comparison (sampler2DArray; GL 3.3 and WebGL2 both have them).
#pragma once

#include "base/error.h"
#include "gpu/gl.h"

namespace shadelab {

class ShadowMaps {
 public:
  ShadowMaps() = default;
  // Fails when the size is beyond the driver's limits or the target is incomplete.
  static Result<ShadowMaps> create(int size, int layers);

  // Binds layer `layer` for depth-only drawing and sets the viewport to it.
  void bindLayer(int layer) const;
  void bindTexture(int unit) const;
  // The texture on `unit` through the sampler without comparison, nearest texel.
  void bindDepths(int unit) const;
  int size() const { return size_; }
  int layers() const { return layers_; }
  bool empty() const { return layers_ == 0; }

 private:
  TextureName texture_;
  FramebufferName framebuffer_;
  SamplerName depths_;
  int size_ = 0, layers_ = 0;
};

}  // namespace shadelab
