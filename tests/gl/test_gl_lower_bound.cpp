// The floor programs of `shadelab bench --vs-floor` (bench/lower_bound.cpp) and the two ways the
// renderer writes its output (an sRGB8 target encoded on write, or the linear target and the
// post pass): each must draw the framework's picture, or its timing says nothing.
#include <algorithm>
#include <cstdlib>

#include "bench/lower_bound.h"
#include "builtin_support.h"
#include "compare/metrics.h"
#include "gl/gl_environment.h"
#include "test_support.h"

namespace shadelab {
namespace {

class FloorTest : public test::GlTest {};

// FLIP between the framework's picture of `scene` and its floor program's, at 320x180; fails the
// test (and gives 1) where either cannot draw it.
float floorFlip(const Scene& scene, int msaa, Image8* frameworkImage = nullptr) {
  auto framework = test::renderScene(
      scene, {.shaderDir = test::shaderDir(), .width = 320, .height = 180, .msaa = msaa});
  auto floor = LowerBound::create(scene, {320, 180}, msaa);
  EXPECT_TRUE(framework && floor) << (floor ? "" : floor.error().message);
  if (!framework || !floor) return 1.0f;
  (*floor)->frame();
  auto flip = computeFlip(*framework, (*floor)->readback());
  EXPECT_TRUE(flip);
  if (frameworkImage) *frameworkImage = *framework;
  return flip ? flip->mean : 1.0f;
}
class FloorScenes : public test::GlTest, public testing::WithParamInterface<const char*> {};

// Catches the floor's own shaders drawing another picture than the framework's (a term left
// out, another falloff, a light missing, the sRGB encoding forgotten; for the mirror its
// reflection's F, the clip plane, the mirrored lights, the surface's 1 - F — without the
// reflection's F: 0.054): FLIP <= 0.01, the bound under which --vs-floor compares the two, with
// and without MSAA. The floor's equations are
// written again in bench/lower_bound.cpp, so this also holds the framework's shaders to a second
// writing of them.
TEST_P(FloorScenes, DrawsTheFrameworksPicture) {
  auto scene = test::builtinScene(GetParam(), {}, 0.5f);
  ASSERT_TRUE(scene);
  for (int msaa : {1, 4}) {
    if (msaa > resolveMsaa(0)) continue;  // softpipe has no MSAA
    EXPECT_LE(floorFlip(*scene, msaa), 0.01f) << GetParam() << " at " << msaa << " samples";
  }
}

INSTANTIATE_TEST_SUITE_P(Covered, FloorScenes,
                         testing::Values("diffuse", "scenegraph", "phong", "envmap", "normalmap",
                                         "mirror", "fur"));

// Catches Scene W's two writings drifting apart: examples/scene-w.frag through the framework
// (sRGB-encoded on write) and the floor's from docs/scene-w.md (gamma 2.2 into RGBA8,
// back faces culled), FLIP <= 0.01.
TEST_F(FloorTest, SceneWsFloorDrawsTheScenesPicture) {
  auto scene = test::builtinScene(test::sourcePath("examples/scene-w.json"), {}, 0.5f);
  ASSERT_TRUE(scene) << scene.error().message;
  EXPECT_EQ(lowerBoundUnsupported(*scene), "");
  Image8 framework;
  EXPECT_LE(floorFlip(*scene, 1, &framework), 0.01f);
  // "output": "display": the clear color is the page's #202830 byte for byte (a display target
  // that encoded again would show (99, 110, 119)).
  ASSERT_EQ(framework.width, 320);
  const uint8_t* corner = framework.at(0, 0);
  EXPECT_EQ(std::vector<int>(corner, corner + 3), (std::vector<int>{32, 40, 48}));
}

// Catches the floor timing a scene it cannot draw (its ratio would compare other work).
TEST(FloorUnsupported, NamesWhatItDoesNotDraw) {
  auto texture = test::builtinScene("mirror", {"mirror.method=texture"}, 0.5f);
  ASSERT_TRUE(texture);
  EXPECT_EQ(lowerBoundUnsupported(*texture), "its mirror is drawn by the texture method");
  auto shadows = test::builtinScene("diffuse", {"shadows=true"}, 0.5f);
  ASSERT_TRUE(shadows);
  EXPECT_EQ(lowerBoundUnsupported(*shadows), "it has shadows");
  auto spot = test::builtinScene("diffuse", {"light0.type=spot"}, 0.5f);
  ASSERT_TRUE(spot);
  EXPECT_EQ(lowerBoundUnsupported(*spot), "a light is not a point light");
}

class OutputPaths : public test::GlTest, public testing::WithParamInterface<const char*> {};

// Catches the direct output (the default: the scene drawn into an sRGB8 target that GL encodes
// on every write) differing from the linear target and post pass it replaced: the encoding not
// switched on (every pixel darker), blending or the MSAA resolve done on encoded values, a
// highlight clamped before a mirror dims it. Every scene, 1 and 4 samples.
TEST_P(OutputPaths, DirectSrgbDrawsTheLinearTargetsPicture) {
  auto scene = test::builtinScene(GetParam(), {}, 0.5f);
  ASSERT_TRUE(scene);
  for (int msaa : {1, 4}) {
    if (msaa > resolveMsaa(0)) continue;
    RendererDesc desc{.shaderDir = test::shaderDir(), .width = 320, .height = 180, .msaa = msaa};
    auto direct = test::renderScene(*scene, desc);
    desc.linearTarget = true;
    auto linear = test::renderScene(*scene, desc);
    ASSERT_TRUE(direct && linear);
    auto flip = computeFlip(*linear, *direct);
    ASSERT_TRUE(flip);
    EXPECT_LE(flip->mean, 0.01f) << GetParam() << " at " << msaa << " samples";
  }
}

// Catches the resolve pass (shaders/resolve.frag, RendererDesc::resolvePass) drawing another
// picture than the driver's blit: a sample left out, the sum not divided by the count, the mean
// taken of encoded values. Every scene at 4 samples, in the sRGB8 target and the linear one; on
// llvmpipe the bytes are the same, elsewhere a driver may round one step apart.
TEST_P(OutputPaths, TheResolvePassDrawsTheBlitsPicture) {
  if (resolveMsaa(0) < 4) GTEST_SKIP() << "the driver has no 4x MSAA";
  auto scene = test::builtinScene(GetParam(), {}, 0.5f);
  ASSERT_TRUE(scene);
  for (bool linear : {false, true}) {
    RendererDesc desc{.shaderDir = test::shaderDir(),
                      .width = 320,
                      .height = 180,
                      .msaa = 4,
                      .linearTarget = linear};
    auto pass = test::renderScene(*scene, desc);
    desc.resolvePass = false;
    auto blit = test::renderScene(*scene, desc);
    ASSERT_TRUE(pass && blit);
    ASSERT_EQ(pass->pixels.size(), blit->pixels.size());
    int worst = 0;
    for (size_t i = 0; i < pass->pixels.size(); ++i)
      worst = std::max(worst, std::abs(int(pass->pixels[i]) - int(blit->pixels[i])));
    EXPECT_LE(worst, 1) << GetParam() << (linear ? ", linear target" : ", sRGB8 target");
  }
}

INSTANTIATE_TEST_SUITE_P(EveryScene, OutputPaths,
                         testing::Values("diffuse", "scenegraph", "phong", "envmap", "mirror",
                                         "normalmap", "fur"));

}  // namespace
}  // namespace shadelab
