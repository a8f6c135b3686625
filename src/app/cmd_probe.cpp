// `shadelab probe SCENE --pixel X,Y`: what one pixel sees — the surface, each light's terms (the
// tracer's equations: trace/probe.h) — beside the rasterizer's and the tracer's values there
// (what `render` and `trace` write at that size) and FLIP at that pixel.
#include <cstdio>
#include <regex>

#include <fmt/format.h>

#include "app/app.h"
#include "explain/probe_report.h"
#include "explain/probe_shaded.h"
#include "explain/watch.h"
#include "gpu/context.h"
#include "raster/renderer.h"
#include "trace/probe.h"

namespace shadelab {

namespace {

Result<glm::ivec2> parsePixel(const std::string& text, glm::ivec2 size) {
  std::smatch m;
  static const std::regex re(R"(^(\d{1,5}),(\d{1,5})$)");
  if (!std::regex_match(text, m, re))
    return makeError("--pixel '{}': expected X,Y (pixels, 0,0 top left)", text);
  glm::ivec2 p(std::stoi(m[1]), std::stoi(m[2]));
  if (p.x >= size.x || p.y >= size.y)
    return makeError("--pixel {},{}: outside the {}x{} picture (0..{}, 0..{})", p.x, p.y, size.x,
                     size.y, size.x - 1, size.y - 1);
  return p;
}

Result<void> probe(const ProbeOptions& o) {
  if (auto r = checkRenderSettings(o.traced.size, o.traced.time, 1); !r) return r.error();
  auto size = parseSize(o.traced.size);
  if (!size) return size.error();
  auto pixel = parsePixel(o.pixel, *size);
  if (!pixel) return pixel.error();
  auto scene = sceneFor(o.traced);
  if (!scene) return scene.error();
  auto shaderDir = findShaderDir(o.traced.shaderDir);
  if (!shaderDir) return shaderDir.error();
  auto terms = probePixel(*scene, size->x, size->y, pixel->x, pixel->y);
  if (!terms) return terms.error();
  if (auto r = probeOwnShader(*scene, *shaderDir, *size, *pixel, *terms); !r) return r.error();
  auto raster = rasterize(*scene, *size, *shaderDir);  // as `render` draws it
  if (!raster) return raster.error();
  auto traced = traceFor(o.traced, *scene, *size);
  if (!traced) return traced.error();
  bool passes = !scene->passes.empty();
  if (auto r = applyPasses(o.traced, *scene, *traced); !r) return r.error();
  std::optional<WatchMap> watched;
  std::optional<ShaderWatch> watch;
  if (!o.watch.empty()) {
    auto w = parseShaderWatch(o.watch);
    if (!w) return w.error();
    auto context = createHeadlessContext({});
    if (!context) return context.error();
    auto map = renderWatch(*scene, *size, *shaderDir, *w);
    if (!map) return map.error();
    watch = *w;
    watched = std::move(*map);
  }
  auto report =
      assembleProbe(std::move(*terms), {.pixel = *pixel,
                                        .size = *size,
                                        .raster = &*raster,
                                        .traced = &traced->image,
                                        .tracedLinear = passes ? nullptr : &traced->linear,
                                        .watched = watched ? &*watched : nullptr,
                                        .watch = watch ? &*watch : nullptr});
  if (!report) return report.error();
  if (o.json) {
    fmt::print("{}\n", probeReportJson(*report));
  } else {
    for (const std::string& line : describeProbeReport(*report)) fmt::print("{}\n", line);
  }
  return {};
}

}  // namespace

int runProbe(const ProbeOptions& options) {
  return exitCode(probe(options));
}

}  // namespace shadelab
