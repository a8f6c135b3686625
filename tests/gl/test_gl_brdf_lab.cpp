// The BRDF lab through the driver (explain/brdf_eval.h): a brdf's values are its shader's, run on
// one record a direction pair, so the albedo, the properties and the plots hold for the GLSL a
// student wrote, and each of a student's one-line mistakes fails its own property.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "base/file.h"
#include "explain/brdf_eval.h"
#include "explain/brdf_plots.h"
#include "explain/brdf_report.h"
#include "explain/brdf_views.h"
#include "gl/gl_environment.h"
#include "test_support.h"

namespace shadelab {
namespace {

class BrdfLabTest : public test::GlTest {};

// Few angles and directions: the properties' teeth, not the full measurement.
const BrdfAnalysisDesc kQuick{.albedoAngles = {0.0f, 45.0f, 85.0f}, .directions = 96};

Result<BrdfPhysics> measure(const std::string& file, const std::vector<std::string>& sets = {},
                            const BrdfAnalysisDesc& desc = kQuick) {
  auto subject = openBrdf(file, sets, test::shaderDir());
  if (!subject) return subject.error();
  return analyzeBrdf(subject->evaluator->function(), desc);
}

PropertyStatus status(const BrdfPhysics& p, const std::string& name) {
  for (const PropertyResult& r : brdfProperties(p))
    if (r.name == name) return r.status;
  ADD_FAILURE() << "no property " << name;
  return PropertyStatus::NotJudged;
}

// The failing properties' names, in order.
std::vector<std::string> failed(const BrdfPhysics& p) {
  std::vector<std::string> names;
  for (const PropertyResult& r : brdfProperties(p))
    if (r.status == PropertyStatus::Failed) names.push_back(r.name);
  return names;
}

// Catches f_r in other units than the lecture's, the cosine doubled or dropped by the .brdf
// wrapper, or a parameter that does not reach the driver: BRDF Explorer's Lambert has albedo
// reflectance * tint in each channel at every angle, to 0.5 %.
TEST_F(BrdfLabTest, ABrdfFilesLambertHasItsReflectanceAsAlbedo) {
  auto p = measure(test::sourcePath("tests/data/brdf/lambert.brdf"),
                   {"reflectance=0.7", "tint=1,0.5,0.25"});
  ASSERT_TRUE(p) << p.error().message;
  for (const AlbedoAngle& a : p->albedo) {
    EXPECT_TRUE(a.converged) << a.theta;
    EXPECT_NEAR(a.rgb.x / 0.7f, 1.0f, 0.005f) << a.theta;
    EXPECT_NEAR(a.rgb.y / 0.35f, 1.0f, 0.005f) << a.theta;
    EXPECT_NEAR(a.rgb.z / 0.175f, 1.0f, 0.005f) << a.theta;
  }
  EXPECT_TRUE(failed(*p).empty());
}

// Catches a lobe evaluated at other directions than the ones asked for (V and L swapped, the
// frame's axes crossed): the normalized Blinn-Phong's albedo at normal incidence is its closed
// form, (n + 2) [2 c^(n+4) / (n+4) - c^(n+2) / (n+2)] from c = 1/sqrt 2 to 1
// (tests/unit/test_brdf_analysis.cpp derives it).
TEST_F(BrdfLabTest, ABrdfFilesBlinnPhongHasItsClosedFormAlbedo) {
  const double n = 50.0;
  auto primitive = [n](double c) {
    return 2.0 * std::pow(c, n + 4) / (n + 4) - std::pow(c, n + 2) / (n + 2);
  };
  double expected = (n + 2) * (primitive(1.0) - primitive(1.0 / std::sqrt(2.0)));
  auto p = measure(test::sourcePath("tests/data/brdf/blinnphong.brdf"), {"n=50"},
                   {.albedoAngles = {0.0f}, .directions = 16});
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_NEAR(p->albedo[0].rgb.x / expected, 1.0, 0.005);
}

// Catches the .brdf wrapper's convention drifting from the entry point's (a pi, a cosine): the
// same GGX written both ways (examples/ggx.brdf, examples/ggx.frag) has the same albedo.
TEST_F(BrdfLabTest, TheSameBrdfAsAFileAndOnTheEntryPointAgree) {
  auto file = measure(test::sourcePath("examples/ggx.brdf"), {"base=1,0.5,0.25", "roughness=0.2"});
  auto frag = measure(test::sourcePath("examples/ggx.frag"),
                      {"material.color=1,0.5,0.25", "roughness=0.2"});
  ASSERT_TRUE(file && frag) << (file ? frag.error().message : file.error().message);
  for (size_t i = 0; i < file->albedo.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(file->albedo[i].rgb[c], frag->albedo[i].rgb[c], 1e-4f) << file->albedo[i].theta;
  EXPECT_LT(file->albedo[0].rgb.z, file->albedo[0].rgb.x - 0.1f);  // the color reached the file
}

// A student's one-line mistakes in an entry-point brdf, each failing its own property: the
// correct file holds all five. (The half vector's sign slip is NaN at L = V and turns the
// Fresnel factor negative elsewhere; masked by a max(), its NaN would not show. Without the
// horizon's guard, L = -V reaches normalize(L + V) = normalize(vec3(0)).)
TEST_F(BrdfLabTest, EachMistakeFailsItsOwnProperty) {
  const std::string source =
      readTextFile(test::sourcePath("tests/data/brdf/physical.frag")).value();
  struct Mistake {
    const char *from, *to;
    std::vector<std::string> properties;
  };
  const Mistake mistakes[] = {
      {"return ((1.0 - ks) * back * s.albedo + ks * lobe) * NL * l.color;",
       "return ((1.0 - ks) * back * s.albedo * NL + ks * lobe) * l.color;",
       {"reciprocal"}},
      {"max(dot(l.L, s.view), 0.0)", "dot(l.L, s.view)", {"non-negative"}},
      {"normalize(l.L + s.view)", "normalize(l.L - s.view)", {"finite", "non-negative"}},
      {"if (NL <= 0.0 || NV <= 0.0) return vec3(0.0);", "", {"finite", "horizon"}},
      {"(n + 2.0) / 2.0", "(n + 2.0)", {"energy"}}};
  test::TempDir dir;
  dir.write("physical.frag", source);
  auto good = measure(dir.path("physical.frag"));
  ASSERT_TRUE(good) << good.error().message;
  EXPECT_TRUE(failed(*good).empty()) << failed(*good).front();
  for (const Mistake& m : mistakes) {
    std::string text = source;
    size_t at = text.find(m.from);
    ASSERT_NE(at, std::string::npos) << m.from;
    text.replace(at, std::string(m.from).size(), m.to);
    dir.write("mistake.frag", text);
    auto p = measure(dir.path("mistake.frag"));
    ASSERT_TRUE(p) << p.error().message;
    EXPECT_EQ(failed(*p), m.properties) << m.to;
  }
}

// The mistakes' pairs are where they are: L = V for normalize(L - V), V below the horizon for
// a brdf that does not look at V, the pair and its swap differing for the one-sided cosine.
TEST_F(BrdfLabTest, EachPropertyNamesItsWorstPair) {
  const std::string source =
      readTextFile(test::sourcePath("tests/data/brdf/physical.frag")).value();
  test::TempDir dir;
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string text = source;
    text.replace(text.find(from), from.size(), to);
    dir.write("variant.frag", text);
    return measure(dir.path("variant.frag"));
  };
  auto nan = variant("normalize(l.L + s.view)", "normalize(l.L - s.view)");
  ASSERT_TRUE(nan) << nan.error().message;
  ASSERT_TRUE(nan->firstNonfinite.found);
  EXPECT_EQ(nan->firstNonfinite.at.L, nan->firstNonfinite.at.V);
  auto below =
      variant("if (NL <= 0.0 || NV <= 0.0) return vec3(0.0);", "if (NL <= 0.0) return vec3(0.0);");
  ASSERT_TRUE(below) << below.error().message;
  EXPECT_EQ(status(*below, "horizon"), PropertyStatus::Failed);
  EXPECT_LT(below->horizon.at.V.z, 0.0f);
  EXPECT_GT(below->horizon.at.L.z, 0.0f);
}

// Catches a polar plot or slice drawn from the wrong directions: Blinn-Phong's peak for light at
// 30 degrees is in the mirror direction (V at +30 in the plot), its slice is brightest at
// theta_h = 0, and its 3D lobe points along the mirror direction of L at 45 degrees.
TEST_F(BrdfLabTest, ThePlotsPeakWhereTheLobeIs) {
  auto subject =
      openBrdf(test::sourcePath("tests/data/brdf/blinnphong.brdf"), {"n=200"}, test::shaderDir());
  ASSERT_TRUE(subject) << subject.error().message;
  auto data = measurePlots(subject->evaluator->function());
  ASSERT_TRUE(data) << data.error().message;
  auto argmax = [](const std::vector<glm::vec3>& v) {
    return int(std::max_element(v.begin(), v.end(),
                                [](const glm::vec3& a, const glm::vec3& b) {
                                  return luminance(a) < luminance(b);
                                }) -
               v.begin());
  };
  EXPECT_EQ(argmax(data->polar[1]), 90 + 30);
  EXPECT_EQ(argmax(data->slice) % kSliceSize, 0);
  glm::vec3 peak = lobeMesh(*data).positions[size_t(argmax(data->lobe))];
  glm::vec3 mirror = directionAt(kLobeIncidence, 0.0f);
  EXPECT_GT(glm::dot(glm::normalize(peak), mirror), 0.99f);
}

// Bad input: a shader without a brdf (not on the surface entry point), and no file at all.
TEST_F(BrdfLabTest, AShaderWithoutABrdfIsOneLine) {
  auto plain = openBrdf(test::shaderDir() + "/diffuse.frag", {}, test::shaderDir());
  ASSERT_FALSE(plain);
  EXPECT_NE(plain.error().message.find("not on the surface entry point"), std::string::npos)
      << plain.error().message;
  auto none = openBrdf("no-such.brdf", {}, test::shaderDir());
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("no-such.brdf: no such file"), std::string::npos);
}

// check --as brdf's plumbing: the entry point's falloff, spot cone, directional light and shadow
// around the student's brdf, the raster against the tracer running the same shader on its hits.
// The shipped entry point holds all four; a copy of the lab's shaders with one line of its
// light or shadow code broken (tests/mutants/shader_bugs.json's) fails the property it is about.
TEST_F(BrdfLabTest, TheEntryPointsPlumbingAroundABrdfIsJudged) {
  const std::string file = test::sourcePath("tests/data/brdf/physical.frag");
  auto statuses = [&](const std::string& shaderDir) {
    auto r = checkShader({.technique = Technique::Custom, .fragment = file, .brdf = true},
                         {.shaderDir = shaderDir, .size = 48});
    std::string out;
    if (!r) return "error: " + r.error().message;
    for (const PropertyResult& p : r->properties) out += p.name + ":" + statusName(p.status) + " ";
    return out;
  };
  EXPECT_EQ(statuses(test::shaderDir()),
            "falloff:passed spot:passed directional:passed shadow:passed ");
  struct Bug {
    const char *file, *from, *to, *fails;
  };
  const Bug bugs[] = {
      {"common/lights.glsl", "d2 = dist * dist;", "d2 = dist;", "falloff:failed"},
      {"common/lights.glsl", "spotCone(i, -L)", "spotCone(i, L)", "spot:failed"},
      {"common/lights.glsl", "L = -lights[i].direction;", "L = lights[i].direction;",
       "directional:failed"},
      {"common/shadows.glsl", "return sum / (taps * taps);", "return 1.0;", "shadow:failed"}};
  for (const Bug& b : bugs) {
    test::TempDir dir;
    std::filesystem::copy(test::shaderDir(), dir.path("shaders"),
                          std::filesystem::copy_options::recursive);
    std::string path = dir.path("shaders/" + std::string(b.file));
    std::string text = readTextFile(path).value();
    ASSERT_NE(text.find(b.from), std::string::npos) << b.from;
    text.replace(text.find(b.from), std::string(b.from).size(), b.to);
    dir.write("shaders/" + std::string(b.file), text);
    std::string got = statuses(dir.path("shaders"));
    EXPECT_NE(got.find(b.fails), std::string::npos) << b.to << ": " << got;
  }
}

}  // namespace
}  // namespace shadelab
