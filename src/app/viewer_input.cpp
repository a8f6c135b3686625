// The viewer's input: orbit, pan and zoom with the mouse, fly with the keys, F12 screenshots.
#include <chrono>

#include <imgui.h>

#include "app/viewer_state.h"
#include "demos/common.h"
#include "raster/watch.h"
#include "scene/orbit.h"
#include "scene/system_values.h"

namespace shadelab {

void Viewer::State::handleInput(float dt) {
  ImGuiIO& io = ImGui::GetIO();
  Camera camera = live->scene().camera;
  Orbit orbit = Orbit::fromCamera(camera);
  bool moved = false;
  if (!io.WantCaptureMouse) {
    glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && (delta.x != 0 || delta.y != 0)) {
      if (fly) {  // look around: turn about the eye
        glm::vec3 eye = orbit.eye();
        orbit.rotate(-delta);
        orbit.target = eye + (orbit.target - orbit.eye());
      } else {
        orbit.rotate(delta);
      }
      moved = true;
    }
    if (ImGui::IsMouseDown(ImGuiMouseButton_Right) && (delta.x != 0 || delta.y != 0)) {
      orbit.pan(delta, float(renderSize.y), camera.fovY);
      moved = true;
    }
    if (io.MouseWheel != 0.0f) {
      orbit.zoom(io.MouseWheel);
      moved = true;
    }
  }
  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      glfwSetWindowShouldClose(window, GLFW_TRUE);
    if (fly) {
      glm::vec3 move(0.0f);
      auto key = [&](int k) { return glfwGetKey(window, k) == GLFW_PRESS ? 1.0f : 0.0f; };
      move.x = key(GLFW_KEY_D) - key(GLFW_KEY_A);
      move.y = key(GLFW_KEY_E) - key(GLFW_KEY_Q);
      move.z = key(GLFW_KEY_W) - key(GLFW_KEY_S);
      if (move != glm::vec3(0.0f)) {
        float speed = orbit.distance * (glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) ? 2.0f : 0.6f);
        orbit.fly(move * speed * dt);
        moved = true;
      }
    }
  }
  // P: probe the pixel under the cursor (its terms in the probe window).
  bool pNow = !io.WantCaptureKeyboard && glfwGetKey(window, GLFW_KEY_P) == GLFW_PRESS;
  if (pNow && !pKey) {
    glm::ivec2 size(0);
    glfwGetWindowSize(window, &size.x, &size.y);
    glm::vec2 at = mousePixel({io.MousePos.x, io.MousePos.y}, size, renderSize);
    glm::ivec2 pixel(int(at.x), renderSize.y - 1 - int(at.y));  // from the top left
    if (pixel.x >= 0 && pixel.y >= 0 && pixel.x < renderSize.x && pixel.y < renderSize.y)
      if (auto r = probeAt(pixel); !r)
        fmt::print(stderr, "shadelab: probe: {}\n", r.error().message);
  }
  pKey = pNow;
  // R: the raster, the live reference, the FLIP map between them, in turn.
  bool rNow = !io.WantCaptureKeyboard && glfwGetKey(window, GLFW_KEY_R) == GLFW_PRESS;
  if (rNow && !rKey) picture = Viewer::Picture((int(picture) + 1) % 3);
  rKey = rNow;
  bool f12Now = glfwGetKey(window, GLFW_KEY_F12) == GLFW_PRESS;
  if (f12Now && !f12)
    if (auto r =
            saveScreenshot(fmt::format("shadelab-{}-{:03}.png", live->demo().name, ++screenshots));
        !r)
      fmt::print(stderr, "shadelab: screenshot: {}\n", r.error().message);
  f12 = f12Now;
  if (!moved) return;
  // The camera lives in the Params, so the panel shows it and a rebuild keeps it.
  (void)live->params().setValue(kCameraEye.name, orbit.eye());
  (void)live->params().setValue(kCameraTarget.name, orbit.target);
}

void Viewer::State::updateInputs(float dt, int frame) {
  FrameInputs& in = live->scene().inputs;
  ImGuiIO& io = ImGui::GetIO();
  // Held from a press over the picture (not the panel), in picture pixels from the bottom left.
  bool down = ImGui::IsMouseDown(ImGuiMouseButton_Left) && (mouseDown || !io.WantCaptureMouse);
  glm::ivec2 window(0);
  glfwGetWindowSize(this->window, &window.x, &window.y);
  glm::vec2 at = mousePixel({io.MousePos.x, io.MousePos.y}, window, renderSize);
  in.mouse = nextShadertoyMouse(in.mouse, mouseDown, down, at);
  mouseDown = down;
  in.timeDelta = options.time ? 0.0f : dt;
  in.frame = frame;
  auto now = std::chrono::system_clock::now();
  std::time_t t = std::chrono::system_clock::to_time_t(now);
  float fraction =
      std::chrono::duration<float>(now - std::chrono::system_clock::from_time_t(t)).count();
  in.date = shadertoyDate(t, fraction);
}

Result<Viewer::Probe> Viewer::State::probeAt(glm::ivec2 pixel) {
  auto terms = probePixel(live->scene(), renderSize.x, renderSize.y, pixel.x, pixel.y);
  if (!terms) return terms.error();
  Image8 raster = live->renderer().readback();
  const uint8_t* p = raster.at(pixel.x, pixel.y);
  Viewer::Probe out{.pixel = pixel, .terms = std::move(*terms), .raster = {p[0], p[1], p[2]}};
  const ReferenceFrame& f = referenceFrame();
  if (picture != Viewer::Picture::Raster && f.spp > 0 && f.view == requestedView &&
      f.image.width == renderSize.x && f.image.height == renderSize.y) {
    const uint8_t* q = f.image.at(pixel.x, pixel.y);
    out.reference = {q[0], q[1], q[2]};
    out.referenceSpp = f.spp;
  }
  if (watch) {  // drawn by the driver from an instrumented copy of the programs
    auto map = renderWatch(live->scene(), renderSize, shaderDir, *watch);
    if (map) {
      size_t i = size_t(pixel.y) * size_t(renderSize.x) + size_t(pixel.x);
      out.watched = map->values[i];
      out.watchedComponents = map->components[i];
    } else {
      out.watchError = map.error().message;
    }
  }
  probe = std::move(out);
  return *probe;
}

}  // namespace shadelab
