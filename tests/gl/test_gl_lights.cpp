// Spot and directional lights against their formula, pixel by pixel, in both renderers and
// through both shaders that light (diffuse.frag's slide-27 code and lights.glsl's phong): a gray
// floor seen from above, each pixel's floor point lit by E = I max(0, N.L) / d^2 * cone (spot)
// or E = I N.L (directional). Mutants of the shaders must fail the same check.
#include <cmath>
#include <sstream>

#include <glm/matrix.hpp>

#include "base/color.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr float kAlbedo = 0.6f;

Light spot() {
  return {.position = {0.5f, 5.0f, -0.5f},
          .color = {10.0f, 10.0f, 8.0f},
          .specular = glm::vec3(0.0f),
          .type = LightType::Spot,
          .direction = {0.3f, -1.0f, 0.2f},
          .angle = 0.45f,
          .softness = 0.4f};
}

Light sun() {
  return {.color = {0.7f, 0.6f, 0.5f},
          .specular = glm::vec3(0.0f),
          .type = LightType::Directional,
          .direction = {0.5f, -1.0f, 0.7f}};
}

Scene floorScene(const Light& light, Technique technique) {
  Scene scene;
  scene.camera = {.eye = {0.0f, 9.0f, 6.0f}, .target = {0.0f, 0.0f, 0.0f}};
  scene.lights = {light};
  int mesh = scene.addMesh(createPlane({.halfSize = 12.0f}));
  int material = scene.addMaterial({.technique = technique, .color = glm::vec3(kAlbedo)});
  scene.root.add({.name = "floor", .mesh = mesh, .material = material});
  return scene;
}

// The formula, written here on its own (not the renderers' lightIncidence).
float expectedIrradiance(const Light& l, glm::vec3 p, int channel) {
  if (l.type == LightType::Directional) {
    glm::vec3 L = -glm::normalize(l.direction);
    return kAlbedo * l.color[channel] * std::max(0.0f, L.y);
  }
  glm::vec3 toLight = l.position - p;
  float d = glm::length(toLight);
  float cosTheta = std::max(0.0f, toLight.y / d);
  float c = glm::dot(-toLight / d, glm::normalize(l.direction));
  float outer = std::cos(l.angle), inner = std::cos(l.angle * (1.0f - l.softness));
  float x = std::clamp((c - outer) / (inner - outer), 0.0f, 1.0f);
  return kAlbedo * l.color[channel] * cosTheta / (d * d) * x * x * (3.0f - 2.0f * x);
}

struct Check {
  int checked = 0, dark = 0, lit = 0;
  std::vector<std::string> failures;
};

// Every 3rd pixel's floor point; the tolerance is one code value plus how much the formula
// changes across the pixel (the tracer's sample lies anywhere in it).
Check checkFloor(const Image8& image, const Scene& scene) {
  Check check;
  const Light& l = scene.lights[0];
  glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(kWidth) / kHeight) * scene.camera.view());
  auto floorAt = [&](float x, float y) {  // x, y in pixels from the top left
    glm::vec2 ndc(x / kWidth * 2.0f - 1.0f, 1.0f - y / kHeight * 2.0f);
    glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    glm::vec3 origin = glm::vec3(a) / a.w, dir = glm::normalize(glm::vec3(b) / b.w - origin);
    return origin + dir * (-origin.y / dir.y);
  };
  for (int py = 1; py < kHeight; py += 3)
    for (int px = 1; px < kWidth; px += 3) {
      glm::vec3 hit = floorAt(float(px) + 0.5f, float(py) + 0.5f);
      if (std::abs(hit.x) > 11.0f || std::abs(hit.z) > 11.0f) continue;
      ++check.checked;
      for (int c = 0; c < 3; ++c) {
        int want = linearToSrgb8(expectedIrradiance(l, hit, c)), lo = want, hi = want;
        for (float cy : {0.0f, 1.0f})
          for (float cx : {0.0f, 1.0f}) {
            int corner =
                linearToSrgb8(expectedIrradiance(l, floorAt(float(px) + cx, float(py) + cy), c));
            lo = std::min(lo, corner), hi = std::max(hi, corner);
          }
        int got = image.at(px, py)[c];
        if (c == 0) check.dark += want == 0, check.lit += want > 60;
        if (got < lo - 1 || got > hi + 1) {
          std::ostringstream s;
          s << "floor (" << hit.x << ", " << hit.z << ") pixel (" << px << ", " << py
            << ") channel " << c << ": got " << got << ", the formula gives " << want << " (" << lo
            << " to " << hi << " across the pixel)";
          check.failures.push_back(s.str());
        }
      }
    }
  return check;
}

