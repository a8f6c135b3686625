// `shadelab trace`: the reference ray tracer; `shadelab compare <scene>`: raster | trace | FLIP.
#include <cassert>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>

#include <fmt/format.h>

#include "app/app.h"
#include "base/image_io.h"
#include "builtin/scene_spec.h"
#include "explain/shaded_trace.h"
#include "gpu/context.h"
#include "raster/renderer.h"
#include "scene/system_values.h"
#include "scenefile/scene_file.h"
#include "trace/tracer.h"

namespace shadelab {

namespace fs = std::filesystem;

Result<Scene> sceneFor(const TracedSceneOptions& o) {
  auto spec = openScene(o.scene);
  if (!spec) return spec.error();
  auto built = buildSceneWithSets(**spec, o.sets, o.time);
  if (!built) return built.error();
  return std::move(built->scene);
}

namespace {

// A progress bar on stderr, for traces that take more than a second.
std::function<void(float)> progressBar() {
  auto start = std::chrono::steady_clock::now();
  return [start, shown = false](float f) mutable {
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (s < 1.0 && !shown) return;
    shown = true;
    int bar = int(f * 40.0f);
    fmt::print(stderr, "\rtrace [{:<40}] {:3.0f}% {:.1f} s", std::string(size_t(bar), '#'),
               f * 100.0f, s);
    if (f >= 1.0f) fmt::print(stderr, "\n");
  };
}

}  // namespace

Result<TraceResult> traceFor(const TracedSceneOptions& o, const Scene& scene, glm::ivec2 size) {
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  std::vector<std::string> notes;
  auto traced = traceShaded(scene,
                            {.width = size.x,
                             .height = size.y,
                             .spp = o.spp,
                             .threads = o.threads,
                             .progress = o.quiet ? nullptr : progressBar(),
                             .levelZero = o.gpuBrdfs},
                            *shaderDir, &notes, o.gpuBrdfs);
  for (const std::string& note : notes) fmt::print(stderr, "shadelab: trace: {}\n", note);
  if (traced && traced->records.discarded > 0)
    fmt::print(stderr,
               "shadelab: trace: {} of {} hits were discarded by their shader; the trace shows "
               "them black (it does not go on through them)\n",
               traced->records.discarded, traced->records.records);
  return traced;
}

// The scene's screen passes over the traced picture of its 3D part (their "scene" channel), as
// the rasterizer applies them over its own: so that a trace compares like with like.
Result<void> applyPasses(const TracedSceneOptions& o, const Scene& scene, TraceResult& traced) {
  if (scene.passes.empty()) return {};
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  auto context = createHeadlessContext({});
  if (!context) return context.error();
  auto renderer = Renderer::create(
      {.shaderDir = *shaderDir, .width = traced.linear.width, .height = traced.linear.height});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(scene); !r) return r.error();
  traced.image = renderer->passesOver(scene, traced.linear);
  return {};
}

namespace {

Result<void> trace(const TraceOptions& options) {
  const TracedSceneOptions& o = options.traced;
  if (auto r = checkRenderSettings(o.size, o.time, 1); !r) return r.error();
  auto size = parseSize(o.size);
  std::string output =
      options.output.empty() ? fs::path(o.scene).stem().string() + "-trace.png" : options.output;
  if (auto r = checkOutputFile(output); !r) return r.error();
  auto scene = sceneFor(o);
  if (!scene) return scene.error();
  auto traced = traceFor(o, *scene, *size);
  if (!traced) return traced.error();
  if (auto r = applyPasses(o, *scene, *traced); !r) return r.error();
  if (auto r = saveImage(traced->image, output); !r) return r.error();
  fmt::print("{}\n", output);
  double camera = double(size->x) * double(size->y) * double(o.spp);
  fmt::print(stderr,
             "shadelab: traced {}x{} at {} spp in {:.2f} s: {:.2f} M rays/s ({:.2f} M camera "
             "rays/s)\n",
             size->x, size->y, o.spp, traced->seconds,
             double(traced->rays) / traced->seconds * 1e-6, camera / traced->seconds * 1e-6);
  const RecordStats& r = traced->records;
  if (r.records > 0)
    fmt::print(stderr,
               "shadelab: {} hits shaded by their materials' own shaders, in {} draws: {:.2f} s "
               "in the GPU driver\n",
               r.records, r.batches, r.seconds);
  return {};
}

Result<int> compareScene(const CompareOptions& options) {
  const TracedSceneOptions& o = options.traced;
  if (auto r = checkRenderSettings(o.size, o.time, 4); !r) return r.error();
  auto size = parseSize(o.size);
  std::string output =
      options.output.empty() ? fs::path(o.scene).stem().string() + "-compare.png" : options.output;
  if (auto r = checkOutputFile(output); !r) return r.error();
  auto scene = sceneFor(o);
  if (!scene) return scene.error();
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  auto raster = rasterize(*scene, *size, *shaderDir);
  if (!raster) return raster.error();
  auto traced = traceFor(o, *scene, *size);
  if (!traced) return traced.error();
  if (auto r = applyPasses(o, *scene, *traced); !r) return r.error();
  auto c = compareImages(traced->image, *raster);
  if (!c) return c.error();
  Image8 sheet = createContactSheet(
      {{"raster", *raster},
       {"trace (reference)", traced->image},
       {fmt::format("FLIP {:.3f} (max {:.2f})", c->flipMean, c->flipMax), c->heat}},
      size->x);
  if (auto r = saveImage(sheet, output); !r) return r.error();
  return reportComparison(*c, o.scene + " (trace)", o.scene + " (raster)", output, options);
}

}  // namespace

int runTrace(const TraceOptions& options) {
  return exitCode(trace(options));
}

int runCompareScene(const CompareOptions& options) {
  auto r = compareScene(options);
  if (!r) {
    fmt::print(stderr, "shadelab: {}\n", r.error().message);
    return kExitUsage;
  }
  return *r;
}

}  // namespace shadelab
