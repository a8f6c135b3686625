// The tracer shading with a material's own shader (raster/pass_records.h): the built-in brdfs
// through that path against their C++ equations, a student's mistake that both renderers show,
// and a shadow that only the tracer's shadow rays see.
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "base/color.h"
#include "builtin_support.h"
#include "compare/metrics.h"
#include "explain/shaded_trace.h"
#include "gl/gl_environment.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

constexpr int kWidth = 96, kHeight = 54;

class TraceRecordsTest : public test::GlTest {};

Result<TraceResult> traceWith(const Scene& scene, bool own, bool builtins, int spp = 4,
                              int width = kWidth, int height = kHeight) {
  auto tracer = Tracer::create(scene);
  if (!tracer) return tracer.error();
  // Built-in brdfs: their textures at level 0, as the C++ equations sample them.
  TraceDesc desc{.width = width, .height = height, .spp = spp, .levelZero = builtins};
  if (!own) return (*tracer)->trace(desc);
  auto shading = TraceShading::create(scene, test::shaderDir(), builtins);
  if (!shading) return shading.error();
  desc.shader = (*shading)->shader();
  return (*tracer)->trace(desc);
}

// Catches a record written or read wrong (a normal, the view, a light's L, d2, cone or
// visibility), a hook skipped, a weight lost, or a GLSL brdf drifting from the C++ one: each
// built-in brdf on the entry point, run by the driver on the tracer's hits, gives the C++
// trace's picture at the same spp and samples (FLIP <= 0.005).
TEST_F(TraceRecordsTest, TheBuiltinBrdfsOnTheTracersHitsAreTheirCppEquations) {
  struct Case {
    const char* scene;
    std::vector<std::string> sets;
    Technique technique = Technique::Custom;  // Custom: the scene's own
  };
  const Case cases[] = {{"phong", {}},
                        {"phong", {"shadows=true"}},
                        {"phong", {}, Technique::BlinnPhong},
                        {"normalmap", {}}};
  for (const Case& c : cases) {
    auto scene = test::builtinScene(c.scene, c.sets, 0.5f);
    ASSERT_TRUE(scene) << scene.error().message;
    for (Material& m : scene->materials) {
      if (c.technique != Technique::Custom && m.technique == Technique::Phong)
        m.technique = c.technique;
      // The equations alone: a driver filters an 8-bit texture with 8-bit weights (llvmpipe and
      // GPUs alike), the C++ with float ones, a code value apart here and there.
      m.texture = -1;
    }
    auto cpp = traceWith(*scene, false, false);
    auto gpu = traceWith(*scene, true, true);
    ASSERT_TRUE(cpp && gpu) << (cpp ? gpu.error().message : cpp.error().message);
    auto flip = computeFlip(cpp->image, gpu->image);
    ASSERT_TRUE(flip);
    std::printf("%s %s: %llu hits shaded by their shaders, FLIP %.5f\n", c.scene,
                c.sets.empty() ? "" : c.sets[0].c_str(),
                static_cast<unsigned long long>(gpu->records.records), flip->mean);
    EXPECT_GT(gpu->records.records, uint64_t(kWidth * kHeight)) << c.scene;
    EXPECT_LE(flip->mean, 0.005f) << c.scene;
  }
}

// A brdf with a student's mistake: half-Lambert without the clamp, so that light reaches
// around the horizon onto the side turned away.
constexpr const char* kBelowHorizon = R"(#version 330 core
#include "common/entry.glsl"
vec3 brdf(Surface s, LightSample l) {
  return s.albedo * (0.5 + 0.5 * dot(s.normal, l.L)) * l.color;
}
)";

// Lambert, to light the floor under a thin bar.
constexpr const char* kLambert = R"(#version 330 core
#include "common/entry.glsl"
vec3 brdf(Surface s, LightSample l) {
  return s.albedo * max(0.0, dot(s.normal, l.L)) * l.color;
}
)";

