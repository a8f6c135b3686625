// The probe at a submission's worst pixel: probe's terms (the own shader's where it has one),
// the tracer over the pixel's FLIP window, and both values there.
#include "explain/grade_probe.h"

#include "compare/metrics.h"
#include "explain/probe_report.h"
#include "explain/probe_shaded.h"
#include "explain/shaded_trace.h"
#include "trace/probe.h"

namespace shadelab {

namespace {

Result<std::vector<std::string>> probeLines(const Scene& scene, const Image8& render,
                                            glm::ivec2 pixel, const std::string& shaderDir) {
  glm::ivec2 size(render.width, render.height);
  auto terms = probePixel(scene, size.x, size.y, pixel.x, pixel.y);
  if (!terms) return terms.error();
  if (auto r = probeOwnShader(scene, shaderDir, size, pixel, *terms); !r) return r.error();
  FlipWindow w = flipWindow(pixel.x, pixel.y, size.x, size.y);
  TraceDesc desc{.width = size.x, .height = size.y, .spp = 16};
  desc.region = {w.x, w.y, w.width, w.height};
  auto traced = traceShaded(scene, desc, shaderDir);
  if (!traced) return traced.error();
  auto report = assembleProbe(std::move(*terms), {.pixel = pixel,
                                                  .size = size,
                                                  .raster = &render,
                                                  .traced = &traced->image,
                                                  .tracedLinear = &traced->linear});
  if (!report) return report.error();
  return describeProbeReport(*report);
}

}  // namespace

void probeWorst(const Scene& scene, GradedSubmission& g, glm::ivec2 pixel, const GradeDesc& o) {
  auto lines = scene.passes.empty() ? probeLines(scene, g.render, pixel, o.shaderDir)
                                    : Result<std::vector<std::string>>(makeError(
                                          "a scene with screen passes: probe its 3D part by hand"));
  if (lines)
    g.row["probe"] = {{"pixel", {pixel.x, pixel.y}}, {"lines", *lines}};
  else
    g.row["probe_error"] = lines.error().message;
}

}  // namespace shadelab
