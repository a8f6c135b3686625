// A trace that shades the materials on the surface entry point with their own shaders, through
// the GPU driver (raster/pass_records.h), as every tool that shows a trace asks for it: `trace`,
// `compare`, `probe`, `grade --trace`, `bench trace`.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "gpu/context.h"
#include "raster/renderer.h"
#include "scene/scene.h"
#include "trace/progressive.h"
#include "trace/tracer.h"

namespace shadelab {

// Whether the scene has a material the tracer shades with its own shader (a custom one on the
// surface entry point); with `builtins`, a built-in brdf counts too.
bool hasShadedMaterials(const Scene& scene, const std::string& shaderDir, bool builtins = false);

// The records pass for one scene: on the thread's current GL context, else on a headless one of
// its own (made only where the scene has a material to shade: a trace of built-in techniques
// needs no GL). The scene must outlive it.
class TraceShading {
 public:
  // `builtins`: the built-in brdfs through the pass too (the test that holds them to the C++).
  static Result<std::unique_ptr<TraceShading>> create(const Scene& scene,
                                                      const std::string& shaderDir,
                                                      bool builtins = false);
  ~TraceShading();
  // What TraceDesc::shader takes; null where the scene has nothing to shade.
  RecordShader* shader() const { return shader_.get(); }
  // What the shaders read that the trace gives otherwise than the rasterizer (once each).
  std::vector<std::string> notes() const;

 private:
  TraceShading() = default;
  std::unique_ptr<Context> context_;
  std::optional<Renderer> renderer_;
  std::unique_ptr<RecordShader> shader_;
};

// The live reference's (trace/progressive.h): a TraceShading on the worker's own headless
// context, made again where a view changes what its programs compile — a material's technique,
// shader (its text too: a live edit), textures or emission, the lights that are on, the sky.
std::unique_ptr<ReferenceShading> referenceShading(const std::string& shaderDir);

// Tracer::create, TraceShading::create, then the trace (desc.shader set): `seconds` counts it all.
// `notes`, where given, gets TraceShading's; `builtins` as TraceShading::create's.
Result<TraceResult> traceShaded(const Scene& scene, TraceDesc desc, const std::string& shaderDir,
                                std::vector<std::string>* notes = nullptr, bool builtins = false);

}  // namespace shadelab
