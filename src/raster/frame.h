// One frame as its passes see it (raster/renderer.h): the scene, its drawables, the uploaded
// scene to draw them with, the shadows every view reads, and the frame's counts.
#pragma once

#include <vector>

#include "raster/renderer_desc.h"
#include "raster/scene_gpu.h"

namespace shadelab {

class ShadowPass;

struct RasterFrame {
  const RendererDesc& desc;
  const Scene& scene;
  const std::vector<Drawable>& drawables;
  SceneGpu& gpu;
  ShadowPass& shadows;
  RenderStats& stats;
  // The view and lights blocks for `view`, and the shadow block (its lights mirrored with it),
  // bound for every program (pass_shadows.cpp).
  void setView(const RenderView& view) const;
  float aspect() const { return float(desc.width) / float(desc.height); }
};

}  // namespace shadelab
