// The shader preprocessor (no GL): includes with #line, and every way a shader file can be wrong.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "base/file.h"
#include "base/shader_source.h"
#include "scene/material.h"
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
  EXPECT_NE(error("v.frag").find("v.frag:1: '#version 450': expected '#version 330 core'"),
            std::string::npos)
      << error("v.frag");
  write("es.frag", "\n#version 310 es\nvoid main() {}\n");
  EXPECT_NE(error("es.frag").find("es.frag:2: '#version 310 es'"), std::string::npos)
      << error("es.frag");
}

// Catches a version line taken as written (the driver would refuse 330 without core in ES, or
// an older version's names), or a file's lines renumbered by the rewrite.
TEST_F(ShaderSourceTest, EveryVersionTheLabTakesBecomes330Core) {
  for (const char* line :
       {"#version 330", "#version 330 core", "#version  330   core", "#version 300 es",
        "#version 120", "#version 100", "#version 150 core"}) {
    write("v.frag", std::string(line) + "\nvoid main() {}\n");
    auto src = loadShaderSource(dir.path(), "v.frag");
    ASSERT_TRUE(src) << line << ": " << src.error().message;
    EXPECT_TRUE(src->text.starts_with("#version 330 core\n#line 2 0\n")) << line << src->text;
  }
  write("none.frag", "void main() {}\n");
  auto none = loadShaderSource(dir.path(), "none.frag");
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_EQ(none->text, "#version 330 core\n#line 1 0\nvoid main() {}\n");
  EXPECT_EQ(none->version, 0);
}

