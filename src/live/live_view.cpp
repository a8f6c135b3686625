// The view of the scene on screen, the viewer's and the page's alike (live/live_scene.h): the
// orbit camera, the frame inputs, fur that trails what is on screen, the live reference's view
// and when it restarts.
#include <glm/gtc/matrix_transform.hpp>

#include "builtin/common.h"
#include "live/live_scene.h"
#include "scene/system_values.h"

namespace shadelab {

void LiveScene::moveCamera(const CameraMove& m) {
  if (!m.any()) return;
  Camera camera = scene_.camera;
  camera.eye = params_.get(kCameraEye);
  camera.target = params_.get(kCameraTarget);
  Orbit o = Orbit::fromCamera(camera);
  if (m.turn != glm::vec2(0.0f)) {
    if (m.flying) {  // look around: turn about the eye
      glm::vec3 eye = o.eye();
      o.rotate(-m.turn);
      o.target = eye + (o.target - o.eye());
    } else {
      o.rotate(m.turn);
    }
  }
  if (m.pan != glm::vec2(0.0f)) o.pan(m.pan, m.viewHeight, camera.fovY);
  if (m.zoom != 0.0f) o.zoom(m.zoom);
  if (m.fly != glm::vec3(0.0f)) o.fly(m.fly * o.distance);
  // The camera lives in the Params, so a panel shows it and a rebuild keeps it.
  (void)params_.setValue(kCameraEye.name, o.eye());
  (void)params_.setValue(kCameraTarget.name, o.target);
}

void LiveScene::poseTrailing(float t, double clock) {
  animateScene(*spec_, scene_, params_, t);
  scene_.pastWorlds.clear();
  if (scene_.lagStep <= 0.0f) return;
  bool sample = clock - lastRingSample_ >= scene_.lagStep;
  if (sample) lastRingSample_ = clock;
  traverse(scene_.root, [&](const Node& node, const glm::mat4& world) {
    if (node.mesh < 0 || node.material < 0) return;
    if (scene_.materials[size_t(node.material)].technique != Technique::Fur) return;
    std::deque<glm::mat4>& ring = furRing_[node.name];
    if (sample || ring.empty()) ring.push_front(world);
    while (ring.size() > size_t(kFurHistory - 1)) ring.pop_back();
    std::vector<glm::mat4>& past = scene_.pastWorlds[node.name];
    past.push_back(world);
    past.insert(past.end(), ring.begin(), ring.end());
  });
}

void LiveScene::pointer(glm::vec2 at, bool down) {
  FrameInputs& in = scene_.inputs;
  in.mouse = nextShadertoyMouse(in.mouse, pointerDown_, down, at);
  pointerDown_ = down;
}

void LiveScene::frameInputs(int frame, float timeDelta, std::chrono::system_clock::time_point now) {
  FrameInputs& in = scene_.inputs;
  in.timeDelta = timeDelta;
  in.frame = frame;
  std::time_t t = std::chrono::system_clock::to_time_t(now);
  float fraction =
      std::chrono::duration<float>(now - std::chrono::system_clock::from_time_t(t)).count();
  in.date = shadertoyDate(t, fraction);
  in.keys = keys_.frame();
}

ReferenceView LiveScene::referenceView(float t) const {
  glm::ivec2 size = renderer_ ? glm::ivec2(renderer_->width(), renderer_->height()) : glm::ivec2(0);
  return {.version = version_, .camera = scene_.camera, .time = t, .size = size};
}

ReferenceRestart referenceRestart(const std::optional<ReferenceView>& traced,
                                  const ReferenceView& now) {
  if (!traced || traced->version != now.version || !(traced->camera == now.camera) ||
      traced->size != now.size)
    return ReferenceRestart::Now;
  return traced->time != now.time ? ReferenceRestart::AfterPass : ReferenceRestart::None;
}

}  // namespace shadelab
