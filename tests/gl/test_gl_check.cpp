// `check` (explain/check.h): the built-in techniques hold every property, a broken shader fails
// the one its mistake is about with the sentence that names it, and what builds on a failed
// property waits for it. (tests/cli/check_mutants.py runs every student bug through the CLI.)
#include <filesystem>

#include "base/file.h"
#include "builtin_support.h"
#include "explain/check.h"
#include "gl/gl_environment.h"
#include "raster/renderer.h"
#include "test_support.h"

namespace shadelab {
namespace {

class CheckTest : public test::GlTest {};

const PropertyResult* property(const CheckReport& r, const std::string& name) {
  for (const PropertyResult& p : r.properties)
    if (p.name == name) return &p;
  return nullptr;
}

// Catches a property whose scene the built-in technique itself cannot pass (the two renderers
// disagreeing on it), or one that judges too few pixels to mean anything.
TEST_F(CheckTest, TheBuiltInTechniquesHoldEveryProperty) {
  for (Technique t : {Technique::Diffuse, Technique::Phong, Technique::BlinnPhong,
                      Technique::NormalMap, Technique::EnvironmentMap, Technique::Fur}) {
    auto report = checkShader({.technique = t}, {.shaderDir = test::shaderDir(), .size = 48});
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_EQ(report->properties.size(), checkPropertyNames(t).size());
    for (const PropertyResult& p : report->properties) {
      EXPECT_EQ(p.status, PropertyStatus::Passed)
          << techniqueName(t) << " " << p.name << ": " << p.mistake << " " << p.where;
      EXPECT_GT(p.compared, 150) << techniqueName(t) << " " << p.name;
    }
  }
}

CheckReport checkDiffuse(const std::string& folder, int size = 48) {
  auto report = checkShader({.technique = Technique::Diffuse,
                             .fragment = folder + "/diffuse.frag",
                             .vertex = folder + "/diffuse.vert"},
                            {.shaderDir = test::shaderDir(), .size = size});
  EXPECT_TRUE(report) << report.error().message;
  return report ? *report : CheckReport{};
}

// Catches the floor's diagnosis losing the exponent: 1/d is named as such, slide 27's printed
// L.length() (the component count) as a constant attenuation; and the properties that build on
// the floor are not judged while it fails.
TEST_F(CheckTest, TheFloorNamesTheFalloffItSees) {
  test::TempDir a, b;
  CheckReport linear = checkDiffuse(
      test::mutateShaders(a.path(), "diffuse.frag", "1.0 / (dist * dist)", "1.0 / dist"));
  const PropertyResult* floor = property(linear, "falloff");
  ASSERT_TRUE(floor);
  EXPECT_EQ(floor->status, PropertyStatus::Failed);
  EXPECT_NE(floor->mistake.find("falls as 1/d, not 1/d^2"), std::string::npos) << floor->mistake;
  EXPECT_NE(floor->where.find("worst at"), std::string::npos) << floor->where;
  const PropertyResult* moved = property(linear, "world-position");
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->status, PropertyStatus::NotJudged);
  EXPECT_EQ(moved->mistake, "not judged until falloff passes");
  EXPECT_FALSE(linear.passed());

  CheckReport printed = checkDiffuse(test::mutateShaders(
      b.path(), "diffuse.frag", "float dist = length(L);", "float dist = L.length();"));
  floor = property(printed, "falloff");
  ASSERT_TRUE(floor);
  EXPECT_EQ(floor->status, PropertyStatus::Failed);
  EXPECT_NE(floor->mistake.find("does not fall with distance"), std::string::npos)
      << floor->mistake;
  EXPECT_NE(floor->mistake.find("L.length()"), std::string::npos) << floor->mistake;
}

// Catches a property judging the wrong thing: a normal left in model space passes the floor
// (whose model and world are the same) and fails the rotated plane, with its own sentence.
TEST_F(CheckTest, ANormalInModelSpaceFailsTheRotatedPlaneAlone) {
  test::TempDir dir;
  CheckReport r = checkDiffuse(test::mutateShaders(dir.path(), "diffuse.vert",
                                                   "normal = vec4(normalToWorld * vNormal, 0.0);",
                                                   "normal = vec4(vNormal, 0.0);"));
  ASSERT_TRUE(property(r, "falloff") && property(r, "world-normal"));
  EXPECT_EQ(property(r, "falloff")->status, PropertyStatus::Passed);
  EXPECT_EQ(property(r, "world-position")->status, PropertyStatus::Passed);
  const PropertyResult* rotated = property(r, "world-normal");
  EXPECT_EQ(rotated->status, PropertyStatus::Failed);
  EXPECT_NE(rotated->mistake.find("not carried into world space"), std::string::npos);
  EXPECT_GT(rotated->off, rotated->compared / 2);
}

// Catches a shader that does not compile being judged (or crashing) instead of being an error.
TEST_F(CheckTest, AShaderThatDoesNotCompileIsAnError) {
  test::TempDir dir;
  ASSERT_TRUE(
      writeFileAtomic(dir.path("broken.frag"),
                      std::string("#version 330 core\nout vec4 c;\nvoid main() { c = ; }\n")));
  auto report = checkShader({.technique = Technique::Phong, .fragment = dir.path("broken.frag")},
                            {.shaderDir = test::shaderDir(), .size = 32});
  ASSERT_FALSE(report);
  EXPECT_NE(report.error().message.find("broken.frag:3"), std::string::npos)
      << report.error().message;
}

}  // namespace
}  // namespace shadelab

#include "explain/watch.h"
#include "trace/world.h"

