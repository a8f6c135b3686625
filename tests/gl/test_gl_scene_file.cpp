// Scene files on a real driver: a student's copy of the diffuse shader in a file passes the
// diffuse physics (and a broken copy fails it), the toon example's Param changes its picture, a
// hand-written file draws its built-in twin's picture, and every example renders.
#include <cstring>
#include <filesystem>

#include "base/file.h"
#include "base/image_io.h"
#include "builtin_support.h"
#include "gl/floor_physics.h"
#include "gl/gl_environment.h"
#include "scenefile/export.h"
#include "test_support.h"

#include <fmt/format.h>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

class SceneFileTest : public test::GlTest {
 protected:
  Result<Image8> render(const std::string& file, const std::vector<std::string>& sets, float t,
                        int width, int height, int msaa = 1) {
    auto scene = test::builtinScene(file, sets, t);
    if (!scene) return scene.error();
    return test::renderScene(
        *scene, {.shaderDir = test::shaderDir(), .width = width, .height = height, .msaa = msaa});
  }
  static double meanDifference(const Image8& a, const Image8& b) {
    double sum = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
      sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    return sum / double(a.pixels.size());
  }
  test::TempDir dir;
};

// The built-in diffuse test's floor (floor_physics.h), as a user writes it: a gray floor whose
// material is a custom technique with `fragment` = a copy of shaders/diffuse.frag.
std::string floorScene(const std::string& fragment) {
  return R"({
    "camera": {"eye": [0, 7, 9], "target": [0, 0, 0]},
    "exposure": 2,
    "lights": [{"position": [0, 10, 0], "color": [10, 10, 8]}],
    "textures": {"gray": {"file": "gray.png"}},
    "materials": {"mine": {"technique": "custom", "fragment": ")" +
         fragment + R"(", "trace_as": "diffuse", "texture": "gray"}},
    "meshes": {"floor": {"shape": "plane", "half_size": 10, "uv_repeat": 2}},
    "nodes": [{"name": "floor", "mesh": "floor", "material": "mine"}]
  })";
}

// A closed sphere, seen from inside or from outside, its material culling back faces or not.
std::string sphereScene(bool inside, bool cull) {
  return fmt::format(R"({{
    "camera": {{"eye": [0, 0, {}], "target": [0, 0, -10], "fov": 1.0}},
    "lights": [{{"position": [0, 0, 0.5], "color": [1, 1, 1]}}],
    "background": [0, 0, 1],
    "materials": {{"m": {{"technique": "phong", "specular": [0.3, 0.3, 0.3],
                         "cull_back_faces": {}}}}},
    "meshes": {{"ball": {{"shape": "sphere"}}}},
    "nodes": [{{"name": "ball", "mesh": "ball", "material": "m", "scale": 1.5}}]
  }})",
                     inside ? 0 : 6, cull ? "true" : "false");
}

// Catches `cull_back_faces` not reaching the rasterizer (inside the sphere, every pixel is a
// back face: culled, only the background shows) and culling the wrong side (from outside the
// picture must not change: the back faces are all hidden).
TEST_F(SceneFileTest, CullBackFacesDropsOnlyHiddenTriangles) {
  auto frame = [&](bool inside, bool cull) -> Image8 {
    std::string path = dir.path(fmt::format("ball-{}-{}.json", inside, cull));
    EXPECT_TRUE(writeFileAtomic(path, sphereScene(inside, cull)));
    auto image = render(path, {}, 0.0f, 64, 64);
    EXPECT_TRUE(image) << (image ? "" : image.error().message);
    return image ? *image : Image8::create(64, 64, 3);
  };
  Image8 culled = frame(true, true), drawn = frame(true, false);
  int background = 0, lit = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const uint8_t* c = culled.at(x, y);
      background += c[0] == 0 && c[1] == 0 && c[2] == 255;
      lit += drawn.at(x, y)[0] > 0;
    }
  EXPECT_EQ(background, 64 * 64) << "inside, culled: only the background";
  EXPECT_EQ(lit, 64 * 64) << "inside, drawn: the inner side, lit from within";
  EXPECT_EQ(meanDifference(frame(false, true), frame(false, false)), 0.0) << "outside";
}

// Catches a scene file's own shader not being used, or used without the framework's blocks: the
// floor physics through a user's copy of diffuse.frag, and its mutant fails.
TEST_F(SceneFileTest, CustomCopyOfDiffusePassesTheFloorPhysics) {
  ASSERT_TRUE(savePng(Image8::create(4, 4, 3, 200), dir.path("gray.png")));
  auto diffuse = readTextFile(test::shaderDir() + "/diffuse.frag");
  ASSERT_TRUE(diffuse);
  ASSERT_TRUE(writeFileAtomic(dir.path("mine.frag"), *diffuse));
  ASSERT_TRUE(writeFileAtomic(dir.path("floor.json"), floorScene("mine.frag")));
  test::PhysicsCheck check =
      test::checkFloorIrradiance(render(dir.path("floor.json"), {}, 0.0f, 320, 180), 320, 180);
  EXPECT_GE(check.checked, 8);
  for (const std::string& f : check.failures) ADD_FAILURE() << f;

  // The student who forgets 1/d^2 fails the same check.
  std::string broken = *diffuse;
  size_t at = broken.find("1.0 / (dist * dist)");
  ASSERT_NE(at, std::string::npos);
  broken.replace(at, 19, "1.0");
  ASSERT_TRUE(writeFileAtomic(dir.path("broken.frag"), broken));
  ASSERT_TRUE(writeFileAtomic(dir.path("broken.json"), floorScene("broken.frag")));
  test::PhysicsCheck bad =
      test::checkFloorIrradiance(render(dir.path("broken.json"), {}, 0.0f, 320, 180), 320, 180);
  EXPECT_GE(bad.failures.size(), size_t(bad.checked)) << "every point should be off";
}

