// The BRDF lab on the page (web/brdf.js's panel, check's `brdf`): the brdf of the file open in the
// editor, at the scene's Params and its material's colors, as `brdf` and `check --as brdf`
// compute them, through the page's WebGL2 context.
#include <emscripten/emscripten.h>

#include <algorithm>

#include <fmt/format.h>

#include "explain/brdf_eval.h"
#include "explain/brdf_plots.h"
#include "explain/brdf_report.h"
#include "page/page.h"

using namespace shadelab;
using namespace shadelab::page;

namespace {

// Fewer angles and a coarser albedo than the desktop's, so that the panel follows a Param's
// slider: 10 angles to K = 64, 128 directions (SwiftShader evaluates about 1 M pairs a second).
const BrdfAnalysisDesc kPanel{.albedoAngles = {0, 10, 20, 30, 40, 50, 60, 70, 80, 89},
                              .directions = 128,
                              .firstGrid = 32,
                              .lastGrid = 64};

// --set for the brdf's scene: the page's values of the brdf's own Params, and the colors of the
// first material of the scene that runs the file.
std::vector<std::string> pageSets(const std::string& file) {
  std::vector<std::string> sets;
  const LiveScene& live = *app().live;
  for (const Material& m : live.scene().materials)
    if (m.fragmentShader == file) {
      auto v = [](glm::vec3 c) { return fmt::format("{},{},{}", c.x, c.y, c.z); };
      sets = {"material.color=" + v(glm::min(m.color, glm::vec3(1.0f))),
              "material.specular=" + v(glm::min(m.specular, glm::vec3(1.0f))),
              fmt::format("material.shininess={}", m.shininess)};
      break;
    }
  auto spec = brdfSceneSpec(file, BrdfStage::Sphere);
  if (!spec || !spec->declare) return sets;
  Params own;
  spec->declare(own);
  for (const Param& p : own.list())
    if (const Param* here = live.params().find(p.name); here && here->type == p.type)
      sets.push_back(p.name + "=" + formatParamValue(*here, here->value));
  return sets;
}

}  // namespace

extern "C" {

// `brdf FILE --json` on the page, quicker (kPanel): the report with "lines" (its text), and the
// polar plot beside the albedo curve, each `size` pixels a side, in shadelab_image ("width",
// "height"); or {error}.
EMSCRIPTEN_KEEPALIVE const char* shadelab_brdf(const char* file, int size) {
  if (!app().live) return giveError("no scene");
  size = std::clamp(size, 96, 512);
  auto subject = openBrdf(file, pageSets(file), kShaderDir);
  if (!subject) return giveError(subject.error().message);
  auto physics = analyzeBrdf(subject->evaluator->function(), kPanel);
  if (!physics) return giveError(physics.error().message);
  auto plots = measurePlots(subject->evaluator->function());
  if (!plots) return giveError(plots.error().message);
  Image8 sheet = Image8::create(2 * size, size, 3);
  blit(polarPanel(*plots, size).image, sheet, 0, 0);
  blit(albedoPanel(*physics, size).image, sheet, size, 0);
  keepImage(sheet);
  Json j = Json::parse(brdfReportJson(*physics, file, subject->params));
  j["lines"] = describeBrdf(*physics);
  j["width"] = sheet.width;
  j["height"] = sheet.height;
  return give(j.dump());
}

}  // extern "C"
