// A glTF model draws like its OBJ twin: the same textured, normal-mapped sphere written both
// ways, in the `normalmap` scene.
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "base/image_io.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gltf_builder.h"
#include "import/gltf.h"
#include "scene/procedural.h"
#include "scene/shapes.h"
#include "scene/surface_maps.h"
#include "test_support.h"

namespace shadelab {
namespace {

class GltfRenderTest : public test::GlTest {};

struct Difference {
  double mean = 0;   // per value
  double over8 = 0;  // fraction of values more than 8 apart
};
Difference difference(const Image8& a, const Image8& b) {
  Difference d;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    int delta = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    d.mean += delta;
    d.over8 += delta > 8;
  }
  d.mean /= double(a.pixels.size());
  d.over8 /= double(a.pixels.size());
  return d;
}

// The twin OBJ: the same vertices (v flipped: OBJ's v runs up the image), a .mtl whose Ks and
// Ns are what the metallic-roughness rule makes of the glTF material.
void writeObjTwin(const std::string& dir, const Mesh& m, glm::vec3 kd, const PhongTerms& phong) {
  std::ofstream obj(dir + "/twin.obj");
  obj << "mtllib twin.mtl\nusemtl paint\n";
  for (glm::vec3 p : m.positions) obj << fmt::format("v {} {} {}\n", p.x, p.y, p.z);
  for (glm::vec2 t : m.uvs) obj << fmt::format("vt {} {}\n", t.x, 1.0f - t.y);
  for (glm::vec3 n : m.normals) obj << fmt::format("vn {} {} {}\n", n.x, n.y, n.z);
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    obj << "f";
    for (int k = 0; k < 3; ++k) obj << fmt::format(" {0}/{0}/{0}", m.indices[i + size_t(k)] + 1);
    obj << "\n";
  }
  std::ofstream mtl(dir + "/twin.mtl");
  mtl << fmt::format(
      "newmtl paint\nKd {} {} {}\nKs {} {} {}\nNs {}\nmap_Kd color.png\nnorm "
      "normals.png\n",
      kd.x, kd.y, kd.z, phong.specular.x, phong.specular.y, phong.specular.z, phong.shininess);
}

// Catches the glTF importer's tangents, UVs or normal map differing from the OBJ path's. Both draw
// with the same shaders.
TEST_F(GltfRenderTest, NormalMappedModelDrawsLikeItsObjTwin) {
  test::TempDir dir;
  Mesh sphere = createSphere({.slices = 48, .stacks = 24});
  ASSERT_TRUE(savePng(createCheckerTexture({}), dir.path("color.png")));
  ASSERT_TRUE(
      savePng(heightToNormalMap(createNoiseHeight({.size = 128, .cells = 6, .seed = 11}), 16.0f, 3),
              dir.path("normals.png")));
  glm::vec3 base(0.8f, 0.7f, 0.6f);
  const float roughness = 0.45f;
  // The normalmap scene's teapot material uses the Phong model (not Blinn-Phong).
  writeObjTwin(dir.path(), sphere, base, phongFromMetallicRoughness(base, 0.0f, roughness, false));

  test::GltfParts parts{.mesh = sphere};
  parts.materials = fmt::format(
      R"([{{"pbrMetallicRoughness": {{"baseColorFactor": [{}, {}, {}, 1], "baseColorTexture":
      {{"index": 0}}, "metallicFactor": 0, "roughnessFactor": {}}}, "normalTexture": {{"index": 1}}}}])",
      base.x, base.y, base.z, roughness);
  parts.textures = R"([{"source": 0}, {"source": 1}])";
  parts.images = R"([{"uri": "color.png"}, {"uri": "normals.png"}])";
  std::string gltf = test::writeGltf(dir.path(), "twin", test::buildGltf(parts));
  test::GltfFile flatFile = test::buildGltf(parts);
  size_t at = flatFile.json.find(R"(, "normalTexture": {"index": 1})");
  ASSERT_NE(at, std::string::npos);
  flatFile.json.erase(at, std::string(R"(, "normalTexture": {"index": 1})").size());
  std::string flat = test::writeGltf(dir.path(), "flat", flatFile);

  RendererDesc desc{.shaderDir = test::shaderDir(), .width = 320, .height = 180};
  auto render = [&](const std::string& mesh) {
    return test::renderBuiltin("normalmap", {"mesh=" + mesh}, 1.0f, desc);
  };
  auto fromObj = render(dir.path("twin.obj"));
  auto fromGltf = render(gltf);
  ASSERT_TRUE(fromObj) << fromObj.error().message;
  ASSERT_TRUE(fromGltf) << fromGltf.error().message;
  Difference twins = difference(*fromObj, *fromGltf);
  EXPECT_LE(twins.mean, 0.3) << "mean difference per value";
  EXPECT_LE(twins.over8, 0.002) << "values more than 8 apart";

  // The test can fail: without its normal map the glTF sphere shows the scene's own map.
  auto withoutMap = render(flat);
  ASSERT_TRUE(withoutMap) << withoutMap.error().message;
  Difference apart = difference(*fromObj, *withoutMap);
  EXPECT_GT(apart.mean, 0.4);
  EXPECT_GT(apart.mean, 8 * twins.mean);
  std::printf("glTF vs OBJ twin: mean %.4f, %.5f over 8; without the map: mean %.3f\n", twins.mean,
              twins.over8, apart.mean);
}

// Every scene takes a glTF model in place of the teapot.
// Catches a scene that cannot take a glTF model in place of the teapot.
TEST_F(GltfRenderTest, EveryScenesTakesAGltfModel) {
  test::TempDir dir;
  test::GltfParts parts{.mesh = createTorus({})};
  parts.nodes =
      R"([{"children": [1], "scale": [1, 2, 1]}, {"mesh": 0, "rotation": [0.7071068, 0, 0, 0.7071068]}])";
  std::string path = test::writeGltf(dir.path(), "ring", test::buildGltf(parts));
  for (const char* scene :
       {"diffuse", "scenegraph", "phong", "envmap", "mirror", "normalmap", "fur"}) {
    std::vector<std::string> sets = {"mesh=" + path};
    if (std::string(scene) == "fur") sets.push_back("fur.shells=4");
    auto built = test::builtinScene(scene, sets, 0.5f);
    ASSERT_TRUE(built) << scene << ": " << built.error().message;
    EXPECT_NE(findNode(built->root, "ring"), nullptr) << scene;
    auto image =
        test::renderScene(*built, {.shaderDir = test::shaderDir(), .width = 64, .height = 36});
    ASSERT_TRUE(image) << scene << ": " << image.error().message;
  }
}

}  // namespace
}  // namespace shadelab
