// The demo registry: every technique's scene, in presentation order.
#include "demos/common.h"
#include "demos/demo.h"

namespace shadelab {

Demo diffuseDemo();
Demo scenegraphDemo();
Demo phongDemo();
Demo envmapDemo();
Demo mirrorDemo();

const std::vector<Demo>& demos() {
  static const std::vector<Demo> all = {diffuseDemo(), scenegraphDemo(), phongDemo(), envmapDemo(),
                                        mirrorDemo()};
  return all;
}

const Demo* findDemo(const std::string& name) {
  for (const Demo& d : demos())
    if (d.name == name) return &d;
  return nullptr;
}

Params demoParams(const Demo& demo) {
  Params params;
  demo.declare(params);
  return params;
}

Result<Scene> buildDemo(const Demo& demo, const Params& params, float t,
                        std::vector<std::string>& warnings) {
  auto scene = demo.build(params, warnings);
  if (!scene) return scene.error();
  demo.animate(*scene, params, t);
  if (auto r = validateCamera(scene->camera); !r) return r.error();
  return scene;
}

}  // namespace shadelab
