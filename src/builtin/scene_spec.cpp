// A scene spec's Params with `--set`s applied, and its scene built from them.
#include "builtin/scene_spec.h"

#include <cstdio>

#include <fmt/format.h>

namespace shadelab {

Result<Params> paramsWithSets(const SceneSpec& spec, const std::vector<std::string>& sets,
                              bool onlyKnown) {
  Params params = defaultParams(spec);
  for (const std::string& s : sets) {
    if (onlyKnown && !params.has(s.substr(0, s.find('=')))) continue;
    if (auto r = params.assign(s); !r) return makeError("{}: {}", spec.name, r.error().message);
  }
  return params;
}

Result<BuiltScene> buildSceneWithSets(const SceneSpec& spec, const std::vector<std::string>& sets,
                                      float time, bool onlyKnown) {
  auto params = paramsWithSets(spec, sets, onlyKnown);
  if (!params) return params.error();
  BuiltScene b{std::move(*params), {}};
  std::vector<std::string> warnings;
  auto scene = buildScene(spec, b.params, time, warnings);
  for (const std::string& w : warnings) fmt::print(stderr, "shadelab: warning: {}\n", w);
  if (!scene) return makeError("{}: {}", spec.name, scene.error().message);
  b.scene = std::move(*scene);
  return b;
}

}  // namespace shadelab
