// Test helpers: a demo's scene from --set style assignments, and one frame of it rendered.
#pragma once

#include <string>
#include <vector>

#include "demos/demo.h"
#include "raster/renderer.h"
#include "scenefile/scene_file.h"

namespace shadelab::test {

inline Result<Scene> demoScene(const std::string& name, const std::vector<std::string>& sets,
                               float t) {
  auto demo = openScene(name);  // a built-in scene, or a scene file
  if (!demo) return demo.error();
  Params params = demoParams(**demo);
  for (const std::string& s : sets)
    if (auto r = params.assign(s); !r) return r.error();
  std::vector<std::string> warnings;
  return buildDemo(**demo, params, t, warnings);
}

// Needs a current context.
inline Result<Image8> renderScene(const Scene& scene, const RendererDesc& desc) {
  auto renderer = Renderer::create(desc);
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(scene); !r) return r.error();
  renderer->render(scene);
  return renderer->readback();
}

// A demo's frame at time t, rendered with `desc`.
inline Result<Image8> renderDemo(const std::string& name, const std::vector<std::string>& sets,
                                 float t, const RendererDesc& desc) {
  auto scene = demoScene(name, sets, t);
  if (!scene) return scene.error();
  return renderScene(*scene, desc);
}

}  // namespace shadelab::test
