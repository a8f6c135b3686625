// Test helpers: a scene's scene from --set style assignments, and one frame of it rendered.
#pragma once

#include <string>
#include <vector>

#include "builtin/scene_spec.h"
#include "raster/renderer.h"
#include "scenefile/scene_file.h"

namespace shadelab::test {

inline Result<Scene> builtinScene(const std::string& name, const std::vector<std::string>& sets,
                                  float t) {
  auto spec = openScene(name);  // a built-in scene, or a scene file
  if (!spec) return spec.error();
  Params params = defaultParams(**spec);
  for (const std::string& s : sets)
    if (auto r = params.assign(s); !r) return r.error();
  std::vector<std::string> warnings;
  return buildScene(**spec, params, t, warnings);
}

// Needs a current context.
inline Result<Image8> renderScene(const Scene& scene, const RendererDesc& desc) {
  auto renderer = Renderer::create(desc);
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(scene); !r) return r.error();
  renderer->render(scene);
  return renderer->readback();
}

// A scene's frame at time t, rendered with `desc`.
inline Result<Image8> renderBuiltin(const std::string& name, const std::vector<std::string>& sets,
                                    float t, const RendererDesc& desc) {
  auto scene = builtinScene(name, sets, t);
  if (!scene) return scene.error();
  return renderScene(*scene, desc);
}

}  // namespace shadelab::test