std::string writeShader(const test::TempDir& dir, const char* name, const char* text) {
  std::string path = dir.path(name);
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text, f);
  std::fclose(f);
  return path;
}

glm::ivec2 pixelOf(const Scene& scene, glm::vec3 p, int width, int height) {
  glm::vec3 s =
      glm::project(p, scene.camera.view(), scene.camera.projection(float(width) / float(height)),
                   glm::vec4(0, 0, width, height));
  return {int(s.x), height - 1 - int(s.y)};
}

// Catches a tracer that judges a custom brdf by its own idea of the horizon (a light behind
// the surface left out, or given no visibility): the mistake, light on the side turned away
// from it, shows in the trace as in the raster, and the two agree (FLIP < 0.03), while the
// lab's own Phong leaves that side dark.
TEST_F(TraceRecordsTest, AMistakeBelowTheHorizonShowsInTheTraceAsInTheRaster) {
  test::TempDir dir;
  Scene scene;
  scene.camera = {.eye = {0.0f, 0.0f, 4.0f}, .target = {0.0f, 0.0f, 0.0f}};
  scene.lights = {{.position = {5.0f, 0.0f, 1.0f}, .color = glm::vec3(20.0f)}};
  int ball = scene.addMesh(createSphere({.radius = 1.0f}));
  scene.addMaterial({.technique = Technique::Custom,
                     .color = glm::vec3(0.7f),
                     .specular = glm::vec3(0.0f),
                     .vertexShader = kSurfaceVertexShader,
                     .fragmentShader = writeShader(dir, "wrong.frag", kBelowHorizon),
                     .traceAs = Technique::Phong});
  scene.root.add({.name = "ball", .mesh = ball, .material = 0});
  auto raster = test::renderScene(
      scene, {.shaderDir = test::shaderDir(), .width = kWidth, .height = kHeight});
  auto own = traceWith(scene, true, false, 16);
  auto phong = traceWith(scene, false, false, 16);
  ASSERT_TRUE(raster && own && phong);
  glm::ivec2 away = pixelOf(scene, glm::normalize(glm::vec3(-0.8f, 0.0f, 0.6f)), kWidth, kHeight);
  int r = raster->at(away.x, away.y)[0], t = own->image.at(away.x, away.y)[0];
  int p = phong->image.at(away.x, away.y)[0];
  auto flip = computeFlip(*raster, own->image);
  ASSERT_TRUE(flip);
  std::printf("the side turned away: raster %d, trace %d, Phong's trace %d; FLIP %.4f\n", r, t, p,
              flip->mean);
  EXPECT_GT(r, 40);
  EXPECT_NEAR(t, r, 6);
  EXPECT_LT(p, 5);
  EXPECT_LT(flip->mean, 0.03f);
}

