// The dialect translation (no GL, base/shader_dialect.h): an older GLSL's names as 3.30's, and
// the GLSL ES 3.00 rewrite, validated by Khronos' reference compiler.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "base/file.h"
#include "base/shader_dialect.h"
#include "scene/material.h"
#include "test_support.h"

namespace shadelab {
namespace {

// What an older (or unversioned) shader needs to compile as 3.30, per stage: only the names the
// code uses (not those in its comments), and nothing for a 3.30 or 3.00 ES shader.
TEST(GlslDialect, OlderShadersGetTheirNamesAs330s) {
  std::map<std::string, std::string> files;
  auto write = [&](const std::string& name, const std::string& text) { files[name] = text; };
  auto load = [&](const std::string& name) {
    return loadShaderSource("", name, memoryShaderFiles(files));
  };
  write("old.vert", "attribute vec3 p;\nvarying vec2 uv;\nvoid main() { uv = p.xy; }\n");
  write("old.frag",
        "varying vec2 uv; // gl_FragData in a comment\nuniform sampler2D t;\n"
        "void main() { gl_FragColor = texture2D(t, uv); }\n");
  auto vs = load("old.vert");
  auto fs = load("old.frag");
  ASSERT_TRUE(vs && fs);
  EXPECT_EQ(stagePrelude(*vs, ShaderStage::Vertex), "#define attribute in\n#define varying out\n");
  EXPECT_EQ(stagePrelude(*fs, ShaderStage::Fragment),
            "#define varying in\n#define texture2D texture\n"
            "out vec4 shadelab_FragColor;\n#define gl_FragColor shadelab_FragColor\n");
  write("data.frag", "#version 120\nvoid main() { gl_FragData[0] = vec4(1.0); }\n");
  auto data = load("data.frag");
  ASSERT_TRUE(data);
  EXPECT_EQ(stagePrelude(*data, ShaderStage::Fragment),
            "out vec4 shadelab_FragData[1];\n#define gl_FragData shadelab_FragData\n");
  for (const char* line : {"#version 330", "#version 300 es"}) {
    write("new.frag", std::string(line) + "\nvoid main() { gl_FragColor = vec4(1.0); }\n");
    auto src = load("new.frag");
    ASSERT_TRUE(src);
    EXPECT_EQ(stagePrelude(*src, ShaderStage::Fragment), "") << line;
  }
}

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

}  // namespace
}  // namespace shadelab
