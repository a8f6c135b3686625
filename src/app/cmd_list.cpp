// `shadelab list`: every scene and its parameters.
#include <cstdio>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/app.h"
#include "demos/demo.h"
#include "scenefile/scene_file.h"

namespace shadelab {

namespace {

void listScene(const Demo& demo, bool verbose) {
  fmt::print("{:<12} {}\n", demo.name, demo.description);
  if (!verbose) return;
  {
    Params params = demoParams(demo);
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

}  // namespace

int runList(const std::string& scene, bool verbose) {
  if (scene.empty()) {
    for (const Demo& demo : demos()) listScene(demo, verbose);
    return 0;
  }
  auto demo = openScene(scene);
  if (!demo) {
    fmt::print(stderr, "shadelab: {}\n", demo.error().message);
    return kExitUsage;
  }
  listScene(**demo, verbose);
  return 0;
}

}  // namespace shadelab
