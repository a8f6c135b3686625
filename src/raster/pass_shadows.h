// The shadow pass (pass_shadows.cpp): each light's depth map, drawn before the views, and the
// shadow block every view's programs read them by.
#pragma once

#include <array>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/program.h"
#include "gpu/shadow_maps.h"
#include "raster/frame.h"

namespace shadelab {

// The shadow map layers a light of this type needs: a point light's six cube faces, else one.
int shadowLayers(LightType type);

class ShadowPass {
 public:
  // The 1-texel maps bound while there are none; fails where the driver refuses them.
  static Result<ShadowPass> create();
  static inline const ProgramFiles kProgram{"shadow.vert", "shadow.frag"};
  void adopt(std::map<ProgramFiles, Program>& programs);  // reloadShaders() rebuilt kProgram

  // The maps of the lights that are on, when the scene has shadows (or a debug view shows them).
  void draw(const RasterFrame& frame);
  // Fills and binds the shadow block for `view` and binds the maps.
  void bindView(const RenderView& view);

  int lights() const { return lights_; }  // lights with maps this frame
  LightType type(int light) const { return types_[size_t(light)]; }
  const ShadowBlock& block() const { return block_; }

 private:
  // The program and maps, made or resized for these lights; false where the driver refuses.
  bool prepare(const SceneGpu& gpu, const ShadowSettings& settings,
               const std::vector<Light>& lights);

  Program program_;  // made on the first frame with shadows
  ShadowMaps maps_;
  ShadowMaps noMaps_;  // 1 texel, bound when there are none (the sampler wants a texture)
  Buffer buffer_;
  ShadowBlock block_;
  int lights_ = 0;
  std::array<LightType, kMaxLights> types_{};
};

}  // namespace shadelab
