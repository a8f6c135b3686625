// `shadelab list`: every scene and its parameters; for one scene, its custom shaders' inputs.
#include <algorithm>
#include <cstdio>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/app.h"
#include "builtin/scene_spec.h"
#include "gpu/context.h"
#include "raster/renderer.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace {

void listScene(const SceneSpec& spec, bool verbose) {
  fmt::print("{:<12} {}\n", spec.name, spec.description);
  if (!verbose) return;
  {
    Params params = defaultParams(spec);
    for (const Param& p : params.list()) {
      std::string range;
      if (p.type == ParamType::Int || p.type == ParamType::Float || p.type == ParamType::Vec3 ||
          p.type == ParamType::Color)
        range = p.type == ParamType::Int ? fmt::format(" [{}, {}]", int(p.min), int(p.max))
                                         : fmt::format(" [{}, {}]", p.min, p.max);
      if (p.type == ParamType::Choice)
        range = fmt::format(" {{{}}}", fmt::format("{}", fmt::join(p.choices, "|")));
      std::string value = formatParamValue(p, p.value);
      fmt::print("    {:<18} {:<6} = {:<16}{}  {}\n", p.name, paramTypeName(p.type),
                 value.empty() ? "\"\"" : value, range, p.description);
    }
  }
}

// A scene's custom programs: what feeds each uniform and attribute, and what nothing does
// (uploaded on a small headless target: the driver lists what the shaders use).
Result<void> listFeeds(const SceneSpec& spec) {
  Params params = defaultParams(spec);
  std::vector<std::string> warnings;
  auto scene = buildScene(spec, params, 0.0f, warnings);
  if (!scene) return scene.error();
  bool custom = std::any_of(scene->materials.begin(), scene->materials.end(),
                            [](const Material& m) { return m.technique == Technique::Custom; });
  if (!custom) return {};
  auto shaderDir = findShaderDir("");
  if (!shaderDir) return shaderDir.error();
  auto context = createHeadlessContext({});
  if (!context) return context.error();
  auto renderer = Renderer::create({.shaderDir = *shaderDir, .width = 16, .height = 16, .msaa = 1});
  if (!renderer) return renderer.error();
  if (auto r = renderer->upload(*scene); !r) return r.error();
  fmt::print("  custom shaders' inputs, and what feeds them:\n");
  for (const std::string& line : renderer->feedReport()) fmt::print("    {}\n", line);
  for (const std::string& w : renderer->warnings()) fmt::print("    warning: {}\n", w);
  return {};
}

}  // namespace

int runList(const std::string& scene, bool verbose) {
  if (scene.empty()) {
    for (const SceneSpec& spec : builtinScenes()) listScene(spec, verbose);
    return 0;
  }
  auto spec = openScene(scene);
  if (!spec) {
    fmt::print(stderr, "shadelab: {}\n", spec.error().message);
    return kExitUsage;
  }
  listScene(**spec, verbose);
  if (verbose) return exitCode(listFeeds(**spec));
  return 0;
}

}  // namespace shadelab
