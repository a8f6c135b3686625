// `check` (check/check.h): the built-in techniques hold every property, a broken shader fails
// the one its mistake is about with the sentence that names it, and what builds on a failed
// property waits for it. (tests/cli/check_mutants.py runs every student bug through the CLI.)
#include <filesystem>

#include "base/file.h"
#include "check/check.h"
#include "gl/gl_environment.h"
#include "test_support.h"

namespace shadelab {
namespace {

class CheckTest : public test::GlTest {};

const PropertyResult* property(const CheckReport& r, const std::string& name) {
  for (const PropertyResult& p : r.properties)
    if (p.name == name) return &p;
  return nullptr;
}

// Catches a property whose scene the built-in technique itself cannot pass (the two renderers
// disagreeing on it), or one that judges too few pixels to mean anything.
TEST_F(CheckTest, TheBuiltInTechniquesHoldEveryProperty) {
  for (Technique t : {Technique::Diffuse, Technique::Phong, Technique::BlinnPhong,
                      Technique::NormalMap, Technique::EnvironmentMap}) {
    auto report = checkShader({.technique = t}, {.shaderDir = test::shaderDir(), .size = 48});
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_EQ(report->properties.size(), checkPropertyNames(t).size());
    for (const PropertyResult& p : report->properties) {
      EXPECT_EQ(p.status, PropertyStatus::Passed)
          << techniqueName(t) << " " << p.name << ": " << p.mistake << " " << p.where;
      EXPECT_GT(p.compared, 150) << techniqueName(t) << " " << p.name;
    }
  }
}

CheckReport checkDiffuse(const std::string& folder, int size = 48) {
  auto report = checkShader({.technique = Technique::Diffuse,
                             .fragment = folder + "/diffuse.frag",
                             .vertex = folder + "/diffuse.vert"},
                            {.shaderDir = test::shaderDir(), .size = size});
  EXPECT_TRUE(report) << report.error().message;
  return report ? *report : CheckReport{};
}

// Catches the floor's diagnosis losing the exponent: 1/d is named as such, slide 27's printed
// L.length() (the component count) as a constant attenuation; and the properties that build on
// the floor are not judged while it fails.
TEST_F(CheckTest, TheFloorNamesTheFalloffItSees) {
  test::TempDir a, b;
  CheckReport linear = checkDiffuse(
      test::mutateShaders(a.path(), "diffuse.frag", "1.0 / (dist * dist)", "1.0 / dist"));
  const PropertyResult* floor = property(linear, "falloff");
  ASSERT_TRUE(floor);
  EXPECT_EQ(floor->status, PropertyStatus::Failed);
  EXPECT_NE(floor->mistake.find("falls as 1/d, not 1/d^2"), std::string::npos) << floor->mistake;
  EXPECT_NE(floor->where.find("worst at"), std::string::npos) << floor->where;
  const PropertyResult* moved = property(linear, "world-position");
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->status, PropertyStatus::NotJudged);
  EXPECT_EQ(moved->mistake, "not judged until falloff passes");
  EXPECT_FALSE(linear.passed());

  CheckReport printed = checkDiffuse(test::mutateShaders(
      b.path(), "diffuse.frag", "float dist = length(L);", "float dist = L.length();"));
  floor = property(printed, "falloff");
  ASSERT_TRUE(floor);
  EXPECT_EQ(floor->status, PropertyStatus::Failed);
  EXPECT_NE(floor->mistake.find("does not fall with distance"), std::string::npos)
      << floor->mistake;
  EXPECT_NE(floor->mistake.find("L.length()"), std::string::npos) << floor->mistake;
}

// Catches a property judging the wrong thing: a normal left in model space passes the floor
// (whose model and world are the same) and fails the rotated plane, with its own sentence.
TEST_F(CheckTest, ANormalInModelSpaceFailsTheRotatedPlaneAlone) {
  test::TempDir dir;
  CheckReport r = checkDiffuse(test::mutateShaders(dir.path(), "diffuse.vert",
                                                   "normal = vec4(normalToWorld * vNormal, 0.0);",
                                                   "normal = vec4(vNormal, 0.0);"));
  ASSERT_TRUE(property(r, "falloff") && property(r, "world-normal"));
  EXPECT_EQ(property(r, "falloff")->status, PropertyStatus::Passed);
  EXPECT_EQ(property(r, "world-position")->status, PropertyStatus::Passed);
  const PropertyResult* rotated = property(r, "world-normal");
  EXPECT_EQ(rotated->status, PropertyStatus::Failed);
  EXPECT_NE(rotated->mistake.find("not carried into world space"), std::string::npos);
  EXPECT_GT(rotated->off, rotated->compared / 2);
}

// Catches a shader that does not compile being judged (or crashing) instead of being an error.
TEST_F(CheckTest, AShaderThatDoesNotCompileIsAnError) {
  test::TempDir dir;
  ASSERT_TRUE(
      writeFileAtomic(dir.path("broken.frag"),
                      std::string("#version 330 core\nout vec4 c;\nvoid main() { c = ; }\n")));
  auto report = checkShader({.technique = Technique::Phong, .fragment = dir.path("broken.frag")},
                            {.shaderDir = test::shaderDir(), .size = 32});
  ASSERT_FALSE(report);
  EXPECT_NE(report.error().message.find("broken.frag:3"), std::string::npos)
      << report.error().message;
}

}  // namespace
}  // namespace shadelab
