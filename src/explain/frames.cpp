// A built scene's frames drawn headless (explain/frames.h).
#include "explain/frames.h"

#include <cassert>

#include "gpu/context.h"
#include "raster/renderer.h"
#include "scene/system_values.h"

namespace shadelab {

void advanceFrame(const SceneSpec& spec, const Params& params, Scene& scene, float time, int f,
                  float fps, std::time_t started) {
  if (f > 0) {  // frame 0 is the scene as built, at `time`
    float t = time + float(f) / fps;
    poseScene(spec, scene, params, t);
    scene.time = t;
  }
  scene.inputs.frame = f;
  scene.inputs.timeDelta = 1.0f / fps;
  scene.inputs.date = shadertoyDate(started, float(f) / fps);  // iDate: the clock
}

Result<Image8> rasterizeFrames(FramesDesc d) {
  assert(d.spec && d.params);
  auto context = createHeadlessContext({});
  if (!context) return context.error();
  auto renderer =
      Renderer::create({.shaderDir = d.shaderDir, .width = d.size.x, .height = d.size.y});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(d.scene); !r) return r.error();
  const std::time_t started = std::time(nullptr);
  for (int f = 0; f < d.frames; ++f) {
    advanceFrame(*d.spec, *d.params, d.scene, d.time, f, d.fps, started);
    renderer->render(d.scene);
    if (d.eachFrame)
      if (auto r = d.eachFrame(renderer->readback()); !r) return r.error();
  }
  return renderer->readback();
}

Result<Image8> rasterize(const Scene& scene, glm::ivec2 size, const std::string& shaderDir) {
  auto context = createHeadlessContext({});
  if (!context) return context.error();
  auto renderer = Renderer::create({.shaderDir = shaderDir, .width = size.x, .height = size.y});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(scene); !r) return r.error();
  renderer->render(scene);
  return renderer->readback();
}

}  // namespace shadelab
