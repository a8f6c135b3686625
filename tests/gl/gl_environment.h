// The GL tests' shared headless context, and helpers for goldens and pixel checks.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "base/image.h"
#include "gpu/context.h"

namespace shadelab::test {

// The process's one headless context; nullptr when none could be made (see glSkipReason()).
Context* glContext();
const std::string& glSkipReason();
// The shaders the tests draw with: the shipped ones, or SHADELAB_TEST_SHADER_DIR's.
std::string shaderDir();

// Skips when there is no context; fails the test if GL reported an error while it ran.
class GlTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
};

// How an image compares with tests/golden/<name>.png.
struct GoldenComparison {
  bool loaded = false;     // the golden exists and has the image's size
  bool exact = false;      // no value differs
  bool tolerable = false;  // within the tolerance used off the pinned renderer
  bool pinned = false;     // this renderer made the golden: the comparison is exact
  float flip = 1.0f;       // FLIP mean against the golden
  std::string summary;     // "mean 0.3, max 40, 12 values off by more than 24"
  bool ok() const { return loaded && (pinned ? exact : tolerable); }
};
GoldenComparison compareWithGolden(const Image8& image, const std::string& name);

// Compares with tests/golden/<name>.png: exactly on the renderer the golden was made on (its
// name is in <name>.renderer.txt), within a stated tolerance elsewhere. SHADELAB_UPDATE_GOLDENS=1
// rewrites the golden instead. A mismatch leaves the image beside the build for inspection.
void expectMatchesGolden(const Image8& image, const std::string& name);

// The other side of a golden: a deliberately broken render must fail it, even by the loose
// tolerance used off the pinned renderer. `why` names the breakage in the failure message.
void expectFailsGolden(const Result<Image8>& image, const std::string& name,
                       const std::string& why);

// A copy of the shipped shaders (never SHADELAB_TEST_SHADER_DIR's) in `dir` with the first `from` in `file` replaced by `to`: a
// deliberately broken variant for a test to fail. Fails the test when `from` is not there.
std::string mutateShaders(const std::string& dir, const std::string& file, const std::string& from,
                          const std::string& to);

}  // namespace shadelab::test
