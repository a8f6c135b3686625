// The GL tests' shared headless context, and helpers for goldens and pixel checks.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "base/image.h"
#include "gpu/context.h"

namespace shadelab::test {

// The process's one headless context; nullptr when none could be made (see glSkipReason()).
Context* glContext();
const std::string& glSkipReason();
std::string shaderDir();

// Skips when there is no context; fails the test if GL reported an error while it ran.
class GlTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
};

// Compares with tests/golden/<name>.png: exactly on the renderer the golden was made on (its
// name is in <name>.renderer.txt), within a stated tolerance elsewhere. SHADELAB_UPDATE_GOLDENS=1
// rewrites the golden instead. A mismatch leaves the image beside the build for inspection.
void expectMatchesGolden(const Image8& image, const std::string& name);

}  // namespace shadelab::test
