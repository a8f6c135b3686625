// `bench`'s fur methods (bench_report.h): the renderer's way of drawing fur against the two
// it replaced, and the sweep over shells and sizes.
#include <fmt/format.h>

#include "app/app.h"
#include "app/bench_report.h"
#include "base/timing.h"
#include "builtin/scene_spec.h"
#include "compare/metrics.h"

namespace shadelab {

// Fur as drawn (back-facing shells culled, the shells drawn after the MSAA resolve) against
// the shells multisampled (culled, before the resolve) and the plain method (every shell
// triangle shaded into the multisampled target): times, and each picture's FLIP from the plain
// method's.
Result<FurMethods> furMethods(const BenchOptions& o, glm::ivec2 size, const std::string& shaderDir,
                              int frames, std::optional<int> shells) {
  const SceneSpec* spec = findBuiltinScene("fur");
  std::vector<std::string> sets = o.sets;
  if (shells) sets.push_back(fmt::format("fur.shells={}", *shells));
  auto built = buildSceneWithSets(*spec, sets, o.time, true);
  if (!built) return built.error();
  Scene* scene = &built->scene;
  FurMethods m;
  double* ms[3] = {&m.now, &m.multisampled, &m.plain};
  Image8 images[3];
  for (int method = 0; method < 3; ++method) {
    auto renderer = Renderer::create({.shaderDir = shaderDir,
                                      .width = size.x,
                                      .height = size.y,
                                      .msaa = o.msaa,
                                      .furCullBackShells = method < 2,
                                      .furShellsAfterResolve = method == 0});
    if (!renderer) return renderer.error();
    if (auto r = renderer->upload(*scene); !r) return r.error();
    std::vector<double> times;
    for (int f = 0; f <= frames; ++f) {
      auto t0 = Clock::now();
      renderer->render(*scene);
      glFinish();
      if (f > 0) times.push_back(msSince(t0));
    }
    *ms[method] = summarize(times).median;
    images[method] = renderer->readback();
  }
  auto flipNow = computeFlip(images[2], images[0]);
  if (!flipNow) return flipNow.error();
  auto flipMultisampled = computeFlip(images[2], images[1]);
  if (!flipMultisampled) return flipMultisampled.error();
  m.flipNow = flipNow->mean;
  m.flipMultisampled = flipMultisampled->mean;
  return m;
}

// The fur's cost against shell count and resolution (half, once and 1.5 times --size), both
// methods.
Result<std::vector<FurSweepPoint>> furSweep(const BenchOptions& o, glm::ivec2 base,
                                            const std::string& shaderDir) {
  std::vector<FurSweepPoint> points;
  for (glm::ivec2 size : {glm::max(base / 2, glm::ivec2(1)), base, base * 3 / 2})
    for (int shells : {8, 16, 30, 60}) {
      auto m = furMethods(o, size, shaderDir, 3, shells);
      if (!m) return m.error();
      points.push_back({size, shells, *m});
    }
  return points;
}

}  // namespace shadelab
