// OBJ import: good files keep shapes, materials and textures; each bad input is one clear error.
#include <gtest/gtest.h>

#include <filesystem>

#include <fmt/format.h>

#include "base/image_io.h"
#include "import/obj.h"
#include "test_support.h"
#include "unit/mesh_checks.h"

namespace shadelab {
namespace {

using test::dataPath;

TEST(Obj, LoadsShapesMaterialsAndTextures) {
  auto model = loadObj(dataPath("obj/cube.obj"));
  ASSERT_TRUE(model) << model.error().message;
  ASSERT_EQ(model->parts.size(), 2u);
  EXPECT_EQ(model->parts[0].name, "sides");
  EXPECT_EQ(model->parts[1].name, "caps");
  ASSERT_EQ(model->materials.size(), 2u);
  EXPECT_EQ(model->materials[model->parts[0].material].name, "red");
  EXPECT_NEAR(model->materials[model->parts[0].material].diffuse.x, 0.8f, 1e-6f);
  const ObjMaterial& checker = model->materials[model->parts[1].material];
  EXPECT_EQ(checker.name, "checker");
  EXPECT_EQ(checker.texture.width, 2);
  EXPECT_EQ(checker.texture.pixels[0], 255);
  size_t triangles = 0;
  for (const ObjPart& part : model->parts) {
    test::expectWellFormed(part.mesh, part.name.c_str());
    triangles += part.mesh.triangleCount();
  }
  EXPECT_EQ(triangles, 12u);  // six quads, triangulated
  EXPECT_TRUE(model->warnings.empty());
}

TEST(Obj, FlipsVSoThatImagesAreUpright) {
  auto model = loadObj(dataPath("obj/cube.obj"));
  ASSERT_TRUE(model);
  // vt 0 0 is the bottom-left of an image in OBJ; shadelab's v = 0 is the top row.
  bool sawBottom = false;
  for (glm::vec2 uv : model->parts[0].mesh.uvs) sawBottom |= uv == glm::vec2(0.0f, 1.0f);
  EXPECT_TRUE(sawBottom);
}

TEST(Obj, GeneratesMissingNormalsAndDropsDegenerateFaces) {
  auto model = loadObj(dataPath("obj/no-normals.obj"));
  ASSERT_TRUE(model) << model.error().message;
  ASSERT_EQ(model->parts.size(), 1u);
  const Mesh& mesh = model->parts[0].mesh;
  EXPECT_EQ(mesh.triangleCount(), 2u);
  test::expectWellFormed(mesh, "no-normals");
  for (glm::vec3 n : mesh.normals) EXPECT_NEAR(n.y, 1.0f, 1e-6f);
  ASSERT_EQ(model->warnings.size(), 1u);
  EXPECT_NE(model->warnings[0].find("degenerate"), std::string::npos) << model->warnings[0];
}

TEST(Obj, AcceptsRelativeIndices) {
  auto model = loadObj(dataPath("obj/relative-indices.obj"));
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_EQ(model->parts[0].mesh.triangleCount(), 1u);
}

// Each bad file fails with a message naming the file (and line) and what was expected.
void expectError(const std::string& file, const std::string& fragment) {
  auto model = loadObj(dataPath("obj/" + file));
  ASSERT_FALSE(model) << file << " loaded";
  const std::string& message = model.error().message;
  EXPECT_NE(message.find(file), std::string::npos) << message;
  EXPECT_NE(message.find(fragment), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

TEST(ObjBadInput, IndexPastTheEnd) {
  expectError("index-past-end.obj", ":4: vertex index 4 is past the end");
}
TEST(ObjBadInput, NegativeIndexOutOfRange) {
  expectError("index-negative-out-of-range.obj",
              ":4: relative vertex index -4 reaches before the first");
}
TEST(ObjBadInput, IndexOverflowingInt) {
  expectError("index-overflow.obj", ":4: vertex index 4294967297 overflows");
}
TEST(ObjBadInput, IndexZero) {
  expectError("index-zero.obj", "index 0 is invalid");
}
TEST(ObjBadInput, NanCoordinate) {
  expectError("coord-nan.obj", ":2: 'nan' is not a finite");
}
TEST(ObjBadInput, InfCoordinate) {
  expectError("coord-inf.obj", ":2: 'inf' is not a finite");
}
TEST(ObjBadInput, OverflowingCoordinate) {
  expectError("coord-overflow.obj", ":2: '1e999' is not a finite");
}
TEST(ObjBadInput, OnlyPointsAndLines) {
  expectError("only-points-lines.obj", "only points or lines");
}
TEST(ObjBadInput, EmptyFile) {
  expectError("empty.obj", "file is empty");
}
TEST(ObjBadInput, CommentsOnly) {
  expectError("comments-only.obj", "no faces");
}
TEST(ObjBadInput, Utf16File) {
  expectError("utf16.obj", "UTF-16");
}
TEST(ObjBadInput, MissingFile) {
  expectError("no-such-file.obj", "cannot open");
}

bool hasWarning(const ObjModel& m, const std::string& fragment) {
  for (const std::string& w : m.warnings)
    if (w.find(fragment) != std::string::npos && w.find('\n') == std::string::npos) return true;
  return false;
}

// A missing library: one warning naming it and the line, and the faces drawn in the base material.
TEST(ObjTolerant, MissingMtlIsAWarning) {
  auto model = loadObj(test::dataPath("obj/missing-mtl.obj"));
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(
      hasWarning(*model, "missing-mtl.obj:1: material library 'does-not-exist.mtl' not found"));
  EXPECT_EQ(model->warnings.size(), 1u) << model->warnings.back();
  ASSERT_EQ(model->parts.size(), 1u);
  EXPECT_EQ(model->parts[0].material, -1);
}

class ObjFiles : public ::testing::Test {
 protected:
  void write(const std::string& name, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(dir.path(name)).parent_path());
    FILE* f = std::fopen(dir.path(name).c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  Result<ObjModel> load(const std::string& mtl) {
    write("t.obj",
          "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
          "usemtl a\nf 1/1 2/2 3/3\n");
    write("m.mtl", mtl);
    return loadObj(dir.path("t.obj"));
  }
  test::TempDir dir;
};

TEST_F(ObjFiles, MissingTextureIsAWarningAndTheColorStays) {
  auto model = load("newmtl a\nKd 0.5 0.25 0.125\nmap_Kd gone.png\n");
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(hasWarning(*model, "material 'a': map_Kd 'gone.png' not found"));
  ASSERT_EQ(model->materials.size(), 1u);
  EXPECT_TRUE(model->materials[0].texture.empty());
  EXPECT_EQ(model->materials[0].diffuse, glm::vec3(0.5f, 0.25f, 0.125f));
}

TEST_F(ObjFiles, UnreadableTextureIsAWarning) {
  write("bad.png", "not a png at all");
  auto model = load("newmtl a\nmap_Kd bad.png\n");
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(hasWarning(*model, "material 'a': map_Kd:"));
  EXPECT_TRUE(model->materials[0].texture.empty());
}

// Written on Windows or another machine: found next to the model, silently (it is the file).
TEST_F(ObjFiles, BackslashAndForeignAbsolutePathsAreFoundNextToTheModel) {
  write("tex/readme.txt", "");
  ASSERT_TRUE(savePng(Image8::create(2, 2, 3, 90), dir.path("tex/wood.png")));
  ASSERT_TRUE(savePng(Image8::create(2, 2, 3, 160), dir.path("norm.png")));
  auto model = load("newmtl a\nmap_Kd tex\\wood.png\nnorm C:\\Users\\x\\norm.png\n");
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(model->warnings.empty()) << model->warnings.front();
  EXPECT_EQ(model->materials[0].texture, Image8::create(2, 2, 3, 90));
  EXPECT_EQ(model->materials[0].normalMap, Image8::create(2, 2, 3, 160));
  auto absolute = load("newmtl a\nmap_Kd /home/someone/else/wood.png\n");
  EXPECT_TRUE(hasWarning(*absolute, "not found")) << "wood.png is in tex/, not next to the model";
  ASSERT_TRUE(savePng(Image8::create(2, 2, 3, 33), dir.path("wood.png")));
  auto beside = load("newmtl a\nmap_Kd /home/someone/else/wood.png\n");
  ASSERT_TRUE(beside);
  EXPECT_EQ(beside->materials[0].texture, Image8::create(2, 2, 3, 33));
}

TEST_F(ObjFiles, EmissionAndTheNormalMapsMultiplier) {
  ASSERT_TRUE(savePng(Image8::create(2, 2, 3, 70), dir.path("glow.png")));
  ASSERT_TRUE(savePng(Image8::create(2, 2, 3, 128), dir.path("n.png")));
  auto model =
      load("newmtl a\nKd 0.5 0.5 0.5\nKe 0.1 0.2 0.3\nmap_Ke glow.png\nnorm -bm 0.5 n.png\n");
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(model->warnings.empty()) << model->warnings.front();
  const ObjMaterial& m = model->materials[0];
  EXPECT_EQ(m.emissive, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(m.emissiveMap, Image8::create(2, 2, 3, 70));
  EXPECT_EQ(m.normalMap, Image8::create(2, 2, 3, 128));
  EXPECT_EQ(m.normalScale, 0.5f);
}

// Blender writes normal maps as map_Bump: taken when the image is one, else a warning.
TEST_F(ObjFiles, ABumpMapIsTakenWhenItIsANormalMap) {
  Image8 normals = Image8::create(2, 2, 3, 128);
  for (size_t i = 2; i < normals.pixels.size(); i += 3) normals.pixels[i] = 250;
  ASSERT_TRUE(savePng(normals, dir.path("n.png")));
  ASSERT_TRUE(savePng(Image8::create(2, 2, 1, 90), dir.path("h.png")));
  auto model = load("newmtl a\nmap_Bump -bm 2 n.png\n");
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_EQ(model->materials[0].normalMap, normals);
  EXPECT_EQ(model->materials[0].normalScale, 2.0f);
  auto height = load("newmtl a\nbump h.png\n");
  ASSERT_TRUE(height) << height.error().message;
  EXPECT_TRUE(height->materials[0].normalMap.empty());
  EXPECT_TRUE(hasWarning(*height, "bump 'h.png' looks like a height map")) << height->warnings[0];
}

// map_Kd -s and -o act on OBJ's UVs (v up); ours run down the image: v = 1 - v_obj.
TEST_F(ObjFiles, MapScaleAndOffsetAreBakedIntoTheUvs) {
  ASSERT_TRUE(savePng(Image8::create(2, 2, 3, 90), dir.path("tex.png")));
  auto model = load("newmtl a\nmap_Kd -s 2 3 -o 0.25 0.5 tex.png\n");
  ASSERT_TRUE(model) << model.error().message;
  ASSERT_EQ(model->parts.size(), 1u);
  const Mesh& mesh = model->parts[0].mesh;
  // vt (0,0), (1,0), (0,1) -> (u * 2 + 0.25, 1 - (v * 3 + 0.5))
  const std::vector<glm::vec2> want = {{0.25f, 0.5f}, {2.25f, 0.5f}, {0.25f, -2.5f}};
  EXPECT_EQ(mesh.uvs, want);
  auto differing = load("newmtl a\nmap_Kd -s 2 2 tex.png\nmap_Ke tex.png\n");
  ASSERT_TRUE(differing) << differing.error().message;
  EXPECT_TRUE(hasWarning(*differing, "map_Ke's -s/-o differ from map_Kd's"));
}

TEST_F(ObjFiles, UsemtlBeforeMtllibStillFindsItsMaterial) {
  write("m.mtl", "newmtl a\nKd 0.1 0.2 0.3\n");
  write("late.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\ng lid\nusemtl a\nmtllib m.mtl\nf 1 2 3\n");
  auto model = loadObj(dir.path("late.obj"));
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(model->warnings.empty()) << model->warnings.front();
  ASSERT_EQ(model->materials.size(), 1u);
  ASSERT_EQ(model->parts.size(), 1u);
  EXPECT_EQ(model->parts[0].material, 0);
  EXPECT_EQ(model->parts[0].name, "lid") << "a material after its group";
}

TEST_F(ObjFiles, VertexColorsOnEveryVertexOrNone) {
  write("c.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
  auto model = loadObj(dir.path("c.obj"));
  ASSERT_TRUE(model) << model.error().message;
  const std::vector<glm::vec4> want = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  EXPECT_EQ(model->parts[0].mesh.colors, want);
  write("some.obj", "v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  auto some = loadObj(dir.path("some.obj"));
  ASSERT_TRUE(some) << some.error().message;
  EXPECT_TRUE(some->parts[0].mesh.colors.empty());
  EXPECT_TRUE(hasWarning(*some, "1 of the 3 vertices have colors"));
}

// Decimal forms as tinyobjloader reads them; what it would misread is refused.
TEST_F(ObjFiles, NumberForms) {
  write("n.obj", "v 1e+2 .5 5.\nv -.25 +2 1E-1\nv 0 1 0\nf 1 2 3\n");
  auto model = loadObj(dir.path("n.obj"));
  ASSERT_TRUE(model) << model.error().message;
  const std::vector<glm::vec3> want = {{100, 0.5f, 5}, {-0.25f, 2, 0.1f}, {0, 1, 0}};
  EXPECT_EQ(model->parts[0].mesh.positions, want);
  for (auto [number, expected] :
       {std::pair{"0x1p3", "is not a decimal number"}, std::pair{"1,5", "is not a number"},
        std::pair{"1e", "is not a number"}}) {
    write("bad.obj", fmt::format("v {} 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", number));
    auto bad = loadObj(dir.path("bad.obj"));
    ASSERT_FALSE(bad) << number;
    EXPECT_NE(bad.error().message.find(fmt::format("bad.obj:1: '{}' {}", number, expected)),
              std::string::npos)
        << bad.error().message;
  }
}

// d and Tr: no blending; the whole material is alpha-tested at 0.5, with a warning.
TEST_F(ObjFiles, DissolveIsAlphaTestedPerMaterial) {
  write("m.mtl", "newmtl glass\nd 0.3\nnewmtl tinted\nTr 0.25\nnewmtl solid\nKd 1 1 1\n");
  write("three.obj",
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl glass\nf 1 2 3\nusemtl tinted\nf 1 2 3\n"
        "usemtl solid\nf 1 2 3\n");
  auto model = loadObj(dir.path("three.obj"));
  ASSERT_TRUE(model) << model.error().message;
  ASSERT_EQ(model->materials.size(), 3u);
  EXPECT_FLOAT_EQ(model->materials[1].opacity, 0.75f) << "Tr is 1 - d";
  ASSERT_EQ(model->parts.size(), 2u) << "glass (d 0.3) is left out";
  EXPECT_EQ(model->parts[0].material, 1);
  EXPECT_EQ(model->parts[1].material, 2);
  EXPECT_TRUE(hasWarning(*model,
                         "material 'glass': d 0.3 (or Tr 0.7): shadelab does not blend, "
                         "it alpha-tests at 0.5; its faces are left out"));
  EXPECT_TRUE(hasWarning(*model, "material 'tinted': d 0.75 (or Tr 0.25)"));
  write("clear.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl glass\nf 1 2 3\n");
  auto clear = loadObj(dir.path("clear.obj"));
  ASSERT_FALSE(clear);
  EXPECT_NE(clear.error().message.find("every face's material has d < 0.5"), std::string::npos)
      << clear.error().message;
}

TEST_F(ObjFiles, MtllibWithBackslashesIsFound) {
  write("sub/m2.mtl", "newmtl a\nKd 0.1 0.2 0.3\n");
  write("t2.obj", "mtllib sub\\m2.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n");
  auto model = loadObj(dir.path("t2.obj"));
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(model->warnings.empty()) << model->warnings.front();
  ASSERT_EQ(model->materials.size(), 1u);
  EXPECT_EQ(model->materials[0].diffuse, glm::vec3(0.1f, 0.2f, 0.3f));
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// Found by scripts/fuzz obj: a lone \r ends a line for tinyobjloader, so it must for the
// pre-scan too, or a face line hides from it behind "@\r" (and tinyobjloader's own error
// ended in a newline: two lines on stderr).
TEST(Obj, LoneCarriageReturnsEndLines) {
  auto model = parseObj("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r", "mac.obj", ".");
  ASSERT_TRUE(model) << model.error().message;
  ASSERT_EQ(model->parts.size(), 1u);
  EXPECT_EQ(model->parts[0].mesh.triangleCount(), 1u);
  auto bad = parseObj("@\rf @", "cr.obj", ".");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "cr.obj:2: '@' is not a vertex index");
}

}  // namespace
}  // namespace shadelab
