// The viewer's input: orbit, pan and zoom with the mouse, fly with the keys, F12 screenshots,
// V recordings.
#include <chrono>

#include <imgui.h>

#include "app/viewer_state.h"
#include "builtin/common.h"
#include "explain/probe_report.h"
#include "explain/watch.h"
#include "live/camera_input.h"
#include "scene/orbit.h"
#include "scene/system_values.h"

namespace shadelab {

// The mouse's and the keys' camera move this frame (LiveScene::moveCamera applies it).
CameraMove Viewer::State::cameraInput(float dt) const {
  ImGuiIO& io = ImGui::GetIO();
  auto key = [&](int k) { return glfwGetKey(window.glfw, k) == GLFW_PRESS ? 1.0f : 0.0f; };
  return cameraMove({.mouseDelta = {io.MouseDelta.x, io.MouseDelta.y},
                     .left = ImGui::IsMouseDown(ImGuiMouseButton_Left),
                     .right = ImGui::IsMouseDown(ImGuiMouseButton_Right),
                     .wheel = io.MouseWheel,
                     .panelHasMouse = io.WantCaptureMouse,
                     .panelHasKeyboard = io.WantCaptureKeyboard,
                     .keys = {key(GLFW_KEY_D) - key(GLFW_KEY_A), key(GLFW_KEY_E) - key(GLFW_KEY_Q),
                              key(GLFW_KEY_W) - key(GLFW_KEY_S)},
                     .shift = glfwGetKey(window.glfw, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS,
                     .flying = keys.fly,
                     .dt = dt,
                     .viewHeight = float(window.renderSize.y)});
}

void Viewer::State::handleInput(float dt) {
  ImGuiIO& io = ImGui::GetIO();
  live->moveCamera(cameraInput(dt));
  if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    glfwSetWindowShouldClose(window.glfw, GLFW_TRUE);
  // P: probe the pixel under the cursor (its terms in the probe window).
  bool pNow = !io.WantCaptureKeyboard && glfwGetKey(window.glfw, GLFW_KEY_P) == GLFW_PRESS;
  if (pNow && !keys.p) {
    glm::ivec2 size(0);
    glfwGetWindowSize(window.glfw, &size.x, &size.y);
    glm::vec2 at = mousePixel({io.MousePos.x, io.MousePos.y}, size, window.renderSize);
    glm::ivec2 pixel(int(at.x), window.renderSize.y - 1 - int(at.y));  // from the top left
    if (pixel.x >= 0 && pixel.y >= 0 && pixel.x < window.renderSize.x &&
        pixel.y < window.renderSize.y)
      if (auto r = probeAt(pixel); !r)
        fmt::print(stderr, "shadelab: probe: {}\n", r.error().message);
  }
  keys.p = pNow;
  // R: the raster, the live reference, the FLIP map between them, in turn.
  bool rNow = !io.WantCaptureKeyboard && glfwGetKey(window.glfw, GLFW_KEY_R) == GLFW_PRESS;
  if (rNow && !keys.r) reference.picture = Viewer::Picture((int(reference.picture) + 1) % 3);
  keys.r = rNow;
  bool f12Now = glfwGetKey(window.glfw, GLFW_KEY_F12) == GLFW_PRESS;
  if (f12Now && !keys.f12)
    if (auto r = saveScreenshot(
            fmt::format("shadelab-{}-{:03}.png", live->spec().name, ++window.screenshots));
        !r)
      fmt::print(stderr, "shadelab: screenshot: {}\n", r.error().message);
  keys.f12 = f12Now;
  // V: record the picture to a clip, or stop and write it.
  bool vNow = !io.WantCaptureKeyboard && glfwGetKey(window.glfw, GLFW_KEY_V) == GLFW_PRESS;
  if (vNow && !keys.v) {
    auto r = recording.clip ? stopRecording()
                            : startRecording(fmt::format("shadelab-{}-{:03}.mp4", live->spec().name,
                                                         ++window.screenshots));
    if (!r) fmt::print(stderr, "shadelab: recording: {}\n", r.error().message);
  }
  keys.v = vNow;
}

void Viewer::State::updateInputs(float dt, int frame) {
  ImGuiIO& io = ImGui::GetIO();
  // Held from a press over the picture (not the panel), in picture pixels from the bottom left.
  bool down = ImGui::IsMouseDown(ImGuiMouseButton_Left) && (keys.mouseDown || !io.WantCaptureMouse);
  glm::ivec2 windowSize(0);
  glfwGetWindowSize(window.glfw, &windowSize.x, &windowSize.y);
  glm::vec2 at = mousePixel({io.MousePos.x, io.MousePos.y}, windowSize, window.renderSize);
  live->pointer(at, down);
  keys.mouseDown = down;
  feedKeys();
  live->frameInputs(frame, options.time ? 0.0f : dt, std::chrono::system_clock::now());
}

Result<Viewer::Probe> Viewer::State::probeAt(glm::ivec2 pixel) {
  const ReferenceFrame& f = referenceFrame();
  bool versus = reference.picture != Viewer::Picture::Raster && f.spp > 0 &&
                f.view == reference.requestedView && f.image.width == window.renderSize.x &&
                f.image.height == window.renderSize.y;
  auto report = live->probe({.pixel = pixel,
                             .reference = versus ? &f.image : nullptr,
                             .watch = probing.watch ? &*probing.watch : nullptr});
  if (!report) return report.error();
  Viewer::Probe out{
      .pixel = pixel, .terms = std::move(report->terms), .raster = report->raster.srgb};
  if (report->tracer) {
    out.reference = report->tracer->srgb;
    out.referenceSpp = f.spp;
  }
  if (report->watched) {
    out.watched = report->watched->value;
    out.watchedComponents = report->watched->components;
  }
  out.watchError = std::move(report->watchError);
  probing.last = std::move(out);
  return *probing.last;
}

}  // namespace shadelab
