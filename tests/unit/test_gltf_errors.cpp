// glTF import: each bad file — accessors, numbers, hierarchy, references, JSON, containers,
// sizes — is one clear line naming the file.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "gltf_builder.h"
#include "import/gltf.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "unit/gltf_cases.h"

namespace shadelab {
namespace {

using test::buildGltf;
using test::GltfParts;
using test::replaceOnce;

// A textured quad and its images in a folder; expectError loads an edited copy.
class GltfBadFile : public testing::Test {
 protected:
  void SetUp() override { test::writeImages(dir); }
  void expectError(const GltfParts& parts, const std::function<void(std::string&)>& edit,
                   const std::string& expected) {
    std::string error = test::errorOf(dir, parts, edit);
    EXPECT_NE(error.find(expected), std::string::npos) << error;
  }
  test::TempDir dir;
  GltfParts quad = test::texturedQuad();
};

TEST_F(GltfBadFile, AnIndexOrAccessorPastItsDataIsOneClearLine) {
  // An index past the vertices (the quad's first index, 0, becomes 9).
  {
    GltfParts p = quad;
    p.mesh.indices[2] = 9;
    expectError(p, {}, "index 2 is 9, past the 4 vertices");
  }
  // An accessor that reads past its buffer view, a view past its buffer.
  expectError(
      quad, [](std::string& j) { replaceOnce(j, "\"count\": 4", "\"count\": 400"); },
      "400 elements at byte 0 need");
  expectError(
      quad,
      [](std::string& j) {
        replaceOnce(j, "\"byteOffset\": 0, \"byteLength\": 48",
                    "\"byteOffset\": 0, \"byteLength\": 4800");
      },
      "runs past buffer 0");
  expectError(
      quad, [](std::string& j) { replaceOnce(j, "\"POSITION\": 0", "\"POSITION\": 17"); },
      "accessor 17 does not exist");
  // The .bin is missing.
  {
    GltfParts p = quad;
    p.bufferUri = "missing.bin";
    expectError(p, {}, "missing.bin");
  }
}

TEST_F(GltfBadFile, NonFiniteNumbersAreOneClearLine) {
  // Non-finite numbers, in the JSON and in the buffer.
  expectError(
      quad, [](std::string& j) { replaceOnce(j, "[0.5, 0.25, 1, 1]", "[1e300, 0, 0, 1]"); },
      "baseColorFactor must be 4 finite numbers");
  expectError(
      quad, [](std::string& j) { replaceOnce(j, "[0.5, 0.25, 1, 1]", "[1e999, 0, 0, 1]"); },
      "number overflow");
  {
    GltfParts p = quad;
    p.mesh.positions[1].y = std::numeric_limits<float>::quiet_NaN();
    expectError(p, {}, "element 1 is not a finite number");
  }
  {
    GltfParts p = quad;
    p.nodes = R"([{"mesh": 0, "translation": [1e200, 0, 0]}])";
    expectError(p, {}, "translation must be 3 finite numbers");
  }
}

TEST_F(GltfBadFile, BadHierarchiesAndScenesAreOneClearLine) {
  // Nodes that recurse, or share a child.
  {
    GltfParts p = quad;
    p.nodes = R"([{"children": [1]}, {"children": [0], "mesh": 0}])";
    expectError(p, {}, "node 0 is its own ancestor");
    p.nodes = R"([{"children": [2]}, {"children": [2]}, {"mesh": 0}])";
    p.scenes = R"([{"nodes": [0, 1]}])";
    expectError(p, {}, "node 2 has two parents");
    p.nodes = R"([{"children": [5]}])";
    p.scenes = R"([{"nodes": [0]}])";
    expectError(p, {}, "node 5 does not exist");
  }
  // No scene, a bad default scene, nothing to draw.
  {
    GltfParts p = quad;
    p.scenes = "[]";
    expectError(p, {}, "no scene");
    p.scenes = R"([{"nodes": []}])";
    expectError(p, {}, "no triangles");
  }
  expectError(
      quad, [](std::string& j) { replaceOnce(j, "\"scene\": 0", "\"scene\": 3"); },
      "scene 3 is the default");
}

TEST_F(GltfBadFile, MissingTexturesAndExtensionsAreOneClearLine) {
  // Textures and images that are not there.
  expectError(
      quad, [](std::string& j) { replaceOnce(j, "{\"source\": 1}", "{\"source\": 8}"); },
      "texture 1 uses image 8");
  expectError(
      quad,
      [](std::string& j) {
        replaceOnce(j, "\"extensionsRequired\": []",
                    "\"extensionsRequired\": [\"KHR_texture_transform\", "
                    "\"KHR_draco_mesh_compression\"]");
      },
      "requires KHR_draco_mesh_compression, which shadelab does not decode");
  expectError(
      quad, [](std::string& j) { replaceOnce(j, "\"material\": 0", "\"material\": 4"); },
      "material 4 does not exist");
}

TEST_F(GltfBadFile, BrokenJsonIsOneClearLine) {
  // Broken JSON, and JSON nested too deep for any parser's stack.
  expectError(
      quad, [](std::string& j) { j.resize(j.size() / 2); }, "bad.gltf");
  expectError(
      quad,
      [](std::string& j) {
        replaceOnce(
            j, "\"scene\": 0",
            "\"x\": " + std::string(100000, '[') + std::string(100000, ']') + ", \"scene\": 0");
      },
      "JSON nests deeper than 64 levels");
  // Wrong types for an attribute.
  expectError(
      quad, [](std::string& j) { replaceOnce(j, "\"type\": \"VEC3\"", "\"type\": \"VEC2\""); },
      "(mesh 0 primitive 0 POSITION): type");
}

TEST(Gltf, BadGlbContainers) {
  GltfParts parts{.mesh = createPlane({}), .bufferUri = ""};
  test::GltfFile f = buildGltf(parts);
  std::vector<uint8_t> glb = test::glbBytes(f.json, f.bin);
  auto error = [](std::vector<uint8_t> bytes) {
    auto model = parseGltf(bytes, "x.glb", ".");
    return model ? std::string("(loaded)") : model.error().message;
  };
  ASSERT_EQ(error(glb), "(loaded)");
  std::vector<uint8_t> truncated(glb.begin(), glb.begin() + 40);
  EXPECT_NE(error(truncated).find("header says"), std::string::npos) << error(truncated);
  std::vector<uint8_t> longJson = glb;
  longJson[12] = 0xff, longJson[13] = 0xff;
  EXPECT_NE(error(longJson).find("JSON chunk"), std::string::npos) << error(longJson);
  std::vector<uint8_t> shortBin(glb.begin(), glb.end() - 8);
  shortBin[8] = uint8_t(shortBin.size()), shortBin[9] = uint8_t(shortBin.size() >> 8);
  EXPECT_NE(error(shortBin).find("BIN chunk"), std::string::npos) << error(shortBin);
  EXPECT_NE(error(std::vector<uint8_t>(glb.begin(), glb.begin() + 10)).find("shorter"),
            std::string::npos);
}

// An embedded image whose buffer view lies outside its buffer: tinygltf 2.7 would read past
// the buffer; our image callback checks first.
TEST(Gltf, ImageViewPastItsBufferIsRefused) {
  GltfParts parts{.mesh = createPlane({}), .bufferUri = ""};
  parts.materials = R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])";
  parts.textures = R"([{"source": 0}])";
  parts.images = R"([{"bufferView": 0, "mimeType": "image/png"}])";
  test::GltfFile f = buildGltf(parts);
  replaceOnce(f.json, "\"byteOffset\": 0, \"byteLength\": 48",
              "\"byteOffset\": 0, \"byteLength\": 100000");
  auto model = parseGltf(test::glbBytes(f.json, f.bin), "x.glb", ".");
  ASSERT_FALSE(model);
  EXPECT_NE(model.error().message.find("runs past its buffer"), std::string::npos)
      << model.error().message;
}

TEST(Gltf, CapsAreCheckedBeforeAllocating) {
  test::TempDir dir;
  GltfParts parts{.mesh = createSphere({.slices = 8, .stacks = 4})};
  std::string path = test::writeGltf(dir.path(), "ball", buildGltf(parts));
  auto model = loadGltf(path, {.maxVertices = 10});
  ASSERT_FALSE(model);
  EXPECT_NE(model.error().message.find("more than the 10 allowed"), std::string::npos)
      << model.error().message;
  auto small = loadGltf(path, {.maxFileBytes = 100});
  ASSERT_FALSE(small);
  EXPECT_NE(small.error().message.find("more than the 100 allowed"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
