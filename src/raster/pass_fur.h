// Shell fur's pass (pass_fur.cpp, slides 54-60): each furry node's shells, inner to outer,
// blended over the sky, each drawn with the node's pose of a few frames ago.
#pragma once

#include "raster/frame.h"

namespace shadelab {

class FurPass {
 public:
  // RendererDesc::furInstancing and furCullBackShells.
  FurPass(bool instancing = true, bool cullBackShells = true)
      : instancing_(instancing), cullBackShells_(cullBackShells) {}
  // Which of a fur's layers are drawn: all of them, its skin (shell 0) or its shells.
  enum class Layers { All, Skin, Shells };
  void draw(const RasterFrame& frame, const RenderView& view, Layers layers = Layers::All) const;

 private:
  bool instancing_, cullBackShells_;
};

}  // namespace shadelab
