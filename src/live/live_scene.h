// A scene on screen while a person changes it: the scene (a built-in one or a scene file), its
// Params, the built Scene and the Renderer drawing it. Every change takes whole or leaves the
// last good scene drawing, with the error to show; a saved scene file or shader is picked up.
// The viewer (app/viewer.cpp) and the web page (web/main.cpp) both drive one.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "base/error.h"
#include "base/file_watch.h"
#include "base/params.h"
#include "demos/demo.h"
#include "raster/renderer.h"
#include "scene/orbit.h"

namespace shadelab {

class LiveScene {
 public:
  // `shaderDir`: the built-in shaders; `msaa`: samples per pixel (0: the default).
  LiveScene(std::string shaderDir, int msaa) : shaderDir_(std::move(shaderDir)), msaa_(msaa) {}

  // A renderer of this size, the scene uploaded to it. Needs a current GL context; on failure
  // the old renderer stays.
  Result<void> resize(glm::ivec2 size);
  // Shows `demo`: its Params at their defaults with `sets` ("name=value") applied, built and
  // posed at time t. On failure the scene on screen stays.
  Result<void> select(std::shared_ptr<const Demo> demo, const std::vector<std::string>& sets,
                      float t);
  // A built-in scene by name or a scene file by path, as select() shows it.
  Result<void> open(const std::string& nameOrPath, float t);
  // The scene again from the Params, at time t. On failure the last good scene stays drawing.
  Result<void> rebuild(float t);
  // One Param as --set takes it ("light0.pos=2,6,1"); the scene is rebuilt unless
  // `rebuildScene` is false (a Param posing applies every frame: the camera's). On failure the
  // Params stay as they were.
  Result<void> set(const std::string& assignment, float t, bool rebuildScene = true);
  // The orbit camera (scene/orbit.h): the camera Params turned by `drag` pixels and zoomed by
  // `zoomSteps` notches, from the camera on screen.
  void orbit(glm::vec2 drag, float zoomSteps);

  // The scene file loaded again (posed at t): a Param set away from its default keeps its value
  // where the file still declares it, the others take the file's new defaults. On an error the
  // last good scene stays and the error is returned.
  Result<void> reloadSceneFile(float t);
  // The same when the file was saved since the last call; false when it had not changed (or
  // the scene is built in).
  Result<bool> reloadChangedSceneFile(float t);
  // Whether `path` is the scene file on screen.
  bool isTheSceneFile(const std::string& path) const;
  // A shader file saved since the last call: every program rebuilt; on an error the last good
  // programs keep drawing. false: none had changed.
  Result<bool> reloadChangedShaders();

  // Poses the scene at time t (its animation, fur lag taken from the animation) and draws it.
  void pose(float t);
  void render() { renderer_->render(scene_); }

  bool hasScene() const { return demo_ != nullptr; }
  const Demo& demo() const { return *demo_; }
  Params& params() { return params_; }
  const Params& params() const { return params_; }
  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  bool hasRenderer() const { return renderer_.has_value(); }
  // The shown scene's warnings: its build's, and the custom shaders' unfed uniforms and
  // attributes (Renderer::warnings).
  const std::vector<std::string>& warnings() const { return warnings_; }
  Renderer& renderer() { return *renderer_; }
  const Renderer& renderer() const { return *renderer_; }
  // The files a live editor offers: the scene file (when the scene is one), then every file the
  // programs were built from.
  std::vector<std::string> editableFiles() const;

 private:
  Result<void> show(std::shared_ptr<const Demo> demo, Params params, float t);
  void watchFiles();

  std::string shaderDir_;
  int msaa_ = 0;
  std::optional<Renderer> renderer_;
  std::shared_ptr<const Demo> demo_;
  Params params_;
  std::vector<std::string> warnings_;
  Scene scene_;
  FileWatch sceneFile_, shaderFiles_;
};

}  // namespace shadelab
