// The registry of built-in scenes: every technique's scene, in presentation order.
#include <algorithm>

#include "builtin/common.h"
#include "builtin/scene_spec.h"

namespace shadelab {

SceneSpec diffuseSpec();
SceneSpec scenegraphSpec();
SceneSpec phongSpec();
SceneSpec envmapSpec();
SceneSpec mirrorSpec();
SceneSpec normalmapSpec();
SceneSpec furSpec();

const std::vector<SceneSpec>& builtinScenes() {
  static const std::vector<SceneSpec> all = {diffuseSpec(), scenegraphSpec(), phongSpec(),
                                             envmapSpec(),  mirrorSpec(),     normalmapSpec(),
                                             furSpec()};
  return all;
}

const SceneSpec* findBuiltinScene(const std::string& name) {
  for (const SceneSpec& d : builtinScenes())
    if (d.name == name) return &d;
  return nullptr;
}

Params defaultParams(const SceneSpec& spec) {
  Params params;
  declareCommonParams(params, spec.common);
  spec.declare(params);
  return params;
}

namespace {

// Fur lag (slide 59's ring of previous matrices), reproducibly: the fur nodes' world transforms
// from animate at t - k * lagStep, as many steps back as the longest fur's shells reach.
void recordFurHistory(const SceneSpec& spec, Scene& scene, const Params& params, float t) {
  std::vector<std::string> names;
  int steps = 0;
  traverse(scene.root, [&](const Node& node, const glm::mat4&) {
    if (node.mesh < 0 || node.material < 0) return;
    const Material& m = scene.materials[size_t(node.material)];
    if (m.technique != Technique::Fur) return;
    const Fur& fur = m.fur;
    names.push_back(node.name);
    steps =
        std::max(steps, std::min(kFurHistory - 1, (fur.shells - 1) / std::max(1, fur.lagShells)));
  });
  if (names.empty()) return;
  for (const std::string& name : names)
    scene.pastWorlds[name].assign(size_t(steps) + 1, glm::mat4(1.0f));
  for (int k = steps; k >= 0; --k) {  // ends posed at t
    animateScene(spec, scene, params, t - float(k) * scene.lagStep);
    for (const std::string& name : names)
      worldTransform(scene.root, name, scene.pastWorlds[name][size_t(k)]);
  }
}

}  // namespace

void animateScene(const SceneSpec& spec, Scene& scene, const Params& params, float t) {
  applyCommonParams(scene, params);
  spec.animate(scene, params, t);
  scene.time = t;
}

void poseScene(const SceneSpec& spec, Scene& scene, const Params& params, float t) {
  animateScene(spec, scene, params, t);
  scene.pastWorlds.clear();
  if (scene.lagStep > 0.0f) recordFurHistory(spec, scene, params, t);
}

Result<Scene> buildScene(const SceneSpec& spec, const Params& params, float t,
                         std::vector<std::string>& warnings) {
  auto scene = spec.build(params, warnings);
  if (!scene) return scene.error();
  poseScene(spec, *scene, params, t);
  if (auto r = validateCamera(scene->camera); !r) return r.error();
  return scene;
}

}  // namespace shadelab
