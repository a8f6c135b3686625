// A scene file's spec built at its Params' defaults and uploaded to a renderer without MSAA:
// what the dialect tests (channels, Shadertoy's JSON, the shader-toy extension, the second
// wave) draw and read back.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "base/error.h"
#include "base/image.h"
#include "builtin/scene_spec.h"
#include "gl/gl_environment.h"
#include "raster/renderer.h"
#include "scenefile/scene_file.h"
#include "test_support.h"

namespace shadelab::test {

struct UploadedScene {
  Scene scene;
  std::unique_ptr<Renderer> renderer;
};
// The build's warnings go to `warnings`; the upload's are the renderer's (warnings()).
Result<UploadedScene> uploadScene(const SceneSpec& spec, int width, int height,
                                  std::vector<std::string>& warnings);

// A scene file's spec exported beside `dir` and written back as Shadertoy's JSON
// (export --shadertoy).
Result<std::string> shadertoyBack(const SceneSpec& spec, const std::string& dir,
                                  std::vector<std::string>& warnings);

// A GL test with a folder of its own: a file written there (Shadertoy's JSON, a scene file) and
// loaded, or the one line its load fails with; loaded and uploaded without a warning (warned:
// what the build and upload said); written back as Shadertoy's JSON.
class DialectFileTest : public GlTest {
 protected:
  Result<UploadedScene> upload(const std::string& text, int width, int height) {
    auto spec = load(text);
    if (!spec) return spec.error();
    warned.clear();
    auto up = uploadScene(*spec, width, height, warned);
    if (up)
      for (const std::string& w : up->renderer->warnings()) warned.push_back(w);
    return up;
  }
  Result<std::string> back(const SceneSpec& spec) {
    return shadertoyBack(spec, dir.path(), warned);
  }
  std::vector<std::string> warned;
  Result<SceneSpec> load(const std::string& text) {
    return loadSceneFile(dir.write("toy.json", text));
  }
  std::string error(const std::string& text) {
    auto r = load(text);
    return r ? std::string("(no error)") : r.error().message;
  }
  TempDir dir;
};

// Pixel (x, y) of an RGB8 read-back from the bottom left, as gl_FragCoord counts.
inline glm::ivec3 pixelAt(const Image8& image, int x, int y) {
  const uint8_t* p =
      &image.pixels[(size_t(image.height - 1 - y) * size_t(image.width) + size_t(x)) * 3];
  return {p[0], p[1], p[2]};
}
// The byte a value in [0, 1] is stored as.
inline int byteOf(float v) {
  return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

}  // namespace shadelab::test
