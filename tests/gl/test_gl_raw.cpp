// The raw-GL reference of `shadelab bench --vs-raw` must draw the framework's picture, or its
// timing says nothing.
#include "demo_support.h"
#include "gl/gl_environment.h"
#include "raw_reference.h"

namespace shadelab {
namespace {

class RawReferenceTest : public test::GlTest {};

TEST_F(RawReferenceTest, DrawsTheFrameworksDiffusePicture) {
  auto scene = test::demoScene("diffuse", {}, 0.5f);
  ASSERT_TRUE(scene);
  auto framework =
      test::renderScene(*scene, {.shaderDir = test::shaderDir(), .width = 320, .height = 180});
  auto raw = rawDiffuseFrames(*scene, {320, 180}, 4, 1, test::shaderDir());
  ASSERT_TRUE(framework && raw) << (raw ? "" : raw.error().message);
  ASSERT_EQ(raw->image.pixels.size(), framework->pixels.size());
  long total = 0;
  for (size_t i = 0; i < raw->image.pixels.size(); ++i)
    total += std::abs(int(raw->image.pixels[i]) - int(framework->pixels[i]));
  EXPECT_LE(double(total) / double(raw->image.pixels.size()), 0.05) << "mean difference per value";
  EXPECT_GT(raw->medianMs, 0.0);
}

}  // namespace
}  // namespace shadelab
