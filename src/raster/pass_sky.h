// The sky's pass (pass_sky.cpp): where nothing was drawn, each pixel looks up its view
// direction in the environment (mirrored in a mirror's view).
#pragma once

#include <map>

#include "gpu/framebuffer.h"
#include "gpu/program.h"
#include "raster/frame.h"

namespace shadelab {

// Whether no pixel of a view `height` pixels high through `projection` can minify a cube map of
// `faceSize` texels a side (the sky pass then reads level 0 alone: the same picture, cheaper).
bool skyMagnified(int faceSize, const glm::mat4& projection, int height);

class SkyPass {
 public:
  static SkyPass create();
  static inline const ProgramFiles kProgram{"sky.vert", "sky.frag"};
  // Its program from those loaded (create(), reloadShaders()); the level-0 variant is made
  // again on first use.
  void adopt(std::map<ProgramFiles, Program>& programs);
  const Program& program() const { return sky_; }
  void draw(const RasterFrame& frame,
            const RenderView& view);  // the view block holds its transform

 private:
  Program sky_;
  Program level0_;  // the variant reading level 0 alone, made on first use
  bool level0Failed_ = false;
  ScreenQuad quad_;
};

}  // namespace shadelab
