// The explain tools' shader instrumentation (no GL, explain/instrument.h).
#include <gtest/gtest.h>

#include "explain/instrument.h"

namespace shadelab {
namespace {

// The endless-loop probe's rewrite (grade): every loop's condition counts first, an empty `for`
// condition becomes the count alone, comments and #lines keep their text, main() is wrapped.
// Catches a loop left uncounted (a `while` inside a `for`'s body, a `do ... while`) or a header
// split at a semicolon inside parentheses.
TEST(LoopGuard, CountsEveryLoopAndWrapsMain) {
  const std::string src =
      "#version 330 core\n#extension GL_ARB_shading_language_packing : enable\n#line 2 0\n"
      "out vec4 c;  // for (a comment: untouched)\n"
      "void main() {\n"
      "  float x = 0.0;\n"
      "  for (int i = 0; i < int(min(3.0, 4.0)); ++i) { while (x < 9.0) x += 1.0; }\n"
      "  for (;;) { break; }\n"
      "  do { x -= 1.0; } while (x > 0.0);\n"
      "  c = vec4(x);\n"
      "}\n";
  std::string g = guardLoops(src, 77);
  EXPECT_NE(g.find("for (int i = 0; shadelab_loopGuard() && ( i < int(min(3.0, 4.0))); ++i)"),
            std::string::npos)
      << g;
  EXPECT_NE(g.find("while (shadelab_loopGuard() && (x < 9.0))"), std::string::npos) << g;
  EXPECT_NE(g.find("for (; shadelab_loopGuard();)"), std::string::npos) << g;
  EXPECT_NE(g.find("while (shadelab_loopGuard() && (x > 0.0));"), std::string::npos) << g;
  EXPECT_NE(g.find("// for (a comment: untouched)"), std::string::npos) << g;
  EXPECT_NE(g.find("void shadelab_guardedMain() {"), std::string::npos) << g;
  EXPECT_NE(g.find("if (++shadelab_loopIterations <= 77) return true;"), std::string::npos) << g;
  EXPECT_TRUE(
      g.ends_with("void main() {\n  shadelab_guardedMain();\n  if (!shadelab_looped) "
                  "discard;\n}\n"))
      << g;
  // The counter's declarations come after the #extension line, which must lead.
  EXPECT_LT(g.find("#extension"), g.find("int shadelab_loopIterations"));
  EXPECT_LT(g.find("int shadelab_loopIterations"), g.find("#line 2 0"));
}

}  // namespace
}  // namespace shadelab
