// glTF import: good files keep hierarchy, meshes and materials; each bad file is one clear line.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "base/file.h"
#include "base/image_io.h"
#include "gltf_builder.h"
#include "import/gltf.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "unit/gltf_cases.h"
#include "unit/mesh_checks.h"

namespace shadelab {
namespace {

using test::buildGltf;
using test::GltfParts;

using test::errorOf;
using test::replaceOnce;
using test::texturedQuad;
using test::writeImages;

TEST(Gltf, LoadsMeshMaterialAndTextures) {
  test::TempDir dir;
  writeImages(dir);
  GltfParts parts = texturedQuad();
  auto model = loadGltf(test::writeGltf(dir.path(), "quad", buildGltf(parts)));
  ASSERT_TRUE(model) << model.error().message;
  ASSERT_EQ(model->meshes.size(), 1u);
  const Mesh& mesh = model->meshes[0];
  test::expectWellFormed(mesh, "quad");
  EXPECT_EQ(mesh.positions, parts.mesh.positions);
  EXPECT_EQ(mesh.uvs, parts.mesh.uvs);  // glTF's v runs down the image, as ours
  EXPECT_EQ(mesh.indices, parts.mesh.indices);
  EXPECT_EQ(mesh.tangents.size(), mesh.positions.size()) << "tangents are generated";
  ASSERT_EQ(model->materials.size(), 1u);
  const GltfMaterial& m = model->materials[0];
  EXPECT_EQ(m.name, "paint");
  EXPECT_EQ(m.baseColor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_EQ(m.metallic, 0.0f);
  EXPECT_EQ(m.roughness, 0.5f);
  EXPECT_FLOAT_EQ(m.normalScale, 0.7f);
  ASSERT_EQ(m.baseColorImage, 0);
  ASSERT_EQ(m.normalImage, 1);
  EXPECT_EQ(model->images[0].width, 4);
  EXPECT_EQ(model->images[0].pixels[0], 10);
  EXPECT_EQ(model->images[1].pixels[0], 128);
  ASSERT_EQ(model->root.children.size(), 1u);
  ASSERT_EQ(model->root.children[0].children.size(), 1u);
  EXPECT_EQ(model->root.children[0].children[0].mesh, 0);
  EXPECT_EQ(model->root.children[0].children[0].material, 0);
}

TEST(Gltf, GlbAndEmbeddedDataMatchTheGltf) {
  test::TempDir dir;
  GltfParts parts{.mesh = createSphere({.slices = 8, .stacks = 4})};
  auto gltf = loadGltf(test::writeGltf(dir.path(), "ball", buildGltf(parts)));
  ASSERT_TRUE(gltf) << gltf.error().message;

  parts.bufferUri = "";
  test::GltfFile f = buildGltf(parts);
  std::vector<uint8_t> glb = test::glbBytes(f.json, f.bin);
  auto binary = parseGltf(glb, "ball.glb", dir.path());
  ASSERT_TRUE(binary) << binary.error().message;
  EXPECT_EQ(binary->meshes, gltf->meshes);

  // The same buffer as a base64 data: URI.
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (size_t i = 0; i < f.bin.size(); i += 3) {
    uint32_t v = uint32_t(f.bin[i]) << 16 | (i + 1 < f.bin.size() ? f.bin[i + 1] << 8 : 0) |
                 (i + 2 < f.bin.size() ? f.bin[i + 2] : 0);
    for (int k = 0; k < 4; ++k)
      b64 += i * 4 / 3 + size_t(k) <= (f.bin.size() * 4 + 2) / 3
                 ? kAlphabet[(v >> (18 - 6 * k)) & 63]
                 : '=';
  }
  parts.bufferUri = "data:application/octet-stream;base64," + b64;
  test::GltfFile embedded = buildGltf(parts);
  auto fromUri = parseGltf(
      std::span(reinterpret_cast<const uint8_t*>(embedded.json.data()), embedded.json.size()),
      "ball.gltf", dir.path());
  ASSERT_TRUE(fromUri) << fromUri.error().message;
  EXPECT_EQ(fromUri->meshes, gltf->meshes);
}

// The node hierarchy round trip: world transforms as the file's TRS and matrices compose them.
TEST(Gltf, HierarchyTransformsMatch) {
  test::TempDir dir;
  GltfParts parts{.mesh = createCube({})};
  parts.nodes = R"([
    {"name": "base", "translation": [1, 2, 3], "children": [1]},
    {"name": "arm", "rotation": [0, 0.38268343, 0, 0.92387953], "scale": [2, 2, 2],
     "children": [2], "mesh": 0},
    {"name": "hand", "matrix": [1,0,0,0, 0,0,1,0, 0,-1,0,0, 0,5,0,1], "mesh": 0},
    {"name": "other", "translation": [-4, 0, 0]}])";
  parts.scenes = R"([{"nodes": [0, 3]}])";
  auto model = loadGltf(test::writeGltf(dir.path(), "robot", buildGltf(parts)));
  ASSERT_TRUE(model) << model.error().message;

