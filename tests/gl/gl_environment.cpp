// One headless context for the whole GL test process (contexts and first draws are slow).
#include "gl/gl_environment.h"

#include <cstdlib>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "base/file.h"
#include "base/image_io.h"
#include "compare/metrics.h"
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
  // scripts/mutants points the suite at a broken copy of the shaders, one bug at a time.
  if (const char* dir = std::getenv("SHADELAB_TEST_SHADER_DIR"); dir && *dir) return dir;
  return sourcePath("shaders");
}

namespace {
// SHADELAB_GOLDENS=report (scripts/mutants): a golden that differs is printed, not failed, so
// that a bug is seen caught — or not — by the physics and behaviour tests alone.
bool goldensOnlyReported() {
  const char* mode = std::getenv("SHADELAB_GOLDENS");
  return mode && std::string(mode) == "report";
}
}  // namespace

void GlTest::SetUp() {
  if (!glContext()) GTEST_SKIP() << glSkipReason();
  // The second driver's run (tests/CMakeLists.txt) must not pass on the first one unnoticed.
  if (const char* want = std::getenv("SHADELAB_EXPECT_RENDERER")) {
    ASSERT_NE(glContext()->info().renderer.find(want), std::string::npos)
        << "SHADELAB_EXPECT_RENDERER=" << want << " but the driver is "
        << glContext()->info().renderer;
  }
  glContext()->debugLog().clear();
}

void GlTest::TearDown() {
  if (!glContext()) return;
  for (const DebugMessage& m : glContext()->debugLog().messages())
    if (m.error) ADD_FAILURE() << m.text;
}

std::string mutateShaders(const std::string& dir, const std::string& file, const std::string& from,
                          const std::string& to) {
  std::string root = dir + "/shaders";
  std::filesystem::remove_all(root);
  // Always the shipped shaders: an in-test mutant is its own bug, not added to scripts/mutants'.
  std::filesystem::copy(sourcePath("shaders"), root, std::filesystem::copy_options::recursive);
  std::string path = root + "/" + file;
  auto text = readTextFile(path);
  EXPECT_TRUE(text) << path;
  if (!text) return root;
  size_t at = text->find(from);
  EXPECT_NE(at, std::string::npos) << file << " no longer contains: " << from;
  if (at != std::string::npos) text->replace(at, from.size(), to);
  EXPECT_TRUE(writeFileAtomic(path, *text));
  return root;
}

// Off the pinned renderer a golden is matched by FLIP, the perceptual difference, calibrated on
// a second driver: against llvmpipe's goldens Mesa's softpipe (no MSAA: aliased edges where
// the goldens are 4x antialiased) draws every golden scene within 0.0224 (mirror; the others
// 0.004-0.014), while every golden's mutant (expectFailsGolden) is 0.0305 or more away on
// either driver (phong without its specular term; envmap with R negated 0.0325, normalmap
// without its map 0.0435, fur unpushed 0.056, mirror unclipped 0.19). The bound lies between.
// (The rule it replaces — mean <= 2 and <= 1 % of values off by > 24 — failed softpipe's
// mirror, 1.6 % off, on its edges alone.)
constexpr float kOffPinnedFlip = 0.026f;

GoldenComparison compareWithGolden(const Image8& image, const std::string& name) {
  GoldenComparison c;
  auto golden = loadImage8(sourcePath("tests/golden/" + name + ".png"), 3);
  if (!golden) {
    c.summary = golden.error().message + " (make it with SHADELAB_UPDATE_GOLDENS=1)";
    return c;
  }
  if (golden->width != image.width || golden->height != image.height) {
    c.summary = fmt::format("golden is {}x{}, image is {}x{}", golden->width, golden->height,
                            image.width, image.height);
    return c;
  }
  c.loaded = true;
  auto pinned = readTextFile(sourcePath("tests/golden/" + name + ".renderer.txt"));
  c.pinned = pinned && *pinned == glContext()->info().renderer + "\n";
  long total = 0;
  int maxDiff = 0, bigDiffs = 0;
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    int d = std::abs(int(image.pixels[i]) - int(golden->pixels[i]));
    total += d;
    maxDiff = std::max(maxDiff, d);
    bigDiffs += d > 24;
  }
  double mean = double(total) / double(image.pixels.size());
  c.exact = total == 0;
  auto flip = computeFlip(*golden, image);
  c.flip = flip ? flip->mean : 1.0f;
  c.tolerable = c.flip <= kOffPinnedFlip;
  c.summary = fmt::format(
      "FLIP {:.4f} (off the pinned renderer at most {}); mean {:.3f}, max {}, {} values off by "
      "more than 24",
      c.flip, kOffPinnedFlip, mean, maxDiff, bigDiffs);
  return c;
}

void expectFailsGolden(const Result<Image8>& image, const std::string& name,
                       const std::string& why) {
  ASSERT_TRUE(image) << image.error().message;
  GoldenComparison c = compareWithGolden(*image, name);
  ASSERT_TRUE(c.loaded) << c.summary;
  std::printf("golden %s with %s: %s\n", name.c_str(), why.c_str(), c.summary.c_str());
  EXPECT_FALSE(c.tolerable) << name << " with " << why
                            << " should fail even the loose tolerance: " << c.summary;
}

void expectMatchesGolden(const Image8& image, const std::string& name) {
  if (const char* update = std::getenv("SHADELAB_UPDATE_GOLDENS");
      update && std::string(update) == "1") {
    ASSERT_TRUE(savePng(image, sourcePath("tests/golden/" + name + ".png")));
    ASSERT_TRUE(writeFileAtomic(sourcePath("tests/golden/" + name + ".renderer.txt"),
                                glContext()->info().renderer + "\n"));
    std::printf("updated golden %s\n", name.c_str());
    return;
  }
  GoldenComparison c = compareWithGolden(image, name);
  ASSERT_TRUE(c.loaded) << name << ": " << c.summary;
  std::printf("golden %s: %s\n", name.c_str(), c.summary.c_str());
  if (!c.ok() && goldensOnlyReported()) {
    std::printf("golden %s differs (SHADELAB_GOLDENS=report: not failed)\n", name.c_str());
  } else if (!c.ok()) {
    std::string actual = (std::filesystem::current_path() / (name + ".actual.png")).string();
    (void)savePng(image, actual);
    ADD_FAILURE() << name << " differs from its golden ("
                  << (c.pinned ? "exact comparison on " : "tolerance on ")
                  << glContext()->info().renderer << "): " << c.summary << "; wrote " << actual;
  }
}

}  // namespace shadelab::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new shadelab::test::GlEnvironment);
  return RUN_ALL_TESTS();
}
