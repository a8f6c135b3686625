// The raw-GL reference of `shadelab bench --vs-raw` must draw the framework's picture, or its
// timing says nothing.
#include "bench/raw_reference.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"

namespace shadelab {
namespace {

class RawReferenceTest : public test::GlTest {};

class RawReferenceScenes : public test::GlTest, public testing::WithParamInterface<const char*> {};

// Catches the framework's state (blocks, uniforms, textures, passes) differing from a hand-written
// GL program's. Both load the same shader files: it cannot catch a bug in them, only make the
// timing of --vs-raw mean something.
TEST_P(RawReferenceScenes, DrawsTheFrameworksPicture) {
  auto scene = test::builtinScene(GetParam(), {}, 0.5f);
  ASSERT_TRUE(scene);
  auto framework =
      test::renderScene(*scene, {.shaderDir = test::shaderDir(), .width = 320, .height = 180});
  auto raw = rawFrames(*scene, {320, 180}, 0, 1, test::shaderDir());
  ASSERT_TRUE(framework && raw) << (raw ? "" : raw.error().message);
  ASSERT_EQ(raw->image.pixels.size(), framework->pixels.size());
  long total = 0;
  for (size_t i = 0; i < raw->image.pixels.size(); ++i)
    total += std::abs(int(raw->image.pixels[i]) - int(framework->pixels[i]));
  EXPECT_LE(double(total) / double(raw->image.pixels.size()), 0.05) << "mean difference per value";
  EXPECT_GT(raw->medianMs, 0.0);
  EXPECT_GT(raw->medianCpuMs, 0.0);
}

INSTANTIATE_TEST_SUITE_P(LitScenes, RawReferenceScenes,
                         testing::Values("diffuse", "scenegraph", "phong", "normalmap"));

// Catches the raw reference timing a scene it cannot draw.
TEST_F(RawReferenceTest, RefusesWhatItDoesNotDraw) {
  for (const char* name : {"envmap", "mirror", "fur"}) {
    auto scene = test::builtinScene(name, {}, 0.5f);
    ASSERT_TRUE(scene);
    EXPECT_FALSE(rawUnsupported(*scene).empty()) << name;
    auto raw = rawFrames(*scene, {32, 18}, 1, 1, test::shaderDir());
    EXPECT_FALSE(raw) << name;
  }
}

}  // namespace
}  // namespace shadelab
