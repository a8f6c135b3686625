// BRDF Explorer's analytic .brdf files (base/brdf_file.h): read as that tool reads them, and
// what it would take silently wrong is one line naming the file and line.
#include <gtest/gtest.h>

#include "base/brdf_file.h"
#include "base/shader_params.h"
#include "test_support.h"

namespace shadelab {
namespace {

// Catches a parameter read in the wrong order or type (a range taken for the default, a color
// for a float), a shader whose lines no longer match the file's (a compile error would name the
// wrong line), and a '#' line passed to GLSL as a preprocessor line, where the tool drops it.
TEST(BrdfFile, ParametersAndShaderAreReadAsBrdfExplorerReadsThem) {
  auto f = loadBrdfFile(test::sourcePath("tests/data/brdf/lambert.brdf"));
  ASSERT_TRUE(f) << f.error().message;
  ASSERT_EQ(f->parameters.size(), 3u);
  const BrdfParameter &r = f->parameters[0], &tint = f->parameters[1], &clamp = f->parameters[2];
  EXPECT_EQ(r.type, BrdfParameter::Type::Float);
  EXPECT_EQ(r.name, "reflectance");
  EXPECT_EQ(r.min, 0.0f);
  EXPECT_EQ(r.max, 1.0f);
  EXPECT_EQ(r.value.x, 1.0f);
  EXPECT_EQ(r.line, 6);
  EXPECT_EQ(tint.type, BrdfParameter::Type::Color);
  EXPECT_EQ(tint.value, glm::vec3(1.0f));
  EXPECT_EQ(clamp.type, BrdfParameter::Type::Bool);
  EXPECT_EQ(clamp.value.x, 1.0f);
  // Its parameters as the lab's annotated uniforms, each at its line (Params of their names).
  EXPECT_NE(brdfAnnotations(*f).find(
                "\n\n\n\n\nuniform float shadelab_brdf_reflectance;  // param 1 [0, 1]\n"
                "uniform vec3 shadelab_brdf_tint;  // color 1,1,1 [0, 1]\n"
                "uniform bool shadelab_brdf_clampBelow;  // param true\n"),
            std::string::npos)
      << brdfAnnotations(*f);
  auto params = annotatedUniforms(brdfAnnotations(*f), "lambert.brdf");
  ASSERT_TRUE(params) << params.error().message;
  ASSERT_EQ(params->size(), 3u);
  EXPECT_EQ((*params)[0].param.name, "reflectance");
  EXPECT_EQ((*params)[0].uniform, "shadelab_brdf_reflectance");
  // Line k of the shader is line shaderLine + k - 1 of the file.
  EXPECT_EQ(f->shaderLine, 12);
  std::vector<std::string> lines;
  for (size_t at = 0; at < f->shader.size();) {
    size_t end = f->shader.find('\n', at);
    lines.push_back(f->shader.substr(at, end - at));
    at = end + 1;
  }
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[0], "const float PI = 3.14159265358979323846;");
  EXPECT_EQ(lines[2], "vec3 BRDF( vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y )");
  EXPECT_EQ(lines[7], "}");
  EXPECT_TRUE(f->warnings.empty());

  const char* withHash =
      "analytic\n::begin shader\n#define K 2.0\nvec3 BRDF(vec3 L, vec3 V, "
      "vec3 N, vec3 X, vec3 Y) { return vec3(K); }\n::end shader\n";
  auto h = parseBrdfFile(withHash, "hash.brdf");
  ASSERT_TRUE(h) << h.error().message;
  EXPECT_EQ(h->shader.find("#define"), std::string::npos);
  ASSERT_EQ(h->warnings.size(), 1u);
  EXPECT_EQ(h->warnings[0].rfind("hash.brdf:3: ", 0), 0u) << h->warnings[0];
  EXPECT_EQ(h->shader.substr(0, 1), "\n") << "the skipped line keeps its place";
}

// Catches a bad file taken silently (BRDF Explorer reads a missing default as garbage and an
// unknown section as nothing) or a message that names neither the file nor the line.
TEST(BrdfFile, BadFilesAreOneLineNamingTheFileAndLine) {
  const std::string shader =
      "::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(1); }\n"
      "::end shader\n";
  struct Case {
    std::string text, where, what;
  };
  const Case cases[] = {
      {"analytic\n::begin parameters\nfloat m 0 1\n::end parameters\n" + shader,
       "bad.brdf:3:", "has no DEFAULT"},
      {"analytic\n::begin parameters\nint m 0 1 0\n::end parameters\n" + shader,
       "bad.brdf:3:", "unknown parameter type 'int'"},
      {"analytic\n::begin parameters\nfloat m 0 x 1\n::end parameters\n" + shader,
       "bad.brdf:3:", "expected a number"},
      {"analytic\n::begin parameters\nfloat m 0 1 0\n" + shader,
       "bad.brdf:4:", "inside 'parameters' (line 2)"},
      {"analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return "
       "vec3(1); }\n",
       "bad.brdf:2:", "::begin shader has no ::end shader"},
      {"analytic\n::begin shader\nfloat f(vec3 L) { return 1.0; }\n// vec3 BRDF(\n::end shader\n",
       "bad.brdf:2:", "defines no vec3 BRDF"},
      {"analytic\n::begin parameters\n::end shader\n" + shader,
       "bad.brdf:3:", "expected ::end parameters"},
      {"analytic\n# nothing\n", "bad.brdf:", "no '::begin shader' section"},
      {"measured\n" + shader, "bad.brdf:1:", "expected 'analytic'"},
      {"", "bad.brdf:1:", "expected 'analytic'"},
      {"analytic\n::begin parameters\nbool on maybe\n::end parameters\n" + shader,
       "bad.brdf:3:", "expected a number"},
      {"analytic\n::begin parameters\nfloat m 0 1 0\nfloat m 0 1 0\n::end parameters\n" + shader,
       "bad.brdf:4:", "again (line 3)"},
  };
  for (const Case& c : cases) {
    auto f = parseBrdfFile(c.text, "bad.brdf");
    ASSERT_FALSE(f) << c.text;
    const std::string& m = f.error().message;
    EXPECT_EQ(m.rfind(c.where, 0), 0u) << m;
    EXPECT_NE(m.find(c.what), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace shadelab
