// The viewer's panel: scene picker, time, frame times, the Params as widgets, shader errors.
#include <imgui.h>

#include <fmt/format.h>

#include "app/param_panel.h"
#include "app/viewer_state.h"

namespace shadelab {

// The last probe (P over the picture): the tracer's terms there, the rasterizer's value, and
// the watched expression's; the watch is typed here (FILE:LINE:EXPR, Enter).
void Viewer::State::drawProbe() {
  ImGui::SetNextWindowPos(ImVec2(400, 10), ImGuiCond_FirstUseEver);
  ImGui::Begin("probe (P over the picture)");
  if (ImGui::InputText("watch", probing.watchText.data(), probing.watchText.size(),
                       ImGuiInputTextFlags_EnterReturnsTrue)) {
    std::string text = probing.watchText.data();
    auto w = parseShaderWatch(text);
    probing.watch = text.empty() || !w ? std::nullopt : std::optional<ShaderWatch>(*w);
    if (probing.last) {
      glm::ivec2 pixel = probing.last->pixel;
      (void)probeAt(pixel);
      if (!text.empty() && !w) probing.last->watchError = w.error().message;
    }
  }
  if (probing.last) {
    const Viewer::Probe& p = *probing.last;
    ImGui::Text("pixel %d,%d  raster sRGB (%d, %d, %d)", p.pixel.x, p.pixel.y, p.raster.x,
                p.raster.y, p.raster.z);
    if (p.referenceSpp > 0)
      ImGui::Text("live reference sRGB (%d, %d, %d) at %d spp", p.reference.x, p.reference.y,
                  p.reference.z, p.referenceSpp);
    for (const std::string& line : describeProbe(p.terms)) ImGui::TextUnformatted(line.c_str());
    if (!p.watchError.empty())
      ImGui::TextWrapped("watch: %s", p.watchError.c_str());
    else if (probing.watch && p.watchedComponents == 0)
      ImGui::TextUnformatted("watch: the line did not run for this pixel");
    else if (probing.watch)
      ImGui::Text("watch %s = (%.6g, %.6g, %.6g)", probing.watch->expression.c_str(), p.watched.x,
                  p.watched.y, p.watched.z);
  }
  ImGui::End();
}

// The frame times of the last frames as a plot, their mean as its overlay.
void Viewer::State::drawFrameTimes(float dt) {
  clock.frameMs[size_t(clock.frames % int(clock.frameMs.size()))] = dt * 1000.0f;
  float sum = 0.0f;
  for (float v : clock.frameMs) sum += v;
  int n = std::min(clock.frames + 1, int(clock.frameMs.size()));
  std::string overlay = fmt::format("{:.1f} ms ({:.0f} fps)", sum / float(n),
                                    1000.0f * float(n) / std::max(sum, 1e-3f));
  ImGui::PlotLines("frame", clock.frameMs.data(), int(clock.frameMs.size()),
                   (clock.frames + 1) % int(clock.frameMs.size()), overlay.c_str(), 0.0f, 50.0f,
                   ImVec2(0, 50));
}

// A shader edit that does not compile: the driver's message, over the picture.
void Viewer::State::drawShaderError() {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y - 10), ImGuiCond_Always,
                          ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x * 0.9f, 0), ImGuiCond_Always);
  ImGui::Begin("shader error", nullptr,
               ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "still drawing with the last good shaders:");
  ImGui::TextWrapped("%s", edits.shaderError.c_str());
  ImGui::End();
}

void Viewer::State::drawPanel(float dt) {
  if (probing.last || probing.watch) drawProbe();
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380 * ImGui::GetIO().FontGlobalScale, 560),
                           ImGuiCond_FirstUseEver);
  ImGui::Begin("shadelab");
  const SceneSpec& spec = live->spec();
  if (ImGui::BeginCombo("scene", spec.name.c_str())) {
    for (const SceneSpec& d : builtinScenes())
      if (ImGui::Selectable(d.name.c_str(), &d == &spec) && &d != &spec)
        if (auto r = selectScene(
                std::shared_ptr<const SceneSpec>(std::shared_ptr<const SceneSpec>(), &d), false);
            !r)
          edits.sceneError = r.error().message;
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("%s", live->spec().description.c_str());

  ImGui::Checkbox("pause", &clock.paused);
  ImGui::SameLine();
  if (ImGui::Button("step")) clock.time += 1.0f / 60.0f;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("speed", &clock.speed, 0.0f, 4.0f, "%.2fx");
  ImGui::DragFloat("time", &clock.time, 0.01f, -1000.0f, 1000.0f, "%.2f s");
  ImGui::Checkbox("fly (WASD, QE, drag to look)", &keys.fly);

  drawFrameTimes(dt);
  ImGui::Text("%s | %dx%d, %dx MSAA | F12: screenshot", window.context->info().renderer.c_str(),
              window.renderSize.x, window.renderSize.y,
              live->hasRenderer() ? live->renderer().msaa() : options.msaa);
  drawReferencePanel();
  if (!edits.sceneError.empty())
    ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", edits.sceneError.c_str());
  for (const std::string& w : live->warnings())
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "warning: %s", w.c_str());
  ImGui::Separator();
  ParamPanelResult changed = drawParamPanel(live->params());
  if (changed.changed) edits.dirty = true;
  if (edits.dirty && (changed.finished || viewerClock() - edits.lastRebuild > 0.25)) {
    auto r = rebuild();
    edits.sceneError = r ? std::string() : r.error().message;
  }
  ImGui::End();

  if (!edits.shaderError.empty()) drawShaderError();
}

// Live editing: on any change to a shader file, rebuild every program; on failure keep the last
// good ones and show the error until a save fixes it.
void Viewer::State::checkShaders(double now) {
  if (options.frames == 0 && now - edits.lastWatch < 0.25) return;
  edits.lastWatch = now;
  checkSceneFile();
  auto r = live->reloadChangedShaders();
  if (r && !*r) return;  // nothing changed
  std::string error = r ? std::string() : r.error().message;
  if (error != edits.shaderError) {
    if (!error.empty())
      fmt::print(stderr, "shadelab: shader reload failed: {}\n", error);
    else
      fmt::print(stderr, "shadelab: shaders reloaded\n");
  }
  edits.shaderError = error;
}

// The renderer's output, scaled to the window; the panel goes on top.

}  // namespace shadelab
