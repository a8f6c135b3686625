// One headless context for the whole GL test process (contexts and first draws are slow).
#include "gl/gl_environment.h"

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "base/file.h"
#include "base/image_io.h"
#include "test_support.h"

namespace shadelab::test {

namespace {

struct GlState {
  std::unique_ptr<Context> context;
  std::string skipReason;
};

GlState& state() {
  static GlState s;
  return s;
}

class GlEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    auto context = createHeadlessContext({.debug = true});
    if (!context) {
      state().skipReason = "no headless OpenGL 3.3 context: " + context.error().message;
      return;
    }
    state().context = std::move(*context);
    const GlInfo& info = state().context->info();
    std::printf("GL: %s | %s | %s | debug output %s\n", info.renderer.c_str(), info.version.c_str(),
                info.vendor.c_str(), state().context->debugOutput() ? "on" : "unavailable");
  }
  void TearDown() override { state().context.reset(); }
};

}  // namespace

Context* glContext() {
  return state().context.get();
}
const std::string& glSkipReason() {
  return state().skipReason;
}
std::string shaderDir() {
  return sourcePath("shaders");
}

void GlTest::SetUp() {
  if (!glContext()) GTEST_SKIP() << glSkipReason();
  glContext()->debugLog().clear();
}

void GlTest::TearDown() {
  if (!glContext()) return;
  for (const DebugMessage& m : glContext()->debugLog().messages())
    if (m.error) ADD_FAILURE() << m.text;
}

void expectMatchesGolden(const Image8& image, const std::string& name) {
  std::string png = sourcePath("tests/golden/" + name + ".png");
  std::string rendererFile = sourcePath("tests/golden/" + name + ".renderer.txt");
  const std::string& renderer = glContext()->info().renderer;
  if (const char* update = std::getenv("SHADELAB_UPDATE_GOLDENS");
      update && std::string(update) == "1") {
    ASSERT_TRUE(savePng(image, png));
    ASSERT_TRUE(writeFileAtomic(rendererFile, renderer + "\n"));
    std::printf("updated %s\n", png.c_str());
    return;
  }
  auto golden = loadImage8(png, 3);
  ASSERT_TRUE(golden) << golden.error().message << " (make it with SHADELAB_UPDATE_GOLDENS=1)";
  ASSERT_EQ(golden->width, image.width);
  ASSERT_EQ(golden->height, image.height);
  auto pinned = readTextFile(rendererFile);
  bool exact = pinned && *pinned == renderer + "\n";

  long total = 0;
  int maxDiff = 0, bigDiffs = 0;
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    int d = std::abs(int(image.pixels[i]) - int(golden->pixels[i]));
    total += d;
    maxDiff = std::max(maxDiff, d);
    bigDiffs += d > 24;
  }
  double mean = double(total) / double(image.pixels.size());
  bool ok = exact ? total == 0 : (mean <= 2.0 && bigDiffs <= int(image.pixels.size() / 100));
  if (!ok) {
    std::string actual = (std::filesystem::current_path() / (name + ".actual.png")).string();
    (void)savePng(image, actual);
    ADD_FAILURE() << name << " differs from its golden ("
                  << (exact ? "exact comparison on " : "tolerance on ") << renderer << "): mean "
                  << mean << ", max " << maxDiff << ", " << bigDiffs
                  << " values off by more than 24; wrote " << actual;
  }
}

}  // namespace shadelab::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new shadelab::test::GlEnvironment);
  return RUN_ALL_TESTS();
}
