// The sky's pass: a screen quad at the far plane, each pixel looking up its view direction.
#include "raster/pass_sky.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

// Whether no pixel of a view `height` pixels high through `projection` can minify a cube map
// of `faceSize` texels: the largest angle a pixel spans (at the centre, 2 tan(fov/2) / height)
// times the most a face's coordinates change with the angle (under 4, at a face's corner) in
// texels is at most one texel a pixel.
bool skyMagnified(int faceSize, const glm::mat4& projection, int height) {
  float tanHalf = projection[1][1] != 0.0f ? 1.0f / std::abs(projection[1][1]) : 1e9f;
  return 4.0f * float(faceSize) * tanHalf / float(std::max(1, height)) <= 1.0f;
}

SkyPass SkyPass::create() {
  SkyPass pass;
  pass.quad_ = ScreenQuad::create();
  return pass;
}

void SkyPass::adopt(std::map<ProgramFiles, Program>& programs) {
  sky_ = std::move(programs.at(kProgram));
  programs.erase(kProgram);
  level0_ = Program();
  level0Failed_ = false;
}

// The sky where nothing was drawn: a screen quad at the far plane, each pixel looking up its
// view direction (mirrored in a mirror's view).
void SkyPass::draw(const RasterFrame& frame, const RenderView& view) {
  if (!frame.gpu.hasEnvironment()) return;
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  // Where the view magnifies the whole cube, the variant that reads level 0 alone (the same
  // picture: the filter reads nothing else there), made on first use.
  GLint viewport[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, viewport);
  bool magnified = skyMagnified(frame.gpu.environment().size(), view.projection, viewport[3]);
  if (magnified && !level0_.id() && !level0Failed_) {
    auto program = frame.gpu.loadProgram({"sky.vert", "sky.frag", {variant::skyLevel0}});
    level0Failed_ = !program;  // our own shader: the plain sky should it fail
    if (program) level0_ = std::move(*program);
  }
  (magnified && level0_.id() ? level0_ : sky_).bind();  // the view block: transform, intensity
  quad_.draw();
  frame.stats.countQuad();
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

}  // namespace shadelab