// What an older (or unversioned) shader needs to compile as 3.30, per stage: only the names the
// code uses (not those in its comments), and nothing for a 3.30 or 3.00 ES shader.
TEST_F(ShaderSourceTest, OlderShadersGetTheirNamesAs330s) {
  write("old.vert", "attribute vec3 p;\nvarying vec2 uv;\nvoid main() { uv = p.xy; }\n");
  write("old.frag",
        "varying vec2 uv; // gl_FragData in a comment\nuniform sampler2D t;\n"
        "void main() { gl_FragColor = texture2D(t, uv); }\n");
  auto vs = loadShaderSource(dir.path(), "old.vert");
  auto fs = loadShaderSource(dir.path(), "old.frag");
  ASSERT_TRUE(vs && fs);
  EXPECT_EQ(stagePrelude(*vs, ShaderStage::Vertex), "#define attribute in\n#define varying out\n");
  EXPECT_EQ(stagePrelude(*fs, ShaderStage::Fragment),
            "#define varying in\n#define texture2D texture\n"
            "out vec4 shadelab_FragColor;\n#define gl_FragColor shadelab_FragColor\n");
  write("data.frag", "#version 120\nvoid main() { gl_FragData[0] = vec4(1.0); }\n");
  auto data = loadShaderSource(dir.path(), "data.frag");
  ASSERT_TRUE(data);
  EXPECT_EQ(stagePrelude(*data, ShaderStage::Fragment),
            "out vec4 shadelab_FragData[1];\n#define gl_FragData shadelab_FragData\n");
  for (const char* line : {"#version 330", "#version 300 es"}) {
    write("new.frag", std::string(line) + "\nvoid main() { gl_FragColor = vec4(1.0); }\n");
    auto src = loadShaderSource(dir.path(), "new.frag");
    ASSERT_TRUE(src);
    EXPECT_EQ(stagePrelude(*src, ShaderStage::Fragment), "") << line;
  }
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

namespace shadelab {
namespace {

// `file` (under `shaders`) with `defines`, rewritten for `dialect`, written to `path`; returns the
// path, or "" (a failure recorded) where it does not load.
std::string writeDialect(const std::string& shaders, const std::string& file,
                         const std::string& path, ShaderStage stage, const GlslDialect& dialect,
                         const std::vector<std::string>& defines) {
  auto src = loadShaderSource(shaders, file);
  EXPECT_TRUE(src) << src.error().message;
  if (!src) return std::string();
  std::string text = src->text;
  std::string lines;
  for (const std::string& d : defines) lines += "#define " + d + " 1\n";
  text.insert(text.find('\n') + 1, lines);
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(toDialect(text, stage, dialect).c_str(), f);
  std::fclose(f);
  return path;
}

// The ES rewrite (WebGL2) of every shipped shader, with and without every feature, validated as
// GLSL ES 3.00 by Khronos' reference compiler (glslangValidator, Debian's glslang-tools:
// scripts/bootstrap installs it) and linked with the stage it is drawn with; the desktop source
// validated as GLSL 3.30 the same way. (glslang does not know GL_ANGLE_clip_cull_distance: the
// rewrite for a browser that has it is checked by the browser, in the web tests.)
TEST(GlslDialect, EveryShippedShaderValidatesAsGlslEs300AndLinks) {
  ASSERT_EQ(std::system("glslangValidator --version >/dev/null 2>&1"), 0)
      << "glslangValidator is missing (scripts/bootstrap installs glslang-tools)";
  test::TempDir dir;
  const std::string shaders = test::sourcePath("shaders");
  // The debug views' fragment shaders are drawn with another program's vertex shader.
  const std::map<std::string, std::string> sharedVertex = {
      {"shadow_map_view", "post"}, {"shadow_mask", "diffuse"}, {"resolve", "post"}};
  // The resolve pass is desktop GL only (ES 3.0 has no multisample textures: WebGL2 resolves by
  // a blit) and is compiled for a sample count.
  const std::set<std::string> desktopOnly = {"resolve"};
  const std::map<std::string, std::string> required = {{"resolve", "SHADELAB_SAMPLES"}};
  const std::vector<std::string> allFeatures = {"SHADELAB_SHADOWS", "SHADELAB_LIGHT_TYPES",
                                                "SHADELAB_SOFT_SHADOWS", "SHADELAB_EMISSION",
                                                "SHADELAB_VERTEX_TANGENT"};
  auto write = [&](const std::string& file, const std::string& name, ShaderStage stage,
                   const GlslDialect& dialect, const std::vector<std::string>& defines) {
    return writeDialect(shaders, file, dir.path(name), stage, dialect, defines);
  };
  int pairs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(shaders)) {
    if (entry.path().extension() != ".frag") continue;
    std::string name = entry.path().stem().string();
    auto shared = sharedVertex.find(name);
    // Without a vertex shader of its name, the shared one (the surface entry point's).
    std::string vertex = shared != sharedVertex.end() ? shared->second + ".vert"
                         : std::filesystem::exists(entry.path().parent_path() / (name + ".vert"))
                             ? name + ".vert"
                             : std::string(kSurfaceVertexShader);
    for (bool es : {false, true})
      for (bool features : {false, true}) {
        if (es && desktopOnly.count(name)) continue;
        GlslDialect dialect{.es = es};
        std::vector<std::string> defines = features ? allFeatures : std::vector<std::string>{};
        if (auto r = required.find(name); r != required.end()) defines.push_back(r->second);
        std::string tag = fmt::format("{}{}", es ? "es" : "gl", features ? "f" : "");
        std::string vs =
            write(vertex, name + "." + tag + ".vert", ShaderStage::Vertex, dialect, defines);
        std::string fs = write(name + ".frag", name + "." + tag + ".frag", ShaderStage::Fragment,
                               dialect, defines);
        if (vs.empty() || fs.empty()) continue;
        std::string log = dir.path(name + "." + tag + ".log");
        // -l links the two stages: outputs and inputs must match.
        int rc = std::system(
            fmt::format("glslangValidator -l '{}' '{}' >'{}' 2>&1", vs, fs, log).c_str());
        auto out = readTextFile(log);
        EXPECT_EQ(rc, 0) << vertex << " + " << name << ".frag as " << tag << ":\n"
                         << (out ? *out : "");
        ++pairs;
      }
  }
  EXPECT_GE(pairs, 12 * 4);
}

// What the rewrite does to a source, line by line: the version, the clip distance, main.
TEST(GlslDialect, RewritesTheVersionAndTheClipDistance) {
  const std::string vs =
      "#version 330 core\n#line 2 0\nvoid main() { gl_ClipDistance[0] = 2.0; }\n";
  EXPECT_EQ(toDialect(vs, ShaderStage::Vertex, {}), vs) << "desktop: unchanged";
  std::string es = toDialect(vs, ShaderStage::Vertex, {.es = true});
  EXPECT_TRUE(es.starts_with("#version 300 es\n")) << es;
  EXPECT_NE(es.find("out float shadelab_clipDistance;"), std::string::npos) << es;
  EXPECT_NE(es.find("void shadelab_main() { shadelab_clipDistance = 2.0; }"), std::string::npos)
      << es;
  EXPECT_NE(es.find("#line 2 0\n"), std::string::npos) << "file lines kept: " << es;
  std::string ext = toDialect(vs, ShaderStage::Vertex, {.es = true, .clipDistanceExtension = true});
  EXPECT_NE(ext.find("#extension GL_ANGLE_clip_cull_distance : require"), std::string::npos);
  EXPECT_NE(ext.find("gl_ClipDistance[0] = 2.0"), std::string::npos) << ext;
  std::string fs =
      toDialect("#version 330 core\nvoid main() {}\n", ShaderStage::Fragment, {.es = true});
  EXPECT_NE(fs.find("if (shadelab_clipDistance < 0.0) discard;"), std::string::npos) << fs;
  EXPECT_NE(fs.find("precision highp float;"), std::string::npos) << fs;
}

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
