// Scene files (docs/scene-format.md): a JSON document that loads as a SceneSpec — its Params
// declared from the file and from its shaders' annotated uniforms, its scene built and animated
// from the document — so every command takes a file where it takes a built-in scene's name.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "builtin/scene_spec.h"

namespace shadelab {

// Reads and checks the whole file (and the files it names), building it once at its Params'
// defaults so that every error is found at load: one line naming the file, the place and what
// was expected.
// `confine`: a folder no path in the file may leave (`grade`, a submission's): a path that does
// fails the load, naming it (before anything outside is read); empty: anywhere.
Result<SceneSpec> loadSceneFile(const std::string& path, const std::string& confine = "");
// The same from text (tests, fuzzing): `path` names it and paths in it are relative to its folder.
Result<SceneSpec> parseSceneFile(std::string_view text, const std::string& path,
                                 const std::string& confine = "");

// A built-in scene by name, or a scene file by path (anything ending in .json).
Result<std::shared_ptr<const SceneSpec>> openScene(const std::string& nameOrPath);
bool isSceneFile(const std::string& nameOrPath);
// A screen shader given where a scene is taken (*.glsl, *.frag, *.fs): Shadertoy's (mainImage)
// or a plain one, drawn as a scene of one screen pass.
bool isScreenShaderFile(const std::string& nameOrPath);
Result<SceneSpec> loadScreenShader(const std::string& path);
// A scene ready to draw, for an application: opened (openScene), its Params at their defaults,
// built posed at t; pose() poses it at another time, by its own animation.
struct OpenedScene {
  std::shared_ptr<const SceneSpec> spec;
  Params params;
  Scene scene;
  void pose(float t) { poseScene(*spec, scene, params, t); }
};
// `warnings`: what the build warns of (a model's missing material library, ...).
Result<OpenedScene> openAndBuild(const std::string& nameOrPath, float t,
                                 std::vector<std::string>& warnings);
// What output files are named after: the scene's name, or a scene file's name without .json.
std::string sceneStem(const SceneSpec& spec);

}  // namespace shadelab
