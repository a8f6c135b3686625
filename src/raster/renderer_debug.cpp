// The shadow maps' debug views (Scene::shadowSettings.debug, docs/shading.md "Shadows"): one
// light's map drawn over the screen, its lit mask on every surface, or its maps' frusta over
// the shaded picture. Their programs are made on first use.
#include <algorithm>
#include <array>

#include <glm/matrix.hpp>

#include "raster/renderer.h"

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

Program* Renderer::debugProgram(const ProgramFiles& files) {
  auto it = debugPrograms_.find(files);
  if (it == debugPrograms_.end()) {
    auto program = loadProgram(files);
    if (!program) return nullptr;  // our own shaders: the view is left as it is should one fail
    it = debugPrograms_.emplace(files, std::move(*program)).first;
  }
  return &it->second;
}

// The features the debug programs compile in besides the maps (their shaders define those):
// the frame's light types.
std::vector<std::string> Renderer::debugDefines() const {
  std::vector<std::string> defines;
  if (features_.lightTypes) defines.push_back(variant::lightTypes);
  return defines;
}

int Renderer::debugLight(const Scene& scene) const {
  return std::clamp(scene.shadowSettings.debugLight, 0, std::max(shadowLights_ - 1, 0));
}

// Map and mask replace the picture; the frusta are drawn over it (before the resolve).
void Renderer::passShadowDebug(const Scene& scene, const std::vector<Drawable>& drawables) {
  ShadowDebug debug = scene.shadowSettings.debug;
  if (debug == ShadowDebug::Off || shadowLights_ == 0) return;
  int light = debugLight(scene);
  if (debug == ShadowDebug::Map) {
    Program* map = debugProgram({"post.vert", "shadow_map_view.frag", debugDefines()});
    if (!map) return;
    glDisable(GL_DEPTH_TEST);
    map->bind();
    map->set("debugLight", light);
    quad_.draw();
    stats_.drawCalls += 1;
    stats_.triangles += 2;
    glEnable(GL_DEPTH_TEST);
  } else if (debug == ShadowDebug::Mask) {
    Program* mask = debugProgram({"diffuse.vert", "shadow_mask.frag", debugDefines()});
    if (!mask) return;
    mask->bind();
    mask->set("debugLight", light);
    glm::mat4 viewProj =
        scene.camera.projection(float(desc_.width) / float(desc_.height)) * scene.camera.view();
    for (const Drawable& d : drawables) {
      setTransforms(*mask, viewProj, d.world);
      meshes_[size_t(d.node->mesh)].draw();
      count(meshes_[size_t(d.node->mesh)]);
    }
  } else {
    Program* lines = debugProgram({"shadow_frustum.vert", "shadow_frustum.frag", {}});
    if (!lines) return;
    int first = int(shadows_.shadowLight[size_t(light)].w);
    std::vector<glm::vec3> points =
        frustumEdges(&shadows_.shadowMatrix[first], shadowLayers(shadowTypes_[size_t(light)]));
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
    ++stats_.drawCalls;
    glEnable(GL_DEPTH_TEST);
  }
}

}  // namespace shadelab
