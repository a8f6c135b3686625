// The shadow maps' debug views (Scene::shadowSettings.debug, docs/shading.md "Shadows"): one
// light's map drawn over the screen, its lit mask on every surface, or its maps' frusta over
// the shaded picture. Their programs are made on first use.
#include <algorithm>
#include <array>

#include <glm/matrix.hpp>

#include "raster/pass_shadow_debug.h"
#include "raster/pass_shadows.h"

namespace shadelab {

namespace {

// The twelve edges of each layer's clip-space cube, taken back to world space: a line list.
std::vector<glm::vec3> frustumEdges(const glm::mat4* matrices, int layers) {
  std::vector<glm::vec3> points;
  for (int layer = 0; layer < layers; ++layer) {
    glm::mat4 toWorld = glm::inverse(matrices[layer]);
    std::array<glm::vec3, 8> corners;
    for (int c = 0; c < 8; ++c) {
      glm::vec4 p = toWorld * glm::vec4((c & 1) ? 1.0f : -1.0f, (c & 2) ? 1.0f : -1.0f,
                                        (c & 4) ? 1.0f : -1.0f, 1.0f);
      corners[size_t(c)] = glm::vec3(p) / p.w;
    }
    for (int c = 0; c < 8; ++c)
      for (int bit : {1, 2, 4})
        if (!(c & bit)) {
          points.push_back(corners[size_t(c)]);
          points.push_back(corners[size_t(c | bit)]);
        }
  }
  return points;
}

}  // namespace

ShadowDebugPass ShadowDebugPass::create() {
  ShadowDebugPass pass;
  pass.quad_ = ScreenQuad::create();
  return pass;
}

Program* ShadowDebugPass::program(const SceneGpu& gpu, const ProgramFiles& files) {
  auto it = programs_.find(files);
  if (it == programs_.end()) {
    auto program = gpu.loadProgram(files);
    if (!program) return nullptr;  // our own shaders: the view is left as it is should one fail
    it = programs_.emplace(files, std::move(*program)).first;
  }
  return &it->second;
}

// The features the debug programs compile in besides the maps (their shaders define those):
// the frame's light types.
static std::vector<std::string> debugDefines(FrameFeatures features) {
  std::vector<std::string> defines;
  if (features.lightTypes) defines.push_back(variant::lightTypes);
  return defines;
}

void ShadowDebugPass::draw(const RasterFrame& frame) {
  const Scene& scene = frame.scene;
  ShadowDebug debug = scene.shadowSettings.debug;
  int lights = frame.shadows.lights();
  if (debug == ShadowDebug::Off || lights == 0) return;
  int light = std::clamp(scene.shadowSettings.debugLight, 0, std::max(lights - 1, 0));
  std::vector<std::string> defines = debugDefines(frame.gpu.features());
  if (debug == ShadowDebug::Map) {
    Program* map = program(frame.gpu, {"post.vert", "shadow_map_view.frag", defines});
    if (!map) return;
    glDisable(GL_DEPTH_TEST);
    map->bind();
    map->set("debugLight", light);
    quad_.draw();
    frame.stats.countQuad();
    glEnable(GL_DEPTH_TEST);
  } else if (debug == ShadowDebug::Mask) {
    Program* mask = program(frame.gpu, {"diffuse.vert", "shadow_mask.frag", defines});
    if (!mask) return;
    mask->bind();
    mask->set("debugLight", light);
    glm::mat4 viewProj = scene.camera.projection(frame.aspect()) * scene.camera.view();
    for (const Drawable& d : frame.drawables) {
      SceneGpu::setTransforms(*mask, viewProj, d.world);
      frame.gpu.mesh(d).draw();
      frame.stats.count(frame.gpu.mesh(d));
    }
  } else {
    drawFrusta(frame, light);
  }
}

void ShadowDebugPass::drawFrusta(const RasterFrame& frame, int light) {
  Program* lines = program(frame.gpu, {"shadow_frustum.vert", "shadow_frustum.frag", {}});
  if (!lines) return;
  const ShadowBlock& block = frame.shadows.block();
  int first = int(block.shadowLight[size_t(light)].w);
  std::vector<glm::vec3> points =
      frustumEdges(&block.shadowMatrix[first], shadowLayers(frame.shadows.type(light)));
  if (!frustumLines_.id()) {
    frustumLines_ = Buffer::create({.data = std::as_bytes(std::span(points))});
    frustumArray_ = VertexArray::create();
    frustumArray_.setAttribute(0, frustumLines_, 3);
  } else {
    frustumLines_.update(std::as_bytes(std::span(points)), GL_DYNAMIC_DRAW);
  }
  glDisable(GL_DEPTH_TEST);
  lines->bind();
  frustumArray_.bind();
  glDrawArrays(GL_LINES, 0, GLsizei(points.size()));
  glBindVertexArray(0);
  ++frame.stats.drawCalls;
  glEnable(GL_DEPTH_TEST);
}

}  // namespace shadelab
