// BRDF Explorer's .brdf files as the lab's shaders (base/brdf_file.h: brdfEntryPoint): f_r on
// the surface entry point in the lecture's units, its parameters Params, its lines its own, and
// the lab's names out of its way.
#include <cstdio>

#include "base/color.h"
#include "builtin_support.h"
#include "compare/metrics.h"
#include "explain/shaded_trace.h"
#include "gl/gl_environment.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

class BrdfFileTest : public test::GlTest {};

constexpr int kWidth = 96, kHeight = 54;

// A teapot on a floor under one light, both of material `material` (a scene file's JSON).
std::string sceneWith(const std::string& material) {
  return R"({"shadelab": 1,
    "camera": {"eye": [0, 2.6, 5.2], "target": [0, 0.8, 0], "fov": 0.9},
    "ambient": [0, 0, 0], "background": [0.2, 0.2, 0.2],
    "lights": [{"position": [-3, 6, 4], "color": [30, 28, 26]}],
    "materials": {"m": )" +
         material + R"(},
    "meshes": {"teapot": {"shape": "teapot"}, "floor": {"shape": "plane", "half_size": 4}},
    "nodes": [{"name": "floor", "mesh": "floor", "material": "m"},
              {"name": "teapot", "mesh": "teapot", "material": "m", "scale": 0.5}]})";
}

Result<Scene> sceneFile(const test::TempDir& dir, const std::string& name,
                        const std::string& material, std::vector<std::string> sets = {}) {
  dir.write(name, sceneWith(material));
  return test::builtinScene(dir.path(name), sets, 0.0f);
}

// Catches f_r taken in other units than the lecture's (a 1/pi too many or too few), the cosine
// left out or doubled, or the .brdf's defaults not reaching its uniforms: BRDF Explorer's
// Lambert at reflectance 1 draws what the built-in diffuse technique draws in white, in the
// raster and in the trace (the .brdf run by the driver on the tracer's hits); at reflectance
// 0.5 (a Param, --set) half as much.
TEST_F(BrdfFileTest, LambertAtReflectanceOneIsTheDiffuseTechniqueInWhite) {
  test::TempDir dir;
  const std::string brdf = test::sourcePath("tests/data/brdf/lambert.brdf");
  auto lambert =
      sceneFile(dir, "lambert.json", R"({"technique": "custom", "fragment": ")" + brdf + R"("})");
  auto half = sceneFile(dir, "half.json", R"({"brdf": ")" + brdf + R"("})", {"reflectance=0.5"});
  auto diffuse = sceneFile(dir, "diffuse.json", R"({"technique": "diffuse", "color": [1, 1, 1]})");
  ASSERT_TRUE(lambert && half && diffuse)
      << (lambert ? half ? diffuse.error().message : half.error().message
                  : lambert.error().message);
  const RendererDesc desc{.shaderDir = test::shaderDir(), .width = kWidth, .height = kHeight};
  auto a = test::renderScene(*lambert, desc), b = test::renderScene(*diffuse, desc),
       h = test::renderScene(*half, desc);
  ASSERT_TRUE(a && b && h) << (a ? b ? h.error().message : b.error().message : a.error().message);
  auto raster = computeFlip(*a, *b);
  TraceDesc traced{.width = kWidth, .height = kHeight, .spp = 4};
  auto ta = traceShaded(*lambert, traced, test::shaderDir());
  auto tb = traceShaded(*diffuse, traced, test::shaderDir());
  ASSERT_TRUE(ta && tb) << (ta ? tb.error().message : ta.error().message);
  auto trace = computeFlip(ta->image, tb->image);
  ASSERT_TRUE(raster && trace);
  std::printf("Lambert.brdf against diffuse: raster FLIP %.5f, trace FLIP %.5f (%llu hits)\n",
              raster->mean, trace->mean, static_cast<unsigned long long>(ta->records.records));
  EXPECT_LE(raster->mean, 0.002f);
  EXPECT_LE(trace->mean, 0.005f);
  EXPECT_GT(ta->records.records, uint64_t(kWidth * kHeight / 2));
  // Reflectance 0.5: half the linear light where the full one is lit.
  const glm::ivec2 lit(kWidth / 2, kHeight * 3 / 4);
  float full = srgb8ToLinear(a->at(lit.x, lit.y)[1]), part = srgb8ToLinear(h->at(lit.x, lit.y)[1]);
  EXPECT_GT(full, 0.05f);
  EXPECT_NEAR(part, 0.5f * full, 0.02f * full);
}

// Catches a translation that moves the file's lines (an error naming the wrong line), or that
// lets the lab's own names collide with the file's: a .brdf with parameters `emission` (the
// lab's function) and `ior` (its material's uniform), and a function lightIncidence() of the
// lab's signature compiles; one with an unknown name at its line 7 is refused at "bad.brdf:7".
TEST_F(BrdfFileTest, ItsLinesAreItsOwnAndTheLabsNamesAreOutOfItsWay) {
  test::TempDir dir;
  dir.write("clash.brdf", R"(analytic
::begin parameters
float emission 0 1 0.8
float ior 1 3 1.5
::end parameters
::begin shader
float lightIncidence(int i, vec3 p, out vec3 L, out float d2) { L = p; d2 = 1.0; return emission; }
vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {
  vec3 l;
  float d2;
  return vec3(lightIncidence(0, L, l, d2) / (3.14159265 * ior));
}
::end shader
)");
  dir.write("bad.brdf", R"(analytic
::begin parameters
float k 0 1 0.8
::end parameters
::begin shader
vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {
  return vec3(k * undefinedName);
}
::end shader
)");
  const RendererDesc desc{.shaderDir = test::shaderDir(), .width = 32, .height = 18};
  auto clash =
      sceneFile(dir, "clash.json",
                R"({"technique": "custom", "fragment": ")" + dir.path("clash.brdf") + R"("})");
  ASSERT_TRUE(clash) << clash.error().message;
  auto drawn = test::renderScene(*clash, desc);
  EXPECT_TRUE(drawn) << drawn.error().message;
  auto bad = sceneFile(dir, "bad.json",
                       R"({"technique": "custom", "fragment": ")" + dir.path("bad.brdf") + R"("})");
  ASSERT_TRUE(bad) << bad.error().message;
  auto refused = test::renderScene(*bad, desc);
  ASSERT_FALSE(refused);
  std::printf("%s\n", refused.error().message.c_str());
  EXPECT_NE(refused.error().message.find("bad.brdf:7"), std::string::npos)
      << refused.error().message;
}

}  // namespace
}  // namespace shadelab
