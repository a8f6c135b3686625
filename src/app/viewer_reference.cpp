// The viewer's live reference: the tracer refining the view on screen in the background
// (ProgressiveTrace), shown instead of the raster (R), or the FLIP map between the two.
#include <imgui.h>

#include <fmt/format.h>

#include "app/viewer_state.h"
#include "base/image.h"
#include "explain/shaded_trace.h"

namespace shadelab {

namespace {

// Uploads an RGB8 picture (top row first) into a single-sampled RGBA8 target of its size.
Result<void> uploadPicture(Framebuffer& target, const Image8& image) {
  if (target.width() != image.width || target.height() != image.height) {
    auto fb = Framebuffer::create({.width = image.width,
                                   .height = image.height,
                                   .colorFormat = GL_RGBA8,
                                   .depth = FramebufferDesc::Depth::None});
    if (!fb) return fb.error();
    target = std::move(*fb);
  }
  Image8 rows = image;
  flipVertical(rows);  // GL's rows go bottom up
  glBindTexture(GL_TEXTURE_2D, target.colorTexture().id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height,
                  image.channels == 4 ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE, rows.pixels.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return {};
}

std::pair<uint64_t, int> frameKey(const ReferenceFrame& f) {
  return {f.view, f.spp};
}

}  // namespace

// Each frame, after the raster is drawn: the tracer given the view when anything it draws
// changed (the camera, a Param or the scene, the size: at once; the animation's time: after
// the pass under way), its newest picture taken, and with FLIP shown the map computed off the
// frame loop against the raster of the same view.
void Viewer::State::updateReference() {
  if (reference.picture == Viewer::Picture::Raster) {
    reference.stop();
    return;
  }
  if (!reference.tracer)  // custom materials shaded with their own shaders, on its own context
    reference.tracer = std::make_unique<ProgressiveTrace>(4096, 0, referenceShading(shaderDir));
  ReferenceView now = live->referenceView(clock.time);
  if (ReferenceRestart restart = referenceRestart(reference.traced, now);
      restart != ReferenceRestart::None) {
    // Every frame the camera moves, at once: a view given only once it is still for a frame
    // came later after the camera stopped (measured), though the frames meanwhile were faster.
    reference.requestedView = reference.tracer->restart(live->scene(), window.renderSize,
                                                        restart == ReferenceRestart::Now);
    reference.traced = now;
  }
  if (auto frame = reference.tracer->newest(referenceFrame().view, referenceFrame().spp)) {
    reference.shown = std::move(frame);
    if (reference.picture == Viewer::Picture::Reference || !reference.showsHeat) {
      if (auto r = uploadPicture(reference.target, referenceFrame().image); !r)
        edits.sceneError = r.error().message;
      reference.showsHeat = false;
    }
  }
  if (reference.picture != Viewer::Picture::Flip) {
    if (reference.showsHeat) (void)uploadPicture(reference.target, referenceFrame().image);
    reference.showsHeat = false;
    return;
  }
  updateHeat();
}

// The raster of the view being traced against the reference: the FLIP map taken when it is
// ready, another begun for a newer picture.
void Viewer::State::updateHeat() {
  // The raster of the view being traced, read back once per view and only for the map (a
  // readback a frame would slow the window while the camera moves).
  if (reference.tracedRasterView != reference.requestedView) {
    reference.tracedRaster = live->renderer().readback();
    reference.tracedRasterView = reference.requestedView;
  }
  if (reference.heat.valid() &&
      reference.heat.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    auto c = reference.heat.get();
    if (c) {
      reference.heatMean = c->flipMean;
      reference.heatSpp = reference.heatOf.second;
      if (auto r = uploadPicture(reference.target, c->heat); !r)
        edits.sceneError = r.error().message;
      reference.showsHeat = true;
    }
  }
  bool current = referenceFrame().view == reference.requestedView && referenceFrame().spp > 0 &&
                 referenceFrame().image.width == reference.tracedRaster.width &&
                 referenceFrame().image.height == reference.tracedRaster.height;
  if (!reference.heat.valid() && current && reference.heatOf != frameKey(referenceFrame())) {
    reference.heatOf = frameKey(referenceFrame());
    reference.heat =
        std::async(std::launch::async, [frame = reference.shown, raster = reference.tracedRaster] {
          return compareImages(frame->image, raster);
        });
  }
}

void Viewer::State::Reference::stop() {
  if (!tracer) return;
  if (heat.valid()) heat.wait();
  heat = {};
  tracer.reset();  // stops the worker: the cores are the window's again
  traced.reset();
  shown.reset();  // a new tracer counts its views from 1 again
  showsHeat = false;
  requestedView = tracedRasterView = 0;
  heatOf = {};
}

bool Viewer::State::needsRaster() const {
  if (reference.picture != Viewer::Picture::Reference || !reference.traced || !reference.shown)
    return true;
  return referenceRestart(reference.traced, live->referenceView(clock.time)) !=
         ReferenceRestart::None;
}

bool Viewer::State::showsReference() const {
  if (reference.picture == Viewer::Picture::Raster || referenceFrame().spp == 0) return false;
  return reference.picture != Viewer::Picture::Flip || reference.showsHeat;
}

bool Viewer::State::presentReference() {
  if (!showsReference()) return false;
  reference.target.blitToWindow(window.context->framebufferSize());
  return true;
}

void Viewer::State::drawReferencePanel() {
  int shown = int(reference.picture);
  ImGui::TextUnformatted("picture (R):");
  ImGui::SameLine();
  ImGui::RadioButton("raster", &shown, int(Viewer::Picture::Raster));
  ImGui::SameLine();
  ImGui::RadioButton("reference", &shown, int(Viewer::Picture::Reference));
  ImGui::SameLine();
  ImGui::RadioButton("FLIP", &shown, int(Viewer::Picture::Flip));
  reference.picture = Viewer::Picture(shown);
  if (reference.picture == Viewer::Picture::Raster) return;
  std::string error = reference.tracer ? reference.tracer->error() : "";
  if (!error.empty()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "reference: %s", error.c_str());
    return;
  }
  const ReferenceFrame& f = referenceFrame();
  if (f.spp == 0 || f.view != reference.requestedView) {
    ImGui::TextUnformatted("reference: tracing the first sample...");
    return;
  }
  ImGui::Text("reference: %d spp, %.1f M rays/s, first picture %.0f ms", f.spp,
              f.raysPerSecond * 1e-6, f.firstSeconds * 1e3);
  if (!needsRaster())  // as `bench trace --live` measures it beside `trace`
    ImGui::TextUnformatted("still: no raster drawn, the cores are the tracer's");
  if (reference.picture == Viewer::Picture::Flip && reference.showsHeat)
    ImGui::Text("FLIP %.4f (raster against the reference at %d spp)", reference.heatMean,
                reference.heatSpp);
}

void Viewer::show(Picture p) {
  s_->reference.picture = p;
}

Viewer::Picture Viewer::shown() const {
  return s_->reference.picture;
}

std::optional<Viewer::Reference> Viewer::reference() const {
  const ReferenceFrame& f = s_->referenceFrame();
  if (f.spp == 0) return std::nullopt;
  bool heat = s_->reference.picture == Picture::Flip && s_->reference.showsHeat;
  return Reference{.image = f.image,
                   .spp = f.spp,
                   .view = f.view,
                   .raysPerSecond = f.raysPerSecond,
                   .firstSeconds = f.firstSeconds,
                   .flip = heat ? s_->reference.heatMean : -1.0f,
                   .flipSpp = heat ? s_->reference.heatSpp : 0};
}

Result<void> Viewer::set(const std::string& assignment) {
  // The camera's Params pose the scene every frame, as a drag sets them: no rebuild.
  bool camera = assignment.rfind("camera.", 0) == 0;
  if (auto r = s_->live->set(assignment, s_->clock.time, !camera); !r) return r.error();
  return {};
}

void Viewer::close() {
  glfwSetWindowShouldClose(s_->window.glfw, GLFW_TRUE);
}

}  // namespace shadelab
