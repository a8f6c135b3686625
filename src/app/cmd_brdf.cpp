// `shadelab brdf FILE`: BRDF Explorer's views of any brdf the lab runs, and its physics
// (explain/brdf_*.h, docs/explain.md "The BRDF lab"). Exit 0, or 2 where the file is bad or
// does not compile.
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "app/app.h"
#include "base/image_io.h"
#include "explain/brdf_eval.h"
#include "explain/brdf_report.h"
#include "explain/brdf_sheet.h"
#include "explain/brdf_views.h"
#include "gpu/context.h"

namespace shadelab {

namespace {

Result<Image8> sheet(const BrdfOptions& o, BrdfEvaluator& e, const BrdfPhysics& physics,
                     const std::string& shaderDir, const std::vector<std::string>& params) {
  auto data = measurePlots(e.function());
  if (!data) return data.error();
  BrdfPictures pictures;
  auto sphere = litSphere(e.scene(), shaderDir, o.size);
  if (!sphere) return sphere.error();
  pictures.sphere = std::move(*sphere);
  auto lobe = lobePicture(*data, shaderDir, o.size);
  if (!lobe) return lobe.error();
  pictures.lobe = std::move(*lobe);
  auto teapotSpec = brdfSceneSpec(o.file, BrdfStage::Teapot);
  if (!teapotSpec) return teapotSpec.error();
  auto teapot = buildSceneWithSets(*teapotSpec, o.sets, 0.0f);
  if (!teapot) return teapot.error();
  auto traced = tracedTeapot(teapot->scene, shaderDir, o.size, o.spp, nullptr);
  if (!traced) return traced.error();
  pictures.teapot = std::move(*traced);
  return brdfSheet({.title = o.file, .params = params, .panel = o.size, .spp = o.spp}, physics,
                   *data, pictures);
}

Result<int> brdf(const BrdfOptions& o) {
  if (o.size < 128 || o.size > 1024) return makeError("--size {}: expected 128 to 1024", o.size);
  if (o.spp < 1 || o.spp > 4096) return makeError("--spp {}: expected 1 to 4096", o.spp);
  auto shaderDir = findShaderDir(o.shaderDir);
  if (!shaderDir) return shaderDir.error();
  auto context = createHeadlessContext({.debug = kDebugBuild});
  if (!context) return context.error();
  auto subject = openBrdf(o.file, o.sets, *shaderDir);
  if (!subject) return subject.error();
  for (const std::string& w : subject->evaluator->warnings())
    fmt::print(stderr, "shadelab: warning: {}\n", w);
  auto physics = analyzeBrdf(subject->evaluator->function());
  if (!physics) return physics.error();
  const std::vector<std::string>& params = subject->params;
  std::string output = o.output;
  if (output.empty() && !o.json) output = subject->spec.name + "-brdf.png";
  if (!output.empty()) {
    auto picture = sheet(o, *subject->evaluator, *physics, *shaderDir, params);
    if (!picture) return picture.error();
    if (auto r = saveImage(*picture, output); !r) return r.error();
  }
  if (o.json) {
    fmt::print("{}\n", brdfReportJson(*physics, o.file, params));
  } else {
    for (const std::string& line : describeBrdf(*physics)) fmt::print("{}\n", line);
    fmt::print("wrote {}\n", output);
  }
  return 0;
}

}  // namespace

int runBrdf(const BrdfOptions& options) {
  auto result = brdf(options);
  if (!result) return exitCode(result.error());
  return *result;
}

}  // namespace shadelab
