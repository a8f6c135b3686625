// A demo: one technique's Scene, its Params and its animation. The framework does the rest.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/params.h"
#include "demos/common.h"
#include "scene/scene.h"

namespace shadelab {

struct Demo {
  std::string name;
  std::string description;
  // The defaults of the common Params (camera, lights, exposure, shadows, mesh), which the
  // registry declares before `declare` and applies before every `animate`.
  CommonDefaults common;
  // Declares the demo's own Params.
  std::function<void(Params&)> declare;
  // Builds the scene from the Params; may load files (mesh, textures). Warnings are appended.
  std::function<Result<Scene>(const Params&, std::vector<std::string>& warnings)> build;
  // Sets transforms (and what else moves) for time t (seconds), after the registry applied the
  // common Params; a pure function of (params, t).
  std::function<void(Scene&, const Params&, float t)> animate;
  // `animate` in the scene-file format (docs/scene-format.md: an "animation" array, which may
  // name the demo's own Params as "$name"), for `shadelab export`: it must move the scene from
  // its pose as built as `animate` does. Empty where the format cannot say it: export writes
  // the pose at one time.
  std::string motion;
};

// Every demo, in presentation order.
const std::vector<Demo>& demos();
const Demo* findDemo(const std::string& name);

// A fresh set of the demo's Params at their defaults.
Params demoParams(const Demo& demo);
// The common Params, then the demo's animate at time t.
void animateDemo(const Demo& demo, Scene& scene, const Params& params, float t);
// Poses a built scene at time t: animate, and for fur with lag, the ring of past poses from
// animate at t - k * lagStep (reproducible: a function of params and t only).
void poseDemo(const Demo& demo, Scene& scene, const Params& params, float t);
// Builds the scene and poses it at time t.
Result<Scene> buildDemo(const Demo& demo, const Params& params, float t,
                        std::vector<std::string>& warnings);

}  // namespace shadelab
