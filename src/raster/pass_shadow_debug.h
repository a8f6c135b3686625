// The shadow maps' debug views (pass_shadow_debug.cpp, Scene::shadowSettings.debug): one
// light's map over the screen, its lit mask on every surface, or its maps' frusta.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/framebuffer.h"
#include "gpu/program.h"
#include "raster/frame.h"

namespace shadelab {

class ShadowDebugPass {
 public:
  static ShadowDebugPass create();
  // Map and mask replace the picture; the frusta are drawn over it (before the resolve).
  void draw(const RasterFrame& frame);
  void forgetPrograms() { programs_.clear(); }  // reloadShaders(): made again on first use

 private:
  Program* program(const SceneGpu& gpu, const ProgramFiles& files);  // null should it fail
  void drawFrusta(const RasterFrame& frame, int light);

  std::map<ProgramFiles, Program> programs_;  // made on first use
  Buffer frustumLines_;                       // shadow.debug=frustum: the edges
  VertexArray frustumArray_;
  ScreenQuad quad_;
};

}  // namespace shadelab
