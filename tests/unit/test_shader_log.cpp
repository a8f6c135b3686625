// The driver-log translation (no GL, base/shader_log.h).
#include <gtest/gtest.h>

#include "base/glsl_text.h"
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

namespace shadelab {
namespace {

// Catches the page's refusal of BRDF Explorer's implicit int -> float left as ANGLE's words
// alone: the line names the file and line and says what to write, once for the line's cascade;
// other errors get no hint.
TEST(ShaderLog, AnIntWhereGlslEsWantsAFloatIsNamed) {
  const std::vector<std::string> files = {"cooktorrance.brdf"};
  std::string log = translateShaderLog(
      "ERROR: 0:31: '-' : wrong operand types - no operation '-' exists that takes a left-hand "
      "operand of type 'const int' and a right operand of type 'highp float' (or there is no "
      "acceptable conversion)\nERROR: 0:31: '=' : cannot convert from 'const int' to 'highp "
      "float'\nERROR: 0:40: 'x' : undeclared identifier\n",
      files);
  auto lines = splitLines(log);
  ASSERT_EQ(lines.size(), 2u) << log;
  EXPECT_TRUE(lines[0].starts_with("cooktorrance.brdf:31: ERROR: '-' : wrong operand types"));
  EXPECT_NE(lines[0].find("converts no int to float"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1].find("converts no int"), std::string::npos) << lines[1];
  std::string assign = translateShaderLog(
      "ERROR: 0:7: '=' : cannot convert from 'const int' to 'highp float'", files);
  EXPECT_NE(assign.find("write 1.0, not 1"), std::string::npos) << assign;
}

}  // namespace
}  // namespace shadelab
