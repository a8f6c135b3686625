// The demo registry: every technique's scene, in presentation order.
#include <algorithm>

#include "demos/common.h"
#include "demos/demo.h"

namespace shadelab {

Demo diffuseDemo();
Demo scenegraphDemo();
Demo phongDemo();
Demo envmapDemo();
Demo mirrorDemo();
Demo normalmapDemo();
Demo furDemo();

const std::vector<Demo>& demos() {
  static const std::vector<Demo> all = {diffuseDemo(), scenegraphDemo(), phongDemo(), envmapDemo(),
                                        mirrorDemo(),  normalmapDemo(),  furDemo()};
  return all;
}

const Demo* findDemo(const std::string& name) {
  for (const Demo& d : demos())
    if (d.name == name) return &d;
  return nullptr;
}

Params demoParams(const Demo& demo) {
  Params params;
  declareCommonParams(params, demo.common);
  demo.declare(params);
  return params;
}

namespace {

// Fur lag (slide 59's ring of previous matrices), reproducibly: the fur nodes' world transforms
// from animate at t - k * lagStep, as many steps back as the longest fur's shells reach.
void recordFurHistory(const Demo& demo, Scene& scene, const Params& params, float t) {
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
    animateDemo(demo, scene, params, t - float(k) * scene.lagStep);
    for (const std::string& name : names)
      worldTransform(scene.root, name, scene.pastWorlds[name][size_t(k)]);
  }
}

}  // namespace

void animateDemo(const Demo& demo, Scene& scene, const Params& params, float t) {
  applyCommonParams(scene, params);
  demo.animate(scene, params, t);
  scene.time = t;
}

void poseDemo(const Demo& demo, Scene& scene, const Params& params, float t) {
  animateDemo(demo, scene, params, t);
  scene.pastWorlds.clear();
  if (scene.lagStep > 0.0f) recordFurHistory(demo, scene, params, t);
}

Result<Scene> buildDemo(const Demo& demo, const Params& params, float t,
                        std::vector<std::string>& warnings) {
  auto scene = demo.build(params, warnings);
  if (!scene) return scene.error();
  poseDemo(demo, *scene, params, t);
  if (auto r = validateCamera(scene->camera); !r) return r.error();
  return scene;
}

}  // namespace shadelab