  glm::mat4 base = glm::translate(glm::mat4(1.0f), {1, 2, 3});
  glm::mat4 arm = base * glm::toMat4(glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0))) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  glm::mat4 hand = arm * glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, 1, 0),
                                   glm::vec4(0, -1, 0, 0), glm::vec4(0, 5, 0, 1));
  for (auto [name, expected] :
       {std::pair{"base", base}, std::pair{"arm", arm}, std::pair{"hand", hand},
        std::pair{"other", glm::translate(glm::mat4(1.0f), {-4, 0, 0})}}) {
    glm::mat4 world;
    ASSERT_TRUE(worldTransform(model->root, name, world)) << name;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(world[c][r], expected[c][r], 1e-5f) << name;
  }
  // The primitives hang under the nodes that own the mesh, at the node's transform.
  glm::mat4 world;
  ASSERT_TRUE(worldTransform(model->root, "hand/0", world));
  EXPECT_NEAR(world[3][1], hand[3][1], 1e-5f);
  EXPECT_EQ(model->meshes.size(), 2u);  // one per use: arm and hand
}

TEST(Gltf, MissingNormalsAndUvsAreMade) {
  test::TempDir dir;
  GltfParts parts{.mesh = createSphere({.slices = 8, .stacks = 4})};
  parts.mesh.normals.clear();
  parts.mesh.uvs.clear();
  auto model = loadGltf(test::writeGltf(dir.path(), "bare", buildGltf(parts)));
  ASSERT_TRUE(model) << model.error().message;
  test::expectWellFormed(model->meshes[0], "bare");
}

TEST(Gltf, MetallicRoughnessRule) {
  PhongTerms dielectric = phongFromMetallicRoughness({0.8f, 0.2f, 0.1f}, 0.0f, 0.5f, true);
  EXPECT_EQ(dielectric.color, glm::vec3(0.8f, 0.2f, 0.1f));
  EXPECT_NEAR(dielectric.specular.x, 0.04f, 1e-6f);
  EXPECT_NEAR(dielectric.shininess, 2.0f / 0.0625f - 2.0f, 1e-3f);  // alpha = 0.25
  PhongTerms phong = phongFromMetallicRoughness({0.8f, 0.2f, 0.1f}, 0.0f, 0.5f, false);
  EXPECT_NEAR(phong.shininess, dielectric.shininess / 4.0f, 1e-3f);
  PhongTerms metal = phongFromMetallicRoughness({0.9f, 0.6f, 0.2f}, 1.0f, 0.2f, true);
  EXPECT_EQ(metal.color, glm::vec3(0.0f));
  EXPECT_NEAR(metal.specular.y, 0.6f, 1e-6f);
  EXPECT_GT(metal.shininess, dielectric.shininess);
  EXPECT_EQ(phongFromMetallicRoughness(glm::vec3(1.0f), 0.0f, 0.0f, true).shininess, 2048.0f);
  EXPECT_EQ(phongFromMetallicRoughness(glm::vec3(1.0f), 0.0f, 1.0f, true).shininess, 1.0f);
}

