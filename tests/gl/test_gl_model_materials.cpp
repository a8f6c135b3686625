// What a model's file says about its surface beyond color and texture — vertex colors
// (COLOR_0, OBJ's `v x y z r g b`) and emission (emissiveFactor and its strength, Ke) — drawn
// the same by both renderers and by the formula; and a glTF's strips and fans drawn as their
// triangle lists are.
#include <fstream>

#include <fmt/format.h>

#include "base/color.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gltf_builder.h"
#include "import/model.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

class ModelMaterialTest : public test::GlTest {};

constexpr int kSize = 64;

// The model alone, lit by ambient light (1, 1, 1) only: a Phong surface then shows
// ambient * albedo + emission, albedo = its color times its vertex color.
Result<Scene> ambientScene(const std::string& model) {
  Scene scene;
  scene.ambient = glm::vec3(1.0f);
  scene.camera = {
      .eye = {0.0f, 3.0f, 0.0f}, .target = {0.0f, 0.0f, 0.0f}, .up = {0.0f, 0.0f, -1.0f}};
  Material phong{.technique = Technique::Phong};
  int fallback = scene.addMaterial(phong);
  std::vector<std::string> warnings;
  auto node = importModel(scene, model, phong, fallback, warnings);
  if (!node) return node.error();
  scene.root.add(std::move(*node));
  return scene;
}

// The centre pixel in both renderers, and what the formula says it is (sRGB bytes).
void expectCentre(const Scene& scene, glm::vec3 linear, const std::string& what) {
  auto raster = test::renderScene(
      scene, {.shaderDir = test::shaderDir(), .width = kSize, .height = kSize, .msaa = 1});
  ASSERT_TRUE(raster) << raster.error().message;
  auto traced = traceScene(scene, {.width = kSize, .height = kSize, .spp = 1});
  ASSERT_TRUE(traced) << traced.error().message;
  size_t centre = (size_t(kSize / 2) * kSize + kSize / 2);
  for (int c = 0; c < 3; ++c) {
    int want = int(std::lround(linearToSrgb(linear[c]) * 255.0f));
    EXPECT_NEAR(raster->pixels[centre * size_t(raster->channels) + size_t(c)], want, 1)
        << what << ", raster, channel " << c;
    EXPECT_NEAR(traced->image.pixels[centre * 3 + size_t(c)], want, 1)
        << what << ", tracer, channel " << c;
  }
}

// Catches vertex colors or emission dropped, scaled by exposure or lit, in either renderer: the
// centre pixel against the formula.
TEST_F(ModelMaterialTest, GltfVertexColorsAndEmissionInBothRenderers) {
  test::TempDir dir;
  test::GltfParts quad{.mesh = createPlane({.halfSize = 1.0f})};
  quad.colors.assign(quad.mesh.positions.size(), glm::vec4(0.8f, 0.4f, 0.2f, 1.0f));
  quad.extensionsUsed = R"(["KHR_materials_emissive_strength"])";
  quad.materials = R"([{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1],
      "metallicFactor": 0}, "emissiveFactor": [0.05, 0.1, 0.025],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2}}}])";
  auto scene = ambientScene(test::writeGltf(dir.path(), "quad", test::buildGltf(quad)));
  ASSERT_TRUE(scene) << scene.error().message;
  // 0.5 * (0.8, 0.4, 0.2) + 2 * (0.05, 0.1, 0.025)
  expectCentre(*scene, {0.5f, 0.4f, 0.15f}, "glTF");
}

// Catches OBJ vertex colors or Ke dropped or lit, in either renderer.
TEST_F(ModelMaterialTest, ObjVertexColorsAndKeInBothRenderers) {
  test::TempDir dir;
  std::ofstream(dir.path("q.mtl")) << "newmtl lit\nKd 0.5 0.5 0.5\nKe 0.1 0.2 0.05\n";
  std::ofstream(dir.path("q.obj")) << "mtllib q.mtl\nusemtl lit\n"
                                      "v -1 0 -1 0.8 0.4 0.2\nv 1 0 -1 0.8 0.4 0.2\n"
                                      "v 1 0 1 0.8 0.4 0.2\nv -1 0 1 0.8 0.4 0.2\n"
                                      "f 1 4 3\nf 1 3 2\n";
  auto scene = ambientScene(dir.path("q.obj"));
  ASSERT_TRUE(scene) << scene.error().message;
  expectCentre(*scene, {0.5f, 0.4f, 0.15f}, "OBJ");
}

// The same quad as a list, a strip and a fan: the same picture, bit for bit.
// Catches strips and fans triangulated wrongly. Loader only: the same shaders draw all three.
TEST_F(ModelMaterialTest, StripsAndFansDrawLikeTheirLists) {
  test::TempDir dir;
  test::GltfParts quad{.mesh = createPlane({.halfSize = 1.0f})};
  quad.mesh.normals.clear();  // made from the winding: a flipped triangle would show
  quad.nodes = R"([{"mesh": 0, "rotation": [0.7071068, 0, 0, 0.7071068]}])";  // facing the camera
  std::vector<uint32_t> listed = quad.mesh.indices;
  uint32_t a = listed[0], c = listed[1], b = listed[2], d = listed[5];
  auto write = [&](const char* name, std::vector<uint32_t> indices, int mode) {
    test::GltfParts p = quad;
    p.mesh.indices = std::move(indices);
    p.bufferUri = std::string(name) + ".bin";
    test::GltfFile f = test::buildGltf(p);
    if (mode != 4) {
      size_t at = f.json.find("\"indices\":");
      f.json.insert(at, fmt::format("\"mode\": {}, ", mode));
    }
    return test::writeGltf(dir.path(), name, f, std::string(name) + ".bin");
  };
  RendererDesc desc{.shaderDir = test::shaderDir(), .width = 160, .height = 90};
  auto render = [&](const std::string& path) {
    return test::renderBuiltin("phong", {"mesh=" + path, "count=1"}, 0.5f, desc);
  };
  auto list = render(write("list", listed, 4));
  auto strip = render(write("strip", {a, c, b, d}, 5));
  auto fan = render(write("fan", {b, a, c, d}, 6));
  auto wrongStrip = render(write("wrong", {a, c, d, b}, 5));  // half of it on the other diagonal
  for (const auto* r : {&list, &strip, &fan, &wrongStrip}) ASSERT_TRUE(*r) << r->error().message;
  EXPECT_EQ(*strip, *list);
  EXPECT_EQ(*fan, *list);
  EXPECT_NE(*wrongStrip, *list) << "the comparison can fail";
}

}  // namespace
}  // namespace shadelab
