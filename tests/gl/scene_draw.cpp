// A spec built and uploaded (tests/gl/scene_draw.h).
#include "gl/scene_draw.h"

#include <filesystem>

#include "gl/gl_environment.h"
#include "scenefile/export.h"
#include "scenefile/shadertoy_json.h"

namespace shadelab::test {

Result<UploadedScene> uploadScene(const SceneSpec& spec, int width, int height,
                                  std::vector<std::string>& warnings) {
  auto scene = buildScene(spec, defaultParams(spec), 0.0f, warnings);
  if (!scene) return scene.error();
  auto r =
      Renderer::create({.shaderDir = shaderDir(), .width = width, .height = height, .msaa = 1});
  if (!r) return r.error();
  if (auto up = r->upload(*scene); !up) return up.error();
  return UploadedScene{std::move(*scene), std::make_unique<Renderer>(std::move(*r))};
}

Result<std::string> shadertoyBack(const SceneSpec& spec, const std::string& dir,
                                  std::vector<std::string>& warnings) {
  std::string out = (std::filesystem::path(dir) / "back.json").string();
  auto text = exportScene(spec, defaultParams(spec), 0.0f, out, warnings);
  if (!text) return text.error();
  auto doc = parseJson(*text, out);
  if (!doc) return doc.error();
  return scene_file::shadertoyJson(*doc, dir, warnings);
}

}  // namespace shadelab::test
