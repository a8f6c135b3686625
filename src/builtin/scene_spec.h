// A scene as the lab opens it — a built-in scene (builtin/registry.cpp, one technique each) or a
// loaded scene file (scenefile/scene_file.h): its Params, how it builds its Scene from them and
// how it moves. The framework does the rest.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/params.h"
#include "builtin/common.h"
#include "scene/scene.h"

namespace shadelab {

struct SceneSpec {
  std::string name;
  std::string description;
  // The defaults of the common Params (camera, lights, exposure, shadows, mesh), which the
  // registry declares before `declare` and applies before every `animate`.
  CommonDefaults common;
  // Declares the scene's own Params.
  std::function<void(Params&)> declare;
  // Builds the scene from the Params; may load files (mesh, textures). Warnings are appended.
  std::function<Result<Scene>(const Params&, std::vector<std::string>& warnings)> build;
  // Sets transforms (and what else moves) for time t (seconds), after the registry applied the
  // common Params; a pure function of (params, t).
  std::function<void(Scene&, const Params&, float t)> animate;
  // `animate` in the scene-file format (docs/scene-format.md: an "animation" array, which may
  // name the scene's own Params as "$name"), for `shadelab export`: it must move the scene from
  // its pose as built as `animate` does. Empty where the format cannot say it: export writes
  // the pose at one time.
  std::string motion;
};

// Every built-in scene, in presentation order.
const std::vector<SceneSpec>& builtinScenes();
const SceneSpec* findBuiltinScene(const std::string& name);

// A fresh set of the scene's Params at their defaults.
Params defaultParams(const SceneSpec& spec);
// The common Params, then the scene's animate at time t.
void animateScene(const SceneSpec& spec, Scene& scene, const Params& params, float t);
// Poses a built scene at time t: animate, and for fur with lag, the ring of past poses from
// animate at t - k * lagStep (reproducible: a function of params and t only).
void poseScene(const SceneSpec& spec, Scene& scene, const Params& params, float t);
// Builds the scene and poses it at time t.
Result<Scene> buildScene(const SceneSpec& spec, const Params& params, float t,
                         std::vector<std::string>& warnings);

// A scene's Params with `sets` ("name=value") applied; with `onlyKnown`, names the scene does not
// have are skipped.
Result<Params> paramsWithSets(const SceneSpec& spec, const std::vector<std::string>& sets,
                              bool onlyKnown = false);
// A scene's Params with `sets` ("name=value") applied, and its scene posed at time t; warnings
// go to stderr. With `onlyKnown`, names the scene does not have are skipped (they are another
// scene's: bench over many scenes).
struct BuiltScene {
  Params params;
  Scene scene;
};
Result<BuiltScene> buildSceneWithSets(const SceneSpec& spec, const std::vector<std::string>& sets,
                                      float time, bool onlyKnown = false);

}  // namespace shadelab
