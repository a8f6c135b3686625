// The GLFW window context (run under xvfb-run), and the clear failure without a display.
#include <gtest/gtest.h>

#include <cstdlib>

#include "builtin_support.h"
#include "gpu/context.h"
#include "raster/renderer.h"
#include "test_support.h"

namespace shadelab {
namespace {

bool haveDisplay() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

TEST(Window, RendersTheDiffuseSceneLikeTheHeadlessPath) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  auto context =
      createWindowContext({.width = 320, .height = 180, .visible = false, .debug = true});
  ASSERT_TRUE(context) << context.error().message;
  EXPECT_GE((*context)->framebufferSize().x, 1);

  auto scene = test::builtinScene("diffuse", {}, 0.5f);
  ASSERT_TRUE(scene) << scene.error().message;
  RendererDesc desc{.shaderDir = test::sourcePath("shaders"), .width = 320, .height = 180};
  auto windowed = test::renderScene(*scene, desc);
  ASSERT_TRUE(windowed) << windowed.error().message;
  (*context)->swapBuffers();
  EXPECT_EQ((*context)->debugLog().errorCount(), 0);

  // The same frame through EGL, in a second context, must be the same picture.
  context->reset();
  auto headless = createHeadlessContext({.debug = true});
  ASSERT_TRUE(headless) << headless.error().message;
  auto offscreen = test::renderScene(*scene, desc);
  ASSERT_TRUE(offscreen) << offscreen.error().message;
  ASSERT_EQ(windowed->pixels.size(), offscreen->pixels.size());
  long diff = 0;
  for (size_t i = 0; i < windowed->pixels.size(); ++i)
    diff += std::abs(int(windowed->pixels[i]) - int(offscreen->pixels[i]));
  EXPECT_LE(double(diff) / double(windowed->pixels.size()), 0.5)
      << "mean difference per channel value";
}

// Catches the window showing other bytes than the picture readback() returns: an sRGB output
// decoded or encoded again by the blit (as a driver may where GL_FRAMEBUFFER_SRGB is left on —
// llvmpipe copies either way, so leaving it on does not fail here), or a blit that filters.
// The viewer's present() is this blit.
TEST(Window, TheBlitShowsTheOutputsBytes) {
  if (!haveDisplay()) GTEST_SKIP() << "no display (run under xvfb-run)";
  auto context = createWindowContext({.width = 64, .height = 36, .visible = false});
  ASSERT_TRUE(context) << context.error().message;
  glm::ivec2 size = (*context)->framebufferSize();
  auto scene = test::builtinScene("phong", {}, 0.5f);
  ASSERT_TRUE(scene) << scene.error().message;
  for (int msaa : {1, 4}) {
    auto renderer = Renderer::create({.shaderDir = test::sourcePath("shaders"),
                                      .width = size.x,
                                      .height = size.y,
                                      .msaa = std::min(msaa, resolveMsaa(0))});
    ASSERT_TRUE(renderer) << renderer.error().message;
    ASSERT_TRUE(renderer->upload(*scene));
    renderer->render(*scene);
    Image8 picture = renderer->readback();
    renderer->output().blitToWindow(size);
    Image8 window = Image8::create(size.x, size.y, 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.x, size.y, GL_RGB, GL_UNSIGNED_BYTE, window.pixels.data());
    flipVertical(window);
    EXPECT_EQ(window.pixels, picture.pixels) << msaa << " samples";
  }
}

TEST(NoDisplay, SaysSoInOneClearLine) {
  if (haveDisplay()) GTEST_SKIP() << "a display is present";
  auto context = createWindowContext({.visible = false});
  ASSERT_FALSE(context);
  const std::string& m = context.error().message;
  EXPECT_NE(m.find("no display"), std::string::npos) << m;
  EXPECT_NE(m.find("shadelab render"), std::string::npos) << m;
  EXPECT_NE(m.find("xvfb-run"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

}  // namespace
}  // namespace shadelab