// Catches a trace that takes its shadows from anything but its own shadow rays: a bar thinner
// than the shadow map's texels, its middle on a texel boundary (no texel's centre within it),
// never reaches the map, so the raster lights the floor beneath; the trace shades the same
// shader in the bar's shadow.
TEST_F(TraceRecordsTest, AShadowTheShadowMapMissesShowsInTheTraceAlone) {
  test::TempDir dir;
  Scene scene;
  scene.camera = {.eye = {0.0f, 5.0f, 4.0f}, .target = {0.0f, 0.0f, 0.0f}};
  scene.lights = {{.position = {0.0f, 4.0f, 0.0f}, .color = glm::vec3(8.0f)}};
  scene.shadows = true;
  scene.shadowSettings.mapSize = 64;  // a texel at the bar (3 below the light): 0.09 wide
  int floor = scene.addMesh(createPlane({.halfSize = 4.0f}));
  int bar = scene.addMesh(createCube({.halfSize = 1.0f}));
  scene.addMaterial({.technique = Technique::Custom,
                     .color = glm::vec3(0.6f),
                     .specular = glm::vec3(0.0f),
                     .vertexShader = kSurfaceVertexShader,
                     .fragmentShader = writeShader(dir, "lambert.frag", kLambert)});
  scene.root.add({.name = "floor", .mesh = floor, .material = 0});
  scene.root.add({.name = "bar",
                  .local = glm::scale(glm::translate(glm::mat4(1.0f), {0.0f, 1.0f, 0.0f}),
                                      {1.5f, 0.04f, 0.04f}),
                  .mesh = bar,
                  .material = 0});
  const int w = 320, h = 180;
  auto raster = test::renderScene(scene, {.shaderDir = test::shaderDir(), .width = w, .height = h});
  auto traced = traceWith(scene, true, false, 4, w, h);
  ASSERT_TRUE(raster && traced) << (raster ? traced.error().message : raster.error().message);
  glm::ivec2 under = pixelOf(scene, {0.8f, 0.0f, 0.0f}, w, h);
  glm::ivec2 beside = pixelOf(scene, {0.8f, 0.0f, 0.6f}, w, h);
  int rUnder = raster->at(under.x, under.y)[0], tUnder = traced->image.at(under.x, under.y)[0];
  int rBeside = raster->at(beside.x, beside.y)[0],
      tBeside = traced->image.at(beside.x, beside.y)[0];
  std::printf("under the bar: raster %d, trace %d; beside it: raster %d, trace %d\n", rUnder,
              tUnder, rBeside, tBeside);
  EXPECT_GT(rUnder, 100) << "the shadow map was to miss the bar";
  EXPECT_LT(tUnder, rUnder / 3);
  EXPECT_NEAR(tBeside, rBeside, 4);
}

// Catches records put in the wrong place on their way (a run uploaded at another place, a row
// split wrong, a batch cut mid-run and its colors added to other pixels) or left over from an
// earlier trace (a tracer's sinks are kept for the next one): more hits than a batch holds, so
// that one batch is full and cut, traced with one thread (the records shaded as they come),
// with two, and again by the same tracer, give the same picture to the bit, and it is the C++
// equations' (FLIP <= 0.005).
TEST_F(TraceRecordsTest, TheRecordsPictureIsTheSameForAnyThreadsBatchesAndTraces) {
  auto scene = test::builtinScene("phong", {}, 0.5f);
  ASSERT_TRUE(scene) << scene.error().message;
  for (Material& m : scene->materials) m.texture = -1;  // as in the test above
  auto tracer = Tracer::create(*scene);
  auto shading = TraceShading::create(*scene, test::shaderDir(), true);
  ASSERT_TRUE(tracer && shading);
  const int w = 192, h = 108, spp = 12;  // 160000 hits or so: more than a batch
  TraceDesc desc{.width = w, .height = h, .spp = spp, .threads = 1, .levelZero = true};
  auto cpp = (*tracer)->trace(desc);
  desc.shader = (*shading)->shader();
  auto one = (*tracer)->trace(desc);
  desc.threads = 2;
  auto two = (*tracer)->trace(desc);
  auto again = (*tracer)->trace(desc);
  ASSERT_TRUE(cpp && one && two && again);
  EXPECT_GT(one->records.records, kRecordCapacity);
  EXPECT_GE(one->records.batches, 2u);
  EXPECT_EQ(one->records.records, two->records.records);
  EXPECT_EQ(two->records.records, again->records.records);
  EXPECT_TRUE(one->linear.pixels == two->linear.pixels) << "one thread against two";
  EXPECT_TRUE(two->linear.pixels == again->linear.pixels) << "the tracer's second trace";
  auto flip = computeFlip(cpp->image, two->image);
  ASSERT_TRUE(flip);
  std::printf("%llu hits in %llu batches, FLIP %.5f against the C++\n",
              static_cast<unsigned long long>(two->records.records),
              static_cast<unsigned long long>(two->records.batches), flip->mean);
  EXPECT_LE(flip->mean, 0.005f);
}

}  // namespace
}  // namespace shadelab