// What people's files have: a texture that is missing, one that does not decode, a uri written
// with '\\' or on another machine. The model loads, with one warning per image; the material
// keeps its factors.
TEST(GltfTolerant, MissingAndForeignImagesAreWarnings) {
  test::TempDir dir;
  writeImages(dir);
  GltfParts quad = texturedQuad();
  auto load = [&](const std::function<void(std::string&)>& edit) {
    test::GltfFile f = buildGltf(quad);
    edit(f.json);
    return loadGltf(test::writeGltf(dir.path(), "quad", f));
  };
  auto gone = load([](std::string& j) { replaceOnce(j, "normals.png", "gone.png"); });
  ASSERT_TRUE(gone) << gone.error().message;
  ASSERT_EQ(gone->warnings.size(), 1u) << gone->warnings.back();
  EXPECT_NE(gone->warnings[0].find("image 1 ('gone.png') has no data"), std::string::npos)
      << gone->warnings[0];
  EXPECT_EQ(gone->materials[0].normalImage, -1);
  EXPECT_EQ(gone->materials[0].baseColorImage, 0);
  EXPECT_FLOAT_EQ(gone->materials[0].normalScale, 0.7f);

  ASSERT_TRUE(writeFileAtomic(dir.path("junk.png"), std::string("not an image")));
  auto junk = load([](std::string& j) { replaceOnce(j, "color.png", "junk.png"); });
  ASSERT_TRUE(junk) << junk.error().message;
  ASSERT_EQ(junk->warnings.size(), 1u);
  EXPECT_NE(junk->warnings[0].find("junk.png"), std::string::npos) << junk->warnings[0];
  EXPECT_EQ(junk->materials[0].baseColorImage, -1);
  EXPECT_EQ(junk->materials[0].baseColor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));

  for (const char* uri : {"C:\\\\art\\\\color.png", "/home/else/where/color.png"}) {
    auto foreign =
        load([&](std::string& j) { replaceOnce(j, "\"color.png\"", fmt::format("\"{}\"", uri)); });
    ASSERT_TRUE(foreign) << foreign.error().message;
    EXPECT_TRUE(foreign->warnings.empty()) << uri << ": " << foreign->warnings.front();
    ASSERT_EQ(foreign->materials[0].baseColorImage, 0) << uri;
    EXPECT_EQ(foreign->images[0].pixels[0], 10) << uri;
  }
}

// Strips and fans come out as the triangle list the spec defines (3.7.2.1), wound as their
// triangle-list twin; points and lines are still skipped with a warning.
TEST(GltfTolerant, StripsAndFansBecomeTheirTriangleLists) {
  test::TempDir dir;
  GltfParts quad{.mesh = createPlane({.halfSize = 1.0f})};  // 4 vertices, 2 triangles
  quad.mesh.normals.clear();                                // made from the winding on load
  auto list = loadGltf(test::writeGltf(dir.path(), "list", buildGltf(quad)));
  ASSERT_TRUE(list) << list.error().message;
  const std::vector<uint32_t> listed = list->meshes[0].indices;
  ASSERT_EQ(listed.size(), 6u);
  // The same two triangles as a strip (a, c, b, d: triangles a-c-b and, swapped, b-c-d) and as a
  // fan around a (a, c, d, b).
  uint32_t a = listed[0], c = listed[1], b = listed[2], d = listed[5];
  ASSERT_EQ(std::vector<uint32_t>({b, c, d}),
            std::vector<uint32_t>(listed.begin() + 3, listed.end()));
  auto withMode = [&](const char* name, std::vector<uint32_t> indices, int mode) {
    GltfParts p = quad;
    p.mesh.indices = std::move(indices);
    test::GltfFile f = buildGltf(p);
    replaceOnce(f.json, "\"indices\":", fmt::format("\"mode\": {}, \"indices\":", mode));
    return loadGltf(test::writeGltf(dir.path(), name, f));
  };
  auto strip = withMode("strip", {a, c, b, d}, 5);
  ASSERT_TRUE(strip) << strip.error().message;
  EXPECT_EQ(strip->meshes[0].indices, std::vector<uint32_t>({a, c, b, c, d, b}));
  auto fan = withMode("fan", {b, a, c, d}, 6);
  ASSERT_TRUE(fan) << fan.error().message;
  EXPECT_EQ(fan->meshes[0].indices, std::vector<uint32_t>({a, c, b, c, d, b}));
  // Every triangle faces the way its list twin's does: the same normals, made from the winding.
  EXPECT_EQ(strip->meshes[0].normals, list->meshes[0].normals);
  EXPECT_EQ(fan->meshes[0].normals, list->meshes[0].normals);
  auto lines = withMode("lines", {a, b, c, d}, 1);
  EXPECT_FALSE(lines) << "a file of lines alone has no triangles";
}

