// GPU object wrappers: ownership, render targets with MSAA resolve, debug output.
#include "gl/gl_environment.h"
#include "gpu/buffer.h"
#include "gpu/framebuffer.h"
#include "gpu/texture.h"

namespace shadelab {
namespace {

class GpuObjectTest : public test::GlTest {};

// Catches a GL name leaked or deleted twice by the RAII wrappers.
TEST_F(GpuObjectTest, WrappersOwnTheirNamesAndMove) {
  std::vector<float> data = {1, 2, 3};
  Buffer a = Buffer::create({.data = bytesOf(data)});
  GLuint id = a.id();
  ASSERT_NE(id, 0u);
  EXPECT_TRUE(glIsBuffer(id));
  EXPECT_EQ(a.size(), 3 * sizeof(float));
  Buffer b = std::move(a);
  EXPECT_EQ(a.id(), 0u);  // NOLINT: moved-from is empty by contract
  EXPECT_EQ(b.id(), id);
  { Buffer c = std::move(b); }
  EXPECT_FALSE(glIsBuffer(id)) << "destroyed with its owner";

  Image8 image = Image8::create(4, 4, 3, 200);
  Texture2D t = Texture2D::create({.image = &image});
  GLuint tid = t.id();
  EXPECT_TRUE(glIsTexture(tid));
  t = Texture2D();
  EXPECT_FALSE(glIsTexture(tid));
}

// Catches a resolve or read-back that loses or shifts values.
TEST_F(GpuObjectTest, MultisampledTargetResolvesAndReadsBack) {
  // 4 samples, or the most the driver has (softpipe: 1, a resolve that is a copy).
  auto msaa = Framebuffer::create(
      {.width = 8, .height = 4, .samples = resolveMsaa(0), .colorFormat = GL_RGBA8});
  auto single = Framebuffer::create(
      {.width = 8, .height = 4, .colorFormat = GL_RGBA8, .depth = FramebufferDesc::Depth::None});
  ASSERT_TRUE(msaa && single);
  msaa->bind();
  glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Top half a different color, to check the row order of readPixels.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 2, 8, 2);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  msaa->resolveTo(*single);
  Image8 image = single->readPixels();
  ASSERT_EQ(image.width, 8);
  EXPECT_EQ(image.at(0, 0)[2], 255);  // top row first: blue
  EXPECT_EQ(image.at(0, 3)[0], 255);  // bottom: orange
  EXPECT_NEAR(image.at(7, 3)[1], 128, 1);
}

// Catches an impossible target accepted or crashing instead of an error naming the driver's range.
TEST_F(GpuObjectTest, ImpossibleTargetsAreErrorsNotCrashes) {
  auto tooMany = Framebuffer::create({.width = 8, .height = 8, .samples = 64});
  ASSERT_FALSE(tooMany);
  EXPECT_NE(tooMany.error().message.find("64 samples"), std::string::npos)
      << tooMany.error().message;
  auto tooBig = Framebuffer::create({.width = 1 << 20, .height = 8});
  ASSERT_FALSE(tooBig);
  EXPECT_NE(tooBig.error().message.find("outside what the driver supports"), std::string::npos);
}

// Catches debug output that would let a GL error pass every GlTest unseen.
TEST_F(GpuObjectTest, DebugOutputCatchesGlErrors) {
  if (!test::glContext()->debugOutput()) GTEST_SKIP() << "this driver has no KHR_debug";
  DebugLog& log = test::glContext()->debugLog();
  log.setQuiet(true);
  glBindTexture(GL_TEXTURE_2D, 987654321u);  // not a name GL gave out: GL_INVALID_OPERATION in core
  log.setQuiet(false);
  EXPECT_GE(log.errorCount(), 1);
  log.clear();  // expected: do not fail the test for it
}

}  // namespace
}  // namespace shadelab