// Catches a custom shader's annotated uniform not becoming a Param, or not reaching the shader.
TEST_F(SceneFileTest, ToonBandsAreAParamThatChangesThePicture) {
  std::string toon = test::sourcePath("examples/toon.json");
  auto spec = openScene(toon);
  ASSERT_TRUE(spec) << spec.error().message;
  Params params = defaultParams(**spec);
  ASSERT_TRUE(params.has("bands")) << "the annotation on toon.frag's uniform declares it";
  EXPECT_EQ(params.getInt("bands"), 4);
  auto two = render(toon, {"bands=2"}, 1.0f, 160, 90);
  auto five = render(toon, {"bands=5"}, 1.0f, 160, 90);
  auto fiveAgain = render(toon, {"bands=5"}, 1.0f, 160, 90);
  ASSERT_TRUE(two && five && fiveAgain) << (two ? "" : two.error().message);
  EXPECT_GT(meanDifference(*two, *five), 0.5) << "the bands must show";
  EXPECT_EQ(meanDifference(*five, *fiveAgain), 0.0);
  EXPECT_FALSE(test::builtinScene(toon, {"bands=9"}, 0.0f)) << "out of the annotation's range";
}

// Catches the scene-file reader building another scene than the built-in one. The same shaders draw
// both.
TEST_F(SceneFileTest, HandWrittenSlide23FileDrawsItsBuiltInTwin) {
  auto file = render(test::sourcePath("examples/slide23.json"), {}, 0.7f, 320, 180, 0);
  auto scene = test::builtinScene(
      "diffuse", {"camera.eye=0,14.5,0", "camera.target=0,0,0", "camera.up=0,0,-1"}, 0.7f);
  ASSERT_TRUE(file && scene) << (file ? scene.error().message : file.error().message);
  auto builtIn = test::renderScene(
      *scene, {.shaderDir = test::shaderDir(), .width = 320, .height = 180, .msaa = 0});
  ASSERT_TRUE(builtIn);
  EXPECT_EQ(meanDifference(*file, *builtIn), 0.0) << "the same programs on the same data";
}

// `shadelab export`: each built-in scene's file draws the built-in scene's picture, pixel for
// pixel, at a time where its motion has moved it (the scene-level check is SceneExport).
// Catches export losing a setting. The same shaders draw both.
TEST_F(SceneFileTest, EveryExportedBuiltInSceneDrawsTheSamePicture) {
  for (const SceneSpec& spec : builtinScenes()) {
    SCOPED_TRACE(spec.name);
    const std::string path = dir.path(spec.name + ".json");
    std::vector<std::string> warnings;
    auto text = exportScene(spec, defaultParams(spec), 0.7f, path, warnings);
    ASSERT_TRUE(text) << text.error().message;
    ASSERT_TRUE(writeFileAtomic(path, *text));
    auto file = render(path, {}, 0.7f, 160, 90, 0);
    auto builtIn = render(spec.name, {}, 0.7f, 160, 90, 0);
    ASSERT_TRUE(file && builtIn) << (file ? builtIn.error().message : file.error().message);
    EXPECT_EQ(meanDifference(*file, *builtIn), 0.0);
  }
}

// Catches an example file (a scene, or a screen shader in examples/dialects) that no longer
// loads, draws, or feeds every input of its shaders.
TEST_F(SceneFileTest, EveryExampleRenders) {
  int examples = 0;
  std::vector<fs::path> files;
  for (const char* folder : {"examples", "examples/dialects"})
    for (const auto& entry : fs::directory_iterator(test::sourcePath(folder)))
      files.push_back(entry.path());
  for (const fs::path& path : files) {
    bool screenShader =
        path.filename() == "shadertoy.glsl" || path.filename() == "glslviewer-buffers.frag";
    if (path.extension() != ".json" && !screenShader) continue;
    const fs::directory_entry entry(path);
    ++examples;
    auto scene = test::builtinScene(entry.path().string(), {}, 1.0f);
    ASSERT_TRUE(scene) << entry.path() << ": " << scene.error().message;
    auto image = test::renderScene(*scene, {.shaderDir = test::shaderDir(),
                                            .strictFeeds = true,
                                            .width = 160,
                                            .height = 90,
                                            .msaa = 1});
    ASSERT_TRUE(image) << entry.path() << ": " << image.error().message;
    const uint8_t* first = image->at(0, 0);
    bool varied = false;
    for (int y = 0; y < 90 && !varied; y += 3)
      for (int x = 0; x < 160 && !varied; x += 3)
        varied = std::memcmp(image->at(x, y), first, 3) != 0;
    EXPECT_TRUE(varied) << entry.path() << " drew one flat color";
  }
  EXPECT_GE(examples, 3);
}

}  // namespace
}  // namespace shadelab