TEST(Gltf, EmissionWithItsStrength) {
  test::TempDir dir;
  writeImages(dir);
  GltfParts p = texturedQuad();
  p.extensionsUsed = R"(["KHR_materials_emissive_strength"])";
  p.extensionsRequired = p.extensionsUsed;  // decoded here: required is fine
  p.materials = R"([{"emissiveFactor": [1, 0.5, 0.25], "emissiveTexture": {"index": 0},
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}},
      {"emissiveFactor": [0.5, 2, 0]}])";
  auto model = loadGltf(test::writeGltf(dir.path(), "glow", buildGltf(p)));
  ASSERT_TRUE(model) << model.error().message;
  ASSERT_EQ(model->materials.size(), 2u);
  EXPECT_EQ(model->materials[0].emissive, glm::vec3(4.0f, 2.0f, 1.0f));
  EXPECT_EQ(model->materials[0].emissiveImage, 0);
  EXPECT_EQ(model->materials[1].emissive, glm::vec3(0.5f, 1.0f, 0.0f)) << "factors are 0..1";
  EXPECT_EQ(model->materials[1].emissiveImage, -1);
  for (const char* bad : {"-1", "\"bright\"", "1e300"}) {
    GltfParts q = p;
    q.materials = fmt::format(R"([{{"emissiveFactor": [1, 1, 1], "extensions":
        {{"KHR_materials_emissive_strength": {{"emissiveStrength": {}}}}}}}])",
                              bad);
    std::string error = errorOf(dir, q);
    EXPECT_NE(error.find("material 0: KHR_materials_emissive_strength: emissiveStrength must be"),
              std::string::npos)
        << bad << ": " << error;
  }
}

// KHR_texture_transform's README example: offset (0, 1), a quarter turn, scale 0.5 maps the
// unit square onto the lower left quarter of the image (v runs down it).
TEST(Gltf, TextureTransformIsBakedIntoTheUvs) {
  glm::mat3 m = textureTransform({0.0f, 1.0f}, 1.57079632679f, {0.5f, 0.5f});
  auto at = [&](float u, float v) { return glm::vec2(m * glm::vec3(u, v, 1.0f)); };
  auto near = [](glm::vec2 a, glm::vec2 b) { return glm::length(a - b) < 1e-6f; };
  EXPECT_TRUE(near(at(0, 0), {0.0f, 1.0f}));
  EXPECT_TRUE(near(at(1, 0), {0.0f, 0.5f}));
  EXPECT_TRUE(near(at(1, 1), {0.5f, 0.5f}));
  EXPECT_TRUE(near(at(0, 1), {0.5f, 1.0f}));
  EXPECT_EQ(textureTransform({0, 0}, 0, {1, 1}), glm::mat3(1.0f));

  test::TempDir dir;
  writeImages(dir);
  GltfParts p = texturedQuad();
  p.extensionsUsed = R"(["KHR_texture_transform"])";
  const std::string transform =
      R"("extensions": {"KHR_texture_transform": {"offset": [0, 1], "rotation": 1.57079632679,
      "scale": [0.5, 0.5]}})";
  p.materials =
      fmt::format(R"([{{"pbrMetallicRoughness": {{"baseColorTexture": {{"index": 0, {}}}}},
      "normalTexture": {{"index": 1, {}}}}}])",
                  transform, transform);
  p.mesh.tangents.clear();
  auto model = loadGltf(test::writeGltf(dir.path(), "atlas", buildGltf(p)));
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(model->warnings.empty()) << model->warnings.front();
  const Mesh& mesh = model->meshes[0];
  ASSERT_EQ(mesh.uvs.size(), p.mesh.uvs.size());
  for (size_t i = 0; i < mesh.uvs.size(); ++i)
    EXPECT_TRUE(near(mesh.uvs[i], at(p.mesh.uvs[i].x, p.mesh.uvs[i].y))) << i;
  // The tangents follow the transformed UVs: dp/du of the turned map is the quad's old -v.
  test::expectWellFormed(mesh, "atlas");

  // A normal map read through other UVs than the base color's: drawn with the base color's.
  p.materials =
      fmt::format(R"([{{"pbrMetallicRoughness": {{"baseColorTexture": {{"index": 0, {}}}}},
      "normalTexture": {{"index": 1}}}}])",
                  transform);
  auto mixed = loadGltf(test::writeGltf(dir.path(), "mixed", buildGltf(p)));
  ASSERT_TRUE(mixed) << mixed.error().message;
  ASSERT_EQ(mixed->warnings.size(), 1u);
  EXPECT_NE(mixed->warnings[0].find("material 0 normalTexture reads other UVs"), std::string::npos)
      << mixed->warnings[0];
  EXPECT_EQ(mixed->meshes[0].uvs, mesh.uvs);
}

