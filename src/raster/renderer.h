// The rasterizer: uploads a Scene and draws it as a sequence of passes (shadows -> mirrors ->
// opaque -> sky -> fur -> the MSAA resolve; the post pass only for a linear target), each an
// object owning its programs and GL state: the uploaded scene they all draw with (SceneGpu), the
// frame's targets, and one object a pass (raster/pass_*.h).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/hit_records.h"
#include "base/image.h"
#include "raster/frame.h"
#include "raster/frame_targets.h"
#include "raster/pass_fur.h"
#include "raster/pass_mirrors.h"
#include "raster/pass_screen.h"
#include "raster/pass_shadow_debug.h"
#include "raster/pass_shadows.h"
#include "raster/pass_sky.h"
#include "raster/renderer_desc.h"
#include "raster/scene_gpu.h"

namespace shadelab {

class Renderer {
 public:
  // Needs a current GL context; fails on bad sizes, sample counts or post/sky shaders.
  static Result<Renderer> create(const RendererDesc& desc);

  // Uploads meshes, textures and the environment and builds every program the materials'
  // techniques need. Call again when the scene's meshes, textures, techniques or environment
  // change; transforms, lights, camera and material parameters may change freely. Fails on more
  // than kMaxLights lights, a planar mirror whose mesh is not flat, or fur without shells.
  Result<void> upload(const Scene& scene);
  // Rebuilds every program from its files; on failure the old programs stay in use.
  Result<void> reloadShaders();
  // Every file the programs were built from (includes too): what a live editor should watch.
  std::vector<std::string> shaderFiles() const;

  // Draws the scene into the output target: an sRGB8 target encoded on write (or, for a linear
  // target, RGBA16F then the post pass), resolved where multisampled.
  void render(const Scene& scene);
  // The last render, RGB8 sRGB, top row first.
  Image8 readback() const;
  // The last render in linear RGB, top row first: before the post pass, unclamped, with
  // `linearTarget`; else the output's 8-bit sRGB decoded.
  ImageF readbackLinear() const;
  // The scene's screen passes over another renderer's picture of its 3D part (the tracer's:
  // `linear`, RGB, top row first, the picture's size) as their "scene" channel: what render()
  // then readback() give with this one's. The scene must have been uploaded.
  Image8 passesOver(const Scene& scene, const ImageF& linear);

  // What runs the scene's surface entry-point materials' own shaders on the tracer's hits
  // (raster/pass_records.h; with `builtins`, the built-in brdfs' too), through this renderer's
  // uploaded scene: it must stay uploaded while the result is used, on this context's thread.
  Result<std::unique_ptr<RecordShader>> recordShader(const Scene& scene, bool builtins = false);

  const RenderStats& stats() const { return stats_; }
  // What upload() found unfed in the custom shaders ("file:line: uniform 'x' is never set: ..."),
  // and, for each custom program, what feeds each of its uniforms and attributes.
  const std::vector<std::string>& warnings() const { return gpu_.warnings(); }
  std::vector<std::string> feedReport() const;
  // Called as each pass of render() ends — "shadows", "clear", "mirrors", "opaque", "sky",
  // "fur", "debug", "resolve", "post" — for `bench --passes`, which finishes the GL work there and
  // reads the clock. Empty (the default): nothing is called.
  void setPassObserver(std::function<void(const char* pass)> observer) {
    passObserver_ = std::move(observer);
  }
  int width() const { return desc_.width; }
  int msaa() const { return desc_.msaa; }  // the samples per pixel drawn (0 resolved)
  int height() const { return desc_.height; }
  // The picture, sRGB bytes (the window and readback() read it).
  const Framebuffer& output() const {
    return screen_.drawn() ? screen_.output() : targets_.output();  // the last screen pass's
  }

 private:
  // What upload() checks before anything changes: lights, mirrors, fur's shells, custom shaders.
  Result<void> checkScene(const Scene& scene) const;
  // The scene's target bound and cleared, the fixed state set, the environment and materials.
  void passClear(const RasterFrame& frame);
  // The picture before the resolve: a debug view, or mirrors, opaque, sky and fur.
  void passWorld(const RasterFrame& frame, const RenderView& direct, bool debugView, bool furLate);
  // Opaque geometry in linear HDR (the mirrors' surfaces in a mirror's view alone).
  void passOpaque(const RasterFrame& frame, const RenderView& view);
  // Everything but the mirrors' own surfaces, as a view sees it: opaque, sky, fur.
  void drawWorld(const RasterFrame& frame, const RenderView& view);
  void passDone(const char* pass);

  RendererDesc desc_;
  SceneGpu gpu_;          // the uploaded scene every pass draws with
  FrameTargets targets_;  // the scene's target, its resolve, the post pass, the output
  ShadowPass shadows_;
  MirrorPass mirrors_;
  SkyPass sky_;
  FurPass fur_;
  ShadowDebugPass shadowDebug_;
  ScreenPasses screen_;
  bool skipPasses_ = false;  // render() draws the 3D part alone (passesOver's depth)
  RenderStats stats_;
  std::function<void(const char*)> passObserver_;
};

}  // namespace shadelab
