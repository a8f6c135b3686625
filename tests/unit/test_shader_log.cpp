// The driver-log translation (no GL, base/shader_log.h).
#include <gtest/gtest.h>

#include "base/shader_log.h"

namespace shadelab {
namespace {

TEST(ShaderLog, NamesTheFileForEachDriversFormat) {
  std::vector<std::string> files = {"shaders/x.frag", "shaders/common/c.glsl"};
  EXPECT_EQ(translateShaderLog("0:12(5): error: syntax error, unexpected '}'\n", files),
            "shaders/x.frag:12: error: syntax error, unexpected '}'");
  EXPECT_EQ(translateShaderLog("1(7) : error C0000: syntax error", files),
            "shaders/common/c.glsl:7: error C0000: syntax error");
  EXPECT_EQ(translateShaderLog("ERROR: 1:3: 'x' : undeclared identifier", files),
            "shaders/common/c.glsl:3: ERROR: 'x' : undeclared identifier");
  EXPECT_EQ(translateShaderLog("7:1(1): error: bad", files), "<source 7>:1: error: bad");
  EXPECT_EQ(translateShaderLog("some other text", files), "some other text");
}

}  // namespace
}  // namespace shadelab
