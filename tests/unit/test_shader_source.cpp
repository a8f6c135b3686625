// The shader preprocessor (no GL): includes with #line, and every way a shader file can be wrong.
#include <gtest/gtest.h>

#include <map>

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "base/shader_source.h"
#include "test_support.h"

namespace shadelab {
namespace {

class ShaderSourceTest : public ::testing::Test {
 protected:
  void write(const std::string& name, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(dir.path(name)).parent_path());
    FILE* f = std::fopen(dir.path(name).c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  std::string error(const std::string& file) {
    auto r = loadShaderSource(dir.path(), file);
    return r ? std::string("(no error)") : r.error().message;
  }
  test::TempDir dir;
};

TEST_F(ShaderSourceTest, SplicesIncludesWithLineDirectives) {
  write("common/a.glsl", "float a() { return 1.0; }\n");
  write("b.glsl", "#include \"common/a.glsl\"\nfloat b() { return a(); }\n");
  write("main.frag",
        "#version 330 core\n// comment\n#include \"b.glsl\"\n#include \"common/a.glsl\"\nvoid "
        "main() {}\n");
  auto src = loadShaderSource(dir.path(), "main.frag");
  ASSERT_TRUE(src) << src.error().message;
  ASSERT_EQ(src->files.size(), 3u);
  EXPECT_NE(src->files[0].find("main.frag"), std::string::npos);
  EXPECT_NE(src->files[1].find("b.glsl"), std::string::npos);
  EXPECT_NE(src->files[2].find("a.glsl"), std::string::npos);
  const std::string expected =
      "#version 330 core\n"
      "#line 2 0\n"
      "// comment\n"
      "#line 1 1\n"
      "#line 1 2\n"
      "float a() { return 1.0; }\n"
      "#line 2 1\n"
      "float b() { return a(); }\n"
      "#line 4 0\n"
      "#line 5 0\n"  // a.glsl again: included once only
      "void main() {}\n";
  EXPECT_EQ(src->text, expected);
}

TEST_F(ShaderSourceTest, IncludeCyclesTerminate) {
  write("x.glsl", "#include \"y.glsl\"\n");
  write("y.glsl", "#include \"x.glsl\"\n");
  write("main.frag", "#version 330 core\n#include \"x.glsl\"\nvoid main() {}\n");
  EXPECT_TRUE(loadShaderSource(dir.path(), "main.frag"));
}

TEST_F(ShaderSourceTest, MissingFile) {
  std::string e = error("nope.frag");
  EXPECT_NE(e.find("nope.frag: cannot open"), std::string::npos) << e;
}

TEST_F(ShaderSourceTest, EmptyFile) {
  write("empty.frag", "\n  \n");
  EXPECT_NE(error("empty.frag").find("empty.frag: shader file is empty"), std::string::npos);
}

TEST_F(ShaderSourceTest, WrongVersion) {
  write("v.frag", "#version 450\nvoid main() {}\n");
  EXPECT_NE(error("v.frag").find(
                "v.frag:1: expected '#version 330 core' as the first line, found '#version 450'"),
            std::string::npos)
      << error("v.frag");
  write("none.frag", "void main() {}\n");
  EXPECT_NE(error("none.frag").find("none.frag:1: expected '#version 330 core'"),
            std::string::npos);
}

TEST_F(ShaderSourceTest, MissingIncludeNamesFileAndLine) {
  write("m.frag", "#version 330 core\n\n#include \"gone.glsl\"\n");
  std::string e = error("m.frag");
  EXPECT_NE(e.find("m.frag:3: cannot find include 'gone.glsl'"), std::string::npos) << e;
}

TEST_F(ShaderSourceTest, VersionInsideAnIncludeIsAnError) {
  write("inc.glsl", "#version 330 core\n");
  write("m.frag", "#version 330 core\n#include \"inc.glsl\"\n");
  EXPECT_NE(error("m.frag").find("inc.glsl:1: #version is only allowed"), std::string::npos)
      << error("m.frag");
}

// The preprocessor on files held in memory (as the fuzzer feeds it): nesting and sizes bounded.
TEST(ShaderSourceMemory, DeepChainsAndHugeFilesAreRefused) {
  std::map<std::string, std::string> files{{"m/main.frag", "#version 330 core\n#include \"f0\"\n"}};
  for (int i = 0; i < 40; ++i)
    files[fmt::format("m/f{}", i)] = fmt::format("// {}\n#include \"f{}\"\n", i, i + 1);
  files["m/f40"] = "void f() {}\n";
  auto deep = loadShaderSource("m", "main.frag", memoryShaderFiles(files));
  ASSERT_FALSE(deep);
  EXPECT_NE(deep.error().message.find("includes nest deeper than 16"), std::string::npos)
      << deep.error().message;

  files["m/f3"] = "#include \"f40\"\n";  // now 4 deep: fine
  auto shallow = loadShaderSource("m", "main.frag", memoryShaderFiles(files));
  ASSERT_TRUE(shallow) << shallow.error().message;
  EXPECT_NE(shallow->text.find("void f() {}"), std::string::npos);

  files["m/f40"] = std::string(kMaxShaderFileBytes + 1, ' ');
  auto huge = loadShaderSource("m", "main.frag", memoryShaderFiles(files));
  ASSERT_FALSE(huge);
  EXPECT_NE(huge.error().message.find("m/f40: "), std::string::npos) << huge.error().message;
}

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