Check rasterCheck(const Light& light, Technique technique, const std::string& shaderDir) {
  Scene scene = floorScene(light, technique);
  auto image = test::renderScene(
      scene, {.shaderDir = shaderDir, .width = kWidth, .height = kHeight, .msaa = 1});
  if (!image) return {.failures = {image.error().message}};
  return checkFloor(*image, scene);
}

void expectPasses(const Check& check, const std::string& what) {
  EXPECT_GE(check.checked, 1000) << what;
  for (size_t i = 0; i < std::min<size_t>(check.failures.size(), 5); ++i)
    ADD_FAILURE() << what << ": " << check.failures[i];
  EXPECT_TRUE(check.failures.empty()) << what << ": " << check.failures.size() << " values off";
}

class LightsTest : public test::GlTest {};

// Catches a spot cone inverted, taken of the angle instead of its cosine, looked up with -L
// reversed, a wrong falloff: the floor against the cone's formula, in diffuse, phong and the
// tracer.
TEST_F(LightsTest, SpotConeOnTheFloorInBothShadersAndTheTracer) {
  for (Technique t : {Technique::Diffuse, Technique::Phong}) {
    Check check = rasterCheck(spot(), t, test::shaderDir());
    expectPasses(check, std::string(techniqueName(t)) + " spot");
    EXPECT_GT(check.dark, 100) << "outside the cone must be in view";
    EXPECT_GT(check.lit, 50) << "inside the cone must be in view";
  }
  Scene scene = floorScene(spot(), Technique::Phong);
  auto traced = traceScene(scene, {.width = kWidth, .height = kHeight, .spp = 1});
  ASSERT_TRUE(traced) << traced.error().message;
  expectPasses(checkFloor(traced->image, scene), "traced spot");
}

// Catches a sun attenuated by 1/d^2 or pointing the wrong way.
TEST_F(LightsTest, DirectionalLightHasNoFalloff) {
  for (Technique t : {Technique::Diffuse, Technique::Phong})
    expectPasses(rasterCheck(sun(), t, test::shaderDir()),
                 std::string(techniqueName(t)) + " directional");
  Scene scene = floorScene(sun(), Technique::Phong);
  auto traced = traceScene(scene, {.width = kWidth, .height = kHeight, .spp = 1});
  ASSERT_TRUE(traced) << traced.error().message;
  expectPasses(checkFloor(traced->image, scene), "traced directional");
}

// A hard-edged spot (softness 0) is a step at the outer angle (smoothstep cannot take equal
// edges: the shader steps itself).
// Catches a hard spot (inner = outer) that is not a step at the outer angle.
TEST_F(LightsTest, HardSpotIsAStep) {
  Light hard = spot();
  hard.softness = 0.0f;
  Check check = rasterCheck(hard, Technique::Phong, test::shaderDir());
  expectPasses(check, "hard spot");
  EXPECT_GT(check.dark, 100);
  EXPECT_GT(check.lit, 50);
}

// The bugs the check is for, each in a copy of the shaders: it must fail every one.
class LightMutantTest : public test::GlTest {
 protected:
  int failures(const std::string& file, const std::string& from, const std::string& to,
               const Light& light, Technique t) {
    test::TempDir dir;
    Check check = rasterCheck(light, t, test::mutateShaders(dir.path(), file, from, to));
    return int(check.failures.size());
  }
};

// Shows the cone check sees an inverted cone.
TEST_F(LightMutantTest, InvertedConeFails) {
  EXPECT_GE(failures("common/lights.glsl", "smoothstep(outer, inner, c)",
                     "1.0 - smoothstep(outer, inner, c)", spot(), Technique::Phong),
            300);
}

// Shows the cone check sees the angle compared with cosines.
TEST_F(LightMutantTest, ConeOfTheAngleNotItsCosineFails) {
  EXPECT_GE(
      failures("common/lights.glsl", "float c = dot(fromLight, lights[i].direction);",
               "float c = acos(dot(fromLight, lights[i].direction));", spot(), Technique::Diffuse),
      300);
}

// Shows the sun check sees L = +direction.
TEST_F(LightMutantTest, SunPointingTheWrongWayFails) {
  EXPECT_GE(failures("common/lights.glsl", "L = -lights[i].direction;", "L = lights[i].direction;",
                     sun(), Technique::Phong),
            1000);
}

// Shows the sun check sees a 1/d^2 falloff.
TEST_F(LightMutantTest, SunWithInverseSquareFalloffFails) {
  EXPECT_GE(failures("diffuse.frag", "attenuation = 1.0;\n", "attenuation /= 1.0 + dist * dist;\n",
                     sun(), Technique::Diffuse),
            1000);
}

}  // namespace
}  // namespace shadelab
