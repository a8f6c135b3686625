// The planar mirrors' pass (pass_mirrors.cpp, slides 38-42): each mirror's reflection — through
// the stencil buffer, or into a texture its surface looks up — then the mirrors' surfaces.
#pragma once

#include <functional>
#include <vector>

#include "gpu/framebuffer.h"
#include "raster/frame.h"

namespace shadelab {

class MirrorPass {
 public:
  // The texture method's targets, made on first use (upload() of a scene with such mirrors).
  Result<void> ensureTarget(const RendererDesc& desc);
  // Draws the world (opaque, sky, fur) as a view sees it: a mirror's reflection.
  using DrawWorld = std::function<void(const RenderView& view)>;
  // `target`: the scene's target, bound again after a texture reflection.
  void draw(const RasterFrame& frame, const RenderView& direct, const Framebuffer& target,
            const DrawWorld& drawWorld);

 private:
  void drawReflection(const RasterFrame& frame, const RenderView& direct, int mirror,
                      const DrawWorld& drawWorld);
  void drawStencil(const RasterFrame& frame, const RenderView& direct,
                   const std::vector<int>& mirrors, const DrawWorld& drawWorld);
  void drawTextures(const RasterFrame& frame, const RenderView& direct, const Framebuffer& target,
                    const std::vector<int>& mirrors, const DrawWorld& drawWorld);

  Framebuffer reflectionMsaa_;  // MirrorMethod::Texture: the mirrored scene, made on first use
  Framebuffer reflection_;      // ... resolved into a texture the mirror samples
};

}  // namespace shadelab
