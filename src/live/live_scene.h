// A scene on screen while a person changes it: the scene (a built-in one or a scene file), its
// Params, the built Scene and the Renderer drawing it. Every change takes whole or leaves the
// last good scene drawing, with the error to show; a saved scene file or shader is picked up.
// The viewer (app/viewer.cpp) and the web page (web/main.cpp) both drive one.
#pragma once

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/error.h"
#include "base/file_watch.h"
#include "base/params.h"
#include "builtin/scene_spec.h"
#include "explain/probe_report.h"
#include "raster/renderer.h"
#include "scene/orbit.h"

namespace shadelab {

// One move of the orbit camera (scene/orbit.h), as the viewer's mouse and keys and the page's
// pointer make it; LiveScene::moveCamera applies it, for both.
struct CameraMove {
  glm::vec2 turn{0.0f};  // a drag, pixels: about the target, or (flying) about the eye
  bool flying = false;
  glm::vec2 pan{0.0f};  // a right-drag, pixels of a view `viewHeight` pixels high
  float viewHeight = 1.0f;
  float zoom = 0.0f;    // wheel notches: each 10% closer
  glm::vec3 fly{0.0f};  // (right, up, forward), in units of the distance to the target
  bool any() const {
    return turn != glm::vec2(0.0f) || pan != glm::vec2(0.0f) || zoom != 0.0f ||
           fly != glm::vec3(0.0f);
  }
};

// What the live reference traces (the viewer's R, the page's "reference"): the scene as far as
// its version tells (LiveScene counts every change of what is drawn other than the camera and
// the time), the camera posed, the time and the size.
struct ReferenceView {
  uint64_t version = 0;
  Camera camera;
  float time = 0.0f;
  glm::ivec2 size{0};
  bool operator==(const ReferenceView&) const = default;
};
enum class ReferenceRestart { None, AfterPass, Now };
// The live reference's restart policy, the viewer's and the page's: a change of the scene, a
// Param, an edit, the size or the camera restarts it at once; a new time only after the pass
// under way (else a playing animation would never get past one sample a pixel).
ReferenceRestart referenceRestart(const std::optional<ReferenceView>& traced,
                                  const ReferenceView& now);

// A probe of the scene on screen (LiveScene::probe).
struct LiveProbeDesc {
  glm::ivec2 pixel{0};  // (0, 0) top left
  bool redraw = false;  // draw the scene again first (else: the picture as last drawn)
  // The tracer's value there: a picture of this view the caller has (the viewer's live
  // reference), else, with spp > 0, the pixel's FLIP window traced now; else none.
  const Image8* reference = nullptr;
  int spp = 0;
  // A watch on: its map as the caller made it, else one drawn now.
  const ShaderWatch* watch = nullptr;
  const WatchMap* watched = nullptr;
};

class LiveScene {
 public:
  // `shaderDir`: the built-in shaders; `msaa`: samples per pixel (0: the default).
  LiveScene(std::string shaderDir, int msaa) : shaderDir_(std::move(shaderDir)), msaa_(msaa) {}

  // A renderer of this size, the scene uploaded to it. Needs a current GL context; on failure
  // the old renderer stays.
  Result<void> resize(glm::ivec2 size);
  // Shows `spec`: its Params at their defaults with `sets` ("name=value") applied, built and
  // posed at time t. On failure the scene on screen stays.
  Result<void> select(std::shared_ptr<const SceneSpec> spec, const std::vector<std::string>& sets,
                      float t);
  // A built-in scene by name or a scene file by path, as select() shows it.
  Result<void> open(const std::string& nameOrPath, float t);
  // The scene again from the Params, at time t. On failure the last good scene stays drawing.
  Result<void> rebuild(float t);
  // One Param as --set takes it ("light0.pos=2,6,1"); the scene is rebuilt unless
  // `rebuildScene` is false (a Param posing applies every frame: the camera's). On failure the
  // Params stay as they were.
  Result<void> set(const std::string& assignment, float t, bool rebuildScene = true);
  // The orbit camera (scene/orbit.h): the camera Params moved (turned, panned, zoomed, flown,
  // in that order) from the camera Params, not the camera last posed: several moves may come
  // between frames. A move that moves nothing leaves them as they are.
  void moveCamera(const CameraMove& move);
  // The page's pointer: turned by `drag` pixels and zoomed by `zoomSteps` notches.
  void orbit(glm::vec2 drag, float zoomSteps) { moveCamera({.turn = drag, .zoom = zoomSteps}); }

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

  // A file's new text written and taken: the scene file loaded again (posed at t), a shader
  // rebuilding every program (the files watched again). On an error the last good scene or
  // programs keep drawing and the error (file:line: message) is returned.
  Result<void> editFile(const std::string& path, const std::string& text, float t);

  // Poses the scene at time t (its animation, fur lag taken from the animation) and draws it.
  void pose(float t);
  // Poses it at t for a live window: fur lags behind what is on screen, the ring of past
  // poses sampled every lagStep seconds of `clock`, so the fur trails whatever the person does
  // (spins, scrubbing time, pausing: then it settles).
  void poseTrailing(float t, double clock);
  // The frame inputs (Shadertoy's iMouse, iFrame, iTimeDelta, iDate): the pointer over the
  // picture (pixels from the bottom left) and whether it is held; the frame's number and time
  // step, and the clock's `now`.
  void pointer(glm::vec2 at, bool down);
  // A key went down or came up (its JavaScript key code: Shadertoy's keyboard, scene/keyboard.h);
  // the next frameInputs() shows it.
  void key(int code, bool down) { keys_.set(code, down); }
  void frameInputs(int frame, float timeDelta, std::chrono::system_clock::time_point now);
  // What the live reference would trace now, posed at t.
  ReferenceView referenceView(float t) const;
  // What one pixel sees (explain/probe_report.h): the terms, both renderers' values, FLIP
  // there, the watched value; a watch that fails to draw leaves its error in watchError.
  Result<ProbeReport> probe(const LiveProbeDesc& desc);
  // Counts the changes of what is drawn other than the camera Params and the time.
  uint64_t version() const { return version_; }
  void render() { renderer_->render(scene_); }

  bool hasScene() const { return spec_ != nullptr; }
  const SceneSpec& spec() const { return *spec_; }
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
  Result<void> show(std::shared_ptr<const SceneSpec> spec, Params params, float t);
  void watchFiles();
  struct ProbeWorld;  // live_probe.cpp
  // The probe's tracer for scene_ as it is now: the last probe's world kept where the geometry
  // is the same (a click after a camera move or a Param), else built again.
  Result<const ProbeWorld*> probeWorld();
  // The renderer's records pass for scene_ as drawn now, made again after a change of what is
  // drawn; null where no material runs its own shader.
  RecordShader* probeShader();
  void dropProbeShader();  // before the renderer it was made with goes

  std::string shaderDir_;
  int msaa_ = 0;
  std::optional<Renderer> renderer_;
  std::shared_ptr<const SceneSpec> spec_;
  Params params_;
  std::vector<std::string> warnings_;
  Scene scene_;
  FileWatch sceneFile_, shaderFiles_;
  uint64_t version_ = 0;
  bool pointerDown_ = false;
  Keys keys_;
  std::map<std::string, std::deque<glm::mat4>> furRing_;  // newest first
  double lastRingSample_ = -1e9;
  std::shared_ptr<ProbeWorld> probeWorld_;  // shared_ptr: complete in live_probe.cpp alone
};

}  // namespace shadelab