TEST(Gltf, ASecondUvSetWhereATextureNamesIt) {
  test::TempDir dir;
  writeImages(dir);
  GltfParts p = texturedQuad();
  for (const glm::vec2& uv : p.mesh.uvs) p.uvs1.push_back(uv * 3.0f + glm::vec2(0.25f));
  p.materials = R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1}}}])";
  auto model = loadGltf(test::writeGltf(dir.path(), "two", buildGltf(p)));
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_EQ(model->meshes[0].uvs, p.uvs1);
  // KHR_texture_transform's texCoord overrides the textureInfo's.
  p.extensionsUsed = R"(["KHR_texture_transform"])";
  p.materials = R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1,
      "extensions": {"KHR_texture_transform": {"texCoord": 0}}}}}])";
  auto overridden = loadGltf(test::writeGltf(dir.path(), "override", buildGltf(p)));
  ASSERT_TRUE(overridden) << overridden.error().message;
  EXPECT_EQ(overridden->meshes[0].uvs, p.mesh.uvs);
  // A set the primitive lacks is an error naming it.
  p.uvs1.clear();
  p.materials = R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1}}}])";
  std::string error = errorOf(dir, p);
  EXPECT_NE(error.find("mesh 0 primitive 0: material 0's textures read TEXCOORD_1, which the "
                       "primitive does not have"),
            std::string::npos)
      << error;
}

TEST(Gltf, VertexColorsAreKept) {
  test::TempDir dir;
  GltfParts p{.mesh = createPlane({.halfSize = 1.0f})};
  p.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}, {2, -1, 0.5f, 1}};
  auto model = loadGltf(test::writeGltf(dir.path(), "colors", buildGltf(p)));
  ASSERT_TRUE(model) << model.error().message;
  const std::vector<glm::vec4> want = {
      {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}, {1, 0, 0.5f, 1}};
  EXPECT_EQ(model->meshes[0].colors, want) << "linear, clamped to 0..1";
  p.colors.pop_back();
  std::string error = errorOf(dir, p);
  EXPECT_NE(error.find("COLOR_0 has 3 elements, POSITION 4"), std::string::npos) << error;
}

// KHR_mesh_quantization: SHORT positions, normalized BYTE normals and UNSIGNED_SHORT UVs read
// as the floats they stand for; without the extension declared they are refused.
TEST(Gltf, QuantizedMeshesReadAsTheirFloats) {
  test::TempDir dir;
  GltfParts p{.mesh = createPlane({.halfSize = 1.0f})};  // whole-number positions, unit normals
  auto plain = loadGltf(test::writeGltf(dir.path(), "plain", buildGltf(p)));
  ASSERT_TRUE(plain) << plain.error().message;
  p.quantized = true;
  p.extensionsUsed = R"(["KHR_mesh_quantization"])";
  p.extensionsRequired = p.extensionsUsed;
  auto quantized = loadGltf(test::writeGltf(dir.path(), "quantized", buildGltf(p)));
  ASSERT_TRUE(quantized) << quantized.error().message;
  EXPECT_EQ(quantized->meshes[0], plain->meshes[0]);
  p.extensionsUsed = p.extensionsRequired = "[]";
  std::string error = errorOf(dir, p);
  EXPECT_NE(error.find("component type SHORT, expected FLOAT"), std::string::npos) << error;
}

// alphaMode: no blending; MASK tests the factor's alpha against alphaCutoff, BLEND at 0.5.
TEST(Gltf, AlphaModesAreAlphaTestedPerMaterial) {
  test::TempDir dir;
  GltfParts p{.mesh = createPlane({.halfSize = 1.0f})};
  auto load = [&](const std::string& material) {
    p.materials = "[" + material + "]";
    return loadGltf(test::writeGltf(dir.path(), "alpha", buildGltf(p)));
  };
  auto kept = load(R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.3]},
      "alphaMode": "MASK", "alphaCutoff": 0.25})");
  ASSERT_TRUE(kept) << kept.error().message;
  ASSERT_EQ(kept->warnings.size(), 1u);
  EXPECT_NE(kept->warnings[0].find("material 0 alphaMode MASK: shadelab alpha-tests the whole "
                                   "material (alpha 0.3 against 0.25, texture alpha not read): "
                                   "drawn opaque"),
            std::string::npos)
      << kept->warnings[0];
  auto blended = load(R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.3]},
      "alphaMode": "BLEND"})");
  ASSERT_FALSE(blended) << "the only primitive is left out: nothing to draw";
  EXPECT_NE(blended.error().message.find("no triangles to draw"), std::string::npos);
  auto bad = load(R"({"alphaMode": "GLASS"})");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("alphaMode \"GLASS\", expected OPAQUE, MASK or BLEND"),
            std::string::npos)
      << bad.error().message;
}

}  // namespace
}  // namespace shadelab
