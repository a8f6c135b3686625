// The viewer: window, frame loop, scene rebuilds, fur ring, live shader reload, screenshots.
#include "app/viewer_state.h"

#include "gpu/gl.h"  // epoxy before GLFW, which would otherwise pull in GL/gl.h

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <deque>
#include <map>

#include <fmt/format.h>

#include "app/app.h"
#include "app/param_panel.h"
#include "base/file_watch.h"
#include "base/image_io.h"
#include "builtin/scene_spec.h"
#include "gpu/context.h"
#include "raster/renderer.h"
#include "scene/orbit.h"
#include "scenefile/scene_file.h"

namespace shadelab {

Result<void> Viewer::State::openWindow() {
  auto size = parseSize(options.size);
  if (!size) return size.error();
  auto ctx = createWindowContext({.width = size->x,
                                  .height = size->y,
                                  .title = "shadelab",
                                  .visible = options.visible,
                                  .vsync = options.frames == 0,
                                  .debug = options.glDebug || kDebugBuild});
  if (!ctx) return ctx.error();
  window.context = std::move(*ctx);
  window.glfw = static_cast<GLFWwindow*>(window.context->nativeWindow());

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // nothing written next to the user's files
  ImGui::StyleColorsDark();
  float xs = 1.0f, ys = 1.0f;
  glfwGetWindowContentScale(window.glfw, &xs, &ys);
  ImGui::GetStyle().ScaleAllSizes(xs);
  io.FontGlobalScale = xs;  // DPI-aware text
  ImGui_ImplGlfw_InitForOpenGL(window.glfw, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  window.imgui = true;
  // Scripted runs render exactly --size; a person's window renders at its framebuffer's size.
  return resize(options.frames > 0 ? *size : window.context->framebufferSize());
}

Result<void> Viewer::State::resize(glm::ivec2 size) {
  if (size.x < 1 || size.y < 1) return {};  // minimized: keep the old targets
  if (auto r = live->resize(size); !r) return r.error();
  window.renderSize = size;
  return {};
}

Result<void> Viewer::State::selectScene(std::shared_ptr<const SceneSpec> d, bool applySets) {
  if (auto r = live->select(d, applySets ? options.sets : std::vector<std::string>{},
                            options.time.value_or(clock.time));
      !r)
    return r.error();
  edits.sceneError.clear();
  glfwSetWindowTitle(window.glfw, fmt::format("shadelab — {}", d->name).c_str());
  return {};
}

// A scene file saved: loaded again (LiveScene::reloadSceneFile: Params set away from their defaults
// keep their values). On an error the last good scene stays, and the panel shows the error until a
// save fixes it.
void Viewer::State::checkSceneFile() {
  auto r = live->reloadChangedSceneFile(clock.time);
  if (!r) {
    edits.sceneError = r.error().message;
    fmt::print(stderr, "shadelab: scene reload failed: {}\n", edits.sceneError);
  } else if (*r) {
    edits.sceneError.clear();
    fmt::print(stderr, "shadelab: scene reloaded\n");
  }
}

// After a Param changed: the scene again from the Params. On failure the last good scene stays.
Result<void> Viewer::State::rebuild() {
  edits.dirty = false;
  edits.lastRebuild = viewerClock();
  return live->rebuild(clock.time);
}

// The pose at the current time. Fur lag: a fixed --time takes the ring from the animation, as
// headless rendering does; a live window's fur trails what is on screen (LiveScene::poseTrailing).
void Viewer::State::pose(double now) {
  if (options.time)
    live->pose(clock.time);
  else
    live->poseTrailing(clock.time, now);
}

Image8 Viewer::State::windowPixels() const {
  glm::ivec2 fb = window.context->framebufferSize();
  Image8 image = Image8::create(fb.x, fb.y, 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fb.x, fb.y, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  flipVertical(image);
  return convertChannels(image, 3);
}

Result<void> Viewer::State::saveScreenshot(const std::string& path) {
  // What the window shows: the whole window with the panel, else the picture (the raster, or
  // the live reference or its FLIP map while R shows one).
  const Image8 image =
      options.withPanel && !window.lastPixels.empty() ? window.lastPixels : picture();
  if (auto r = saveImage(image, path); !r) return r.error();
  fmt::print("{}\n", path);
  std::fflush(stdout);
  return {};
}

Image8 Viewer::State::picture() const {
  return showsReference() ? convertChannels(reference.target.readPixels(), 3)
                          : live->renderer().readback();
}

void Viewer::State::present() {
  if (!presentReference())
    live->renderer().output().blitToWindow(window.context->framebufferSize());
}

Viewer::~Viewer() {
  if (s_ && s_->window.imgui) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (s_) s_->live.reset();  // GL objects go before the context
}

Result<std::unique_ptr<Viewer>> Viewer::open(const ViewOptions& options) {
  if (auto r = checkRenderSettings(options.size, options.time.value_or(0.0f), options.msaa); !r)
    return r.error();
  if (options.frames < 0) return makeError("--frames {}: expected 0 or more", options.frames);
  if (!options.screenshot.empty()) {
    if (options.frames == 0) return makeError("--screenshot needs --frames N (a scripted run)");
    if (auto r = checkOutputFile(options.screenshot); !r) return r.error();
  }
  if (!options.record.empty() && !isClipFile(options.record))
    return makeError("--record {}: expected a .mp4, .webm or .gif clip", options.record);
  std::optional<ShaderWatch> watch;
  if (!options.watch.empty()) {
    auto w = parseShaderWatch(options.watch);
    if (!w) return w.error();
    watch = *w;
  }
  auto spec = openScene(options.scene);
  if (!spec) return spec.error();
  auto shaderDir = findShaderDir(options.shaderDir);
  if (!shaderDir) return shaderDir.error();

  std::unique_ptr<Viewer> viewer(new Viewer);
  viewer->s_ = std::make_unique<State>();
  State& s = *viewer->s_;
  s.probing.watch = watch;
  std::snprintf(s.probing.watchText.data(), s.probing.watchText.size(), "%s",
                options.watch.c_str());
  s.options = options;
  s.shaderDir = *shaderDir;
  s.clock.time = options.time.value_or(0.0f);
  s.reference.picture = options.reference ? Picture::Reference : Picture::Raster;
  s.live.emplace(*shaderDir, options.msaa);
  if (auto r = s.openWindow(); !r) return r.error();
  if (auto r = s.selectScene(*spec, true); !r) return r.error();
  if (!options.record.empty())
    if (auto r = s.startRecording(options.record); !r) return r.error();
  return viewer;
}

Result<void> Viewer::run() {
  State& s = *s_;
  double last = viewerClock();
  for (int frame = 0; !glfwWindowShouldClose(s.window.glfw); ++frame) {
    if (s.options.frames > 0 && frame >= s.options.frames) break;
    glfwPollEvents();
    double clock = viewerClock();
    float dt = float(clock - last);
    last = clock;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (s.options.frames == 0) s.handleInput(dt);
    s.drawPanel(dt);
    if (!s.clock.paused && !s.options.time) s.clock.time += dt * s.clock.speed;
    s.pose(clock);
    s.updateInputs(dt, frame);
    s.checkShaders(clock);
    glm::ivec2 fb = s.window.context->framebufferSize();
    if (s.options.frames == 0 && fb != s.window.renderSize && fb.x > 0 && fb.y > 0)
      if (auto r = s.resize(fb); !r) return r.error();
    bool drawn = s.needsRaster();
    if (drawn) s.live->render();
    s.updateReference();
    s.present();
    s.recordFrame();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (s.options.withPanel && frame + 1 == s.options.frames)
      s.window.lastPixels = s.windowPixels();
    s.window.context->swapBuffers();
    s.clock.frames = frame + 1;
    if (s.options.afterFrame) s.options.afterFrame(*this, frame);
    // The reference alone on screen, still: the cores are the tracer's, but for the panel, drawn
    // again when an event comes (at once) or else 20 times a second (the reference's newest).
    if (!drawn) glfwWaitEventsTimeout(0.05);
  }
  if (s.recording.clip)
    if (auto r = s.stopRecording(); !r) return r.error();
  if (!s.options.screenshot.empty())
    if (auto r = s.saveScreenshot(s.options.screenshot); !r) return r.error();
  if (s.options.frames > 0 && s.referenceFrame().spp > 0) {  // scripted: what the reference reached
    int n = std::min(s.clock.frames, int(s.clock.frameMs.size()));
    std::vector<float> ms(s.clock.frameMs.begin() + 1, s.clock.frameMs.begin() + std::max(n, 1));
    std::sort(ms.begin(), ms.end());
    fmt::print(stderr,
               "shadelab: live reference: {}x{}, first picture {:.0f} ms after the view was "
               "set, {} spp after {} frames (median frame {:.1f} ms), {:.1f} M rays/s\n",
               s.referenceFrame().image.width, s.referenceFrame().image.height,
               s.referenceFrame().firstSeconds * 1e3, s.referenceFrame().spp, s.clock.frames,
               ms.empty() ? 0.0f : ms[ms.size() / 2], s.referenceFrame().raysPerSecond * 1e-6);
  }
  if (s.window.context->debugLog().errorCount() > 0)
    return makeError("{} OpenGL error(s) while viewing (printed above)",
                     s.window.context->debugLog().errorCount());
  return {};
}

const std::string& Viewer::sceneError() const {
  return s_->edits.sceneError;
}

const std::string& Viewer::shaderError() const {
  return s_->edits.shaderError;
}

Image8 Viewer::readback() const {
  return s_->live->renderer().readback();
}

Result<Viewer::Probe> Viewer::probe(glm::ivec2 pixel) {
  return s_->probeAt(pixel);
}

int runView(const ViewOptions& options) {
  auto viewer = Viewer::open(options);
  if (!viewer) {
    fmt::print(stderr, "shadelab: {}\n", viewer.error().message);
    return kExitUsage;
  }
  return exitCode((*viewer)->run());
}

}  // namespace shadelab