namespace shadelab {
namespace {

// The diffuse floor alone (the teapot hidden), as the watch tests see it.
Scene floorOnly() {
  auto scene = test::builtinScene("diffuse", {"teapot.show=false"}, 0.0f);
  EXPECT_TRUE(scene);
  return scene ? *scene : Scene{};
}

// The line of diffuse.frag that holds `text` (1-based).
int lineOf(const std::string& file, const std::string& text) {
  auto source = readTextFile(file);
  if (!source) return 0;
  size_t at = source->find(text);
  return at == std::string::npos
             ? 0
             : 1 + int(std::count(source->begin(), source->begin() + long(at), '\n'));
}

class WatchTest : public test::GlTest {};

// Catches a watch that reads another value than the one the line computes (a line off, the
// wrong program, the value left in model space): diffuse.frag's `dist` at every floor pixel is
// the distance from the light to the floor point that pixel's centre sees (the tracer's hit).
TEST_F(WatchTest, AWatchedDistanceIsTheDistanceToTheLight) {
  Scene scene = floorOnly();
  const int w = 96, h = 54;
  std::string file = test::shaderDir() + "/diffuse.frag";
  int line = lineOf(file, "float dist = length(L);");
  ASSERT_GT(line, 0);
  auto map = renderWatch(scene, {w, h}, test::shaderDir(),
                         {.file = file, .line = line, .expression = "dist"});
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->arity, 1);
  World world;
  ASSERT_TRUE(world.build(scene));
  glm::mat4 inverse = glm::inverse(scene.camera.projection(float(w) / h) * scene.camera.view());
  glm::vec3 light = scene.lights[0].position;
  int checked = 0, wrong = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Ray ray = cameraRay(inverse, {(x + 0.5f) / w * 2 - 1, 1 - (y + 0.5f) / h * 2});
      Hit hit;
      if (!world.intersect(ray, hit) || map->components[size_t(y * w + x)] == 0) continue;
      float want = glm::length(light - hit.p), got = map->at(x, y).x;
      ++checked;
      wrong += std::abs(got - want) > 2e-3f * want;  // RGBA16F: 11 bits
    }
  EXPECT_GT(checked, w * h / 2);
  EXPECT_EQ(wrong, 0) << "of " << checked;
}

// Catches a watch that changes what it watches: the output watched after its last assignment is
// the picture's linear color, pixel for pixel.
TEST_F(WatchTest, AWatchedOutputIsThePicture) {
  Scene scene = floorOnly();
  std::string file = test::shaderDir() + "/diffuse.frag";
  int line = lineOf(file, "outputColor = vec4(color");
  ASSERT_GT(line, 0);
  auto map = renderWatch(scene, {64, 36}, test::shaderDir(),
                         {.file = file, .line = line, .expression = "outputColor"});
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->arity, 4);
  auto renderer = Renderer::create(
      {.shaderDir = test::shaderDir(), .width = 64, .height = 36, .msaa = 1, .linearTarget = true});
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->upload(scene));
  renderer->render(scene);
  ImageF picture = renderer->readbackLinear();
  int differ = 0;
  for (int y = 0; y < 36; ++y)
    for (int x = 0; x < 64; ++x) {
      if (map->components[size_t(y * 64 + x)] == 0) continue;  // the background: no floor
      const float* p = &picture.pixels[size_t(y * 64 + x) * size_t(picture.channels)];
      differ += map->at(x, y) != glm::vec3(p[0], p[1], p[2]);
    }
  EXPECT_GT(map->reached, 64 * 36 / 2);
  EXPECT_EQ(differ, 0) << "of " << map->reached;
}

// Catches the NaN map missing a planted NaN: normalize(vec3(0)) in place of the normal is NaN in
// every pixel the floor covers (and max(0, N.L) hides it from the color: the watch shows it).
TEST_F(WatchTest, TheNanMapFindsAPlantedNan) {
  test::TempDir dir;
  std::string shaders =
      test::mutateShaders(dir.path(), "diffuse.frag", "vec3 N = normalize(normal.xyz)",
                          "vec3 N = normalize(vec3(0.0))");
  std::string file = shaders + "/diffuse.frag";
  int line = lineOf(file, "vec3 N = normalize(vec3(0.0))");
  Scene scene = floorOnly();
  auto map = renderWatch(scene, {48, 27}, shaders, {.file = file, .line = line, .expression = "N"});
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_GT(map->reached, 48 * 27 / 2);
  EXPECT_EQ(map->nans, map->reached);
  auto nan = renderNanMap(scene, {48, 27}, shaders);
  ASSERT_TRUE(nan) << nan.error().message;
  markWatched(*nan, *map);
  EXPECT_EQ(nan->nans, map->reached);
  const uint8_t* p = nan->image.at(24, 20);  // the floor
  EXPECT_EQ(glm::ivec3(p[0], p[1], p[2]), glm::ivec3(255, 0, 255));
  // The unbroken shader: nothing marked.
  auto clean =
      renderWatch(scene, {48, 27}, test::shaderDir(),
                  {.file = test::shaderDir() + "/diffuse.frag", .line = line, .expression = "N"});
  ASSERT_TRUE(clean) << clean.error().message;
  EXPECT_EQ(clean->nans, 0);
}

// Catches an expression that does not compile there passing silently.
TEST_F(WatchTest, AnExpressionThatDoesNotCompileThereIsAnError) {
  Scene scene = floorOnly();
  std::string file = test::shaderDir() + "/diffuse.frag";
  auto map = renderWatch(scene, {16, 9}, test::shaderDir(),
                         {.file = file,
                          .line = lineOf(file, "float dist = length(L);"),
                          .expression = "undeclaredThing"});
  ASSERT_FALSE(map);
  EXPECT_NE(map.error().message.find("undeclaredThing"), std::string::npos) << map.error().message;
}

}  // namespace
}  // namespace shadelab
