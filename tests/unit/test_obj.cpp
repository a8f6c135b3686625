// OBJ import: good files keep shapes, materials and textures; each bad input is one clear error.
#include <gtest/gtest.h>

#include "scene/obj.h"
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
TEST(ObjBadInput, MissingMtl) {
  expectError("missing-mtl.obj", "material library 'does-not-exist.mtl' not found");
}
TEST(ObjBadInput, MissingFile) {
  expectError("no-such-file.obj", "cannot open");
}

TEST(ObjBadInput, MissingTextureNamesTheMaterial) {
  test::TempDir dir;
  std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";
  auto write = [&](const std::string& name, const std::string& text) {
    FILE* f = std::fopen(dir.path(name).c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
  };
  write("t.obj", obj);
  write("m.mtl", "newmtl a\nmap_Kd gone.png\n");
  auto model = loadObj(dir.path("t.obj"));
  ASSERT_FALSE(model);
  EXPECT_NE(model.error().message.find("material 'a': map_Kd"), std::string::npos)
      << model.error().message;
  EXPECT_NE(model.error().message.find("gone.png"), std::string::npos) << model.error().message;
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
