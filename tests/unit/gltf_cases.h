// The glTF tests' shared cases: a textured quad (its images written beside it), the error a
// file gives, and a one-place edit of a file's JSON.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "base/image_io.h"
#include "gltf_builder.h"
#include "import/gltf.h"
#include "scene/shapes.h"
#include "test_support.h"

namespace shadelab::test {

inline GltfParts texturedQuad() {
  GltfParts p{.mesh = createPlane({.halfSize = 1.0f})};
  p.materials = R"([{"name": "paint", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1],
    "baseColorTexture": {"index": 0}, "metallicFactor": 0, "roughnessFactor": 0.5},
    "normalTexture": {"index": 1, "scale": 0.7}}])";
  p.textures = R"([{"source": 0}, {"source": 1}])";
  p.images = R"([{"uri": "color.png"}, {"uri": "normals.png"}])";
  return p;
}

inline void writeImages(const TempDir& dir) {
  Image8 color = Image8::create(4, 2, 3, 200), normals = Image8::create(2, 2, 3, 128);
  color.pixels[0] = 10;
  ASSERT_TRUE(savePng(color, dir.path("color.png")));
  ASSERT_TRUE(savePng(normals, dir.path("normals.png")));
}

// Loads `json` (with the quad's buffer next to it) and returns the error.
inline std::string errorOf(const TempDir& dir, const GltfParts& parts,
                           const std::function<void(std::string&)>& edit = {}) {
  GltfFile f = buildGltf(parts);
  if (edit) edit(f.json);
  std::string path = writeGltf(dir.path(), "bad", f);
  auto model = loadGltf(path);
  if (model) return "(loaded)";
  EXPECT_EQ(model.error().message.find('\n'), std::string::npos) << model.error().message;
  EXPECT_NE(model.error().message.find(path), std::string::npos) << model.error().message;
  return model.error().message;
}

inline void replaceOnce(std::string& s, const std::string& from, const std::string& to) {
  size_t at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

}  // namespace shadelab::test
