// The surface entry point (shaders/common/entry.glsl): a custom shader that writes only a brdf
// gets the spot's cone and the shadow where the geometry puts them, pixel by pixel against the
// formula, in the rasterizer and in the tracer (which shades it as its trace_as technique, and
// with the brdf itself on its hits).
#include <cmath>
#include <cstdio>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "builtin_support.h"
#include "explain/shaded_trace.h"
#include "gl/gl_environment.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr float kAlbedo = 0.6f;
constexpr glm::vec3 kBall{0.3f, 2.0f, 0.2f};  // a ball between the spot and the floor
constexpr float kBallRadius = 0.5f;

// Lambert, and not a word about spots, cones or shadows.
constexpr const char* kLambert = R"(#version 330 core
#include "common/entry.glsl"

vec3 brdf(Surface s, LightSample l) {
  return s.albedo * max(0.0, dot(s.normal, l.L)) * l.color;
}
)";

Light spot() {
  return {.position = {0.0f, 5.0f, 0.0f},
          .color = {10.0f, 10.0f, 8.0f},
          .specular = glm::vec3(0.0f),
          .type = LightType::Spot,
          .direction = {0.15f, -1.0f, 0.1f},
          .angle = 0.45f,
          .softness = 0.4f};
}

Scene spotScene(const std::string& fragment) {
  Scene scene;
  scene.camera = {.eye = {0.0f, 9.0f, 6.0f}, .target = {0.0f, 0.0f, 0.0f}};
  scene.lights = {spot()};
  scene.shadows = true;
  int floor = scene.addMesh(createPlane({.halfSize = 12.0f}));
  int ball = scene.addMesh(createSphere({.radius = kBallRadius}));
  int lambert = scene.addMaterial({.technique = Technique::Custom,
                                   .color = glm::vec3(kAlbedo),
                                   .specular = glm::vec3(0.0f),
                                   .vertexShader = kSurfaceVertexShader,
                                   .fragmentShader = fragment,
                                   .traceAs = Technique::Phong});
  scene.root.add({.name = "floor", .mesh = floor, .material = lambert});
  scene.root.add({.name = "ball",
                  .local = glm::translate(glm::mat4(1.0f), kBall),
                  .mesh = ball,
                  .material = lambert});
  return scene;
}

// The segment from p to q passes within r of the ball's centre.
bool segmentNearBall(glm::vec3 p, glm::vec3 q, float r) {
  glm::vec3 d = q - p;
  float t = std::clamp(glm::dot(kBall - p, d) / glm::dot(d, d), 0.0f, 1.0f);
  return glm::length(p + t * d - kBall) < r;
}

// The spot's irradiance on the floor at p times the albedo, written here on its own.
float expected(glm::vec3 p, int channel) {
  const Light l = spot();
  glm::vec3 toLight = l.position - p;
  float d = glm::length(toLight);
  float c = glm::dot(-toLight / d, glm::normalize(l.direction));
  float outer = std::cos(l.angle), inner = std::cos(l.angle * (1.0f - l.softness));
  float x = std::clamp((c - outer) / (inner - outer), 0.0f, 1.0f);
  return kAlbedo * l.color[channel] * (toLight.y / d) / (d * d) * x * x * (3.0f - 2.0f * x);
}

struct Check {
  int checked = 0, outsideCone = 0, shadowed = 0, lit = 0;
  std::vector<std::string> failures;
};

// Every pixel whose floor point the ball hides from neither the eye nor (at all its corners
// or at none, with a margin) the light: 0 in the shadow, else the formula, within one code value
// plus how much the formula changes across the pixel.
Check checkFloor(const Image8& image, const Scene& scene) {
  Check check;
  glm::vec3 light = spot().position, eye = scene.camera.eye;
  glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(kWidth) / kHeight) * scene.camera.view());
  auto floorAt = [&](float x, float y) {
    glm::vec2 ndc(x / kWidth * 2.0f - 1.0f, 1.0f - y / kHeight * 2.0f);
    glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    glm::vec3 origin = glm::vec3(a) / a.w, dir = glm::normalize(glm::vec3(b) / b.w - origin);
    return origin + dir * (-origin.y / dir.y);
  };
  for (int py = 0; py < kHeight; ++py)
    for (int px = 0; px < kWidth; ++px) {
      glm::vec3 corners[4];
      int inUmbra = 0, nearShadow = 0;
      for (int k = 0; k < 4; ++k) {
        corners[k] = floorAt(float(px + k % 2), float(py + k / 2));
        inUmbra += segmentNearBall(corners[k], light, kBallRadius * 0.85f);
        nearShadow += segmentNearBall(corners[k], light, kBallRadius * 1.15f);
      }
      glm::vec3 hit = floorAt(float(px) + 0.5f, float(py) + 0.5f);
      if (std::abs(hit.x) > 11.0f || std::abs(hit.z) > 11.0f) continue;
      if (segmentNearBall(hit, eye, kBallRadius * 1.1f)) continue;  // the ball itself
      bool shadowed = inUmbra == 4;
      if (!shadowed && nearShadow > 0) continue;  // the penumbra of the filter
      ++check.checked;
      for (int c = 0; c < 3; ++c) {
        int lo = 255, hi = 0;
        for (glm::vec3 p : corners) {
          int v = shadowed ? 0 : linearToSrgb8(expected(p, c));
          lo = std::min(lo, v), hi = std::max(hi, v);
        }
        int got = image.at(px, py)[c];
        if (c == 0) {
          check.shadowed += shadowed;
          check.outsideCone += !shadowed && hi == 0;
          check.lit += !shadowed && lo > 60;
        }
        if (got < lo - 1 || got > hi + 1) {
          std::ostringstream s;
          s << "floor (" << hit.x << ", " << hit.z << ") pixel (" << px << ", " << py
            << ") channel " << c << ": got " << got << ", the formula gives " << lo << " to " << hi
            << (shadowed ? " (in the ball's shadow)" : "");
          check.failures.push_back(s.str());
        }
      }
    }
  return check;
}

void expectPasses(const Check& check, const std::string& what) {
  std::printf("%s: %d pixels checked: %d outside the cone, %d in the shadow, %d lit; %zu off\n",
              what.c_str(), check.checked, check.outsideCone, check.shadowed, check.lit,
              check.failures.size());
  EXPECT_GE(check.checked, 6000) << what;
  EXPECT_GT(check.outsideCone, 1000) << what << ": outside the cone must be in view";
  EXPECT_GT(check.shadowed, 50) << what << ": the ball's shadow must be in view";
  EXPECT_GT(check.lit, 400) << what << ": the lit inside of the cone must be in view";
  for (size_t i = 0; i < std::min<size_t>(check.failures.size(), 5); ++i)
    ADD_FAILURE() << what << ": " << check.failures[i];
  EXPECT_TRUE(check.failures.empty()) << what << ": " << check.failures.size() << " values off";
}

// kLambert written into `dir`: its path.
std::string writeLambert(const test::TempDir& dir) {
  std::string fragment = dir.path("lambert.frag");
  std::FILE* f = std::fopen(fragment.c_str(), "w");
  std::fputs(kLambert, f);
  std::fclose(f);
  return fragment;
}

Check rasterCheck(const std::string& shaderDir) {
  test::TempDir dir;
  Scene scene = spotScene(writeLambert(dir));
  auto image = test::renderScene(
      scene, {.shaderDir = shaderDir, .width = kWidth, .height = kHeight, .msaa = 1});
  if (!image) return {.failures = {image.error().message}};
  return checkFloor(*image, scene);
}

class SurfaceEntryTest : public test::GlTest {};

// Catches an entry point that drops the cone or the shadow, or a custom shader left to loop
// lights as points: a brdf alone is lit by the spot inside its cone and shadowed by the ball,
// and the tracer, shading the material as Phong (trace_as), agrees with the same formula.
TEST_F(SurfaceEntryTest, ACustomBrdfGetsTheSpotsConeAndShadow) {
  expectPasses(rasterCheck(test::shaderDir()), "rasterizer");
  Scene scene = spotScene("lambert.frag");
  auto traced = traceScene(scene, {.width = kWidth, .height = kHeight, .spp = 1});
  ASSERT_TRUE(traced) << traced.error().message;
  expectPasses(checkFloor(traced->image, scene), "tracer");
  // And with the brdf itself run on the tracer's hits (the records pass), without trace_as.
  test::TempDir dir;
  Scene own = spotScene(writeLambert(dir));
  for (Material& m : own.materials) m.traceAs = Technique::Custom;
  auto shaded = traceShaded(own, {.width = kWidth, .height = kHeight, .spp = 1}, test::shaderDir());
  ASSERT_TRUE(shaded) << shaded.error().message;
  EXPECT_GT(shaded->records.records, 0u);
  expectPasses(checkFloor(shaded->image, own), "tracer, the shader's own brdf");
}

// The entry point's light loop broken as a student would: each fails the check above.
TEST_F(SurfaceEntryTest, AnEntryPointWithoutTheConeOrTheShadowFails) {
  const std::string loop = "lit += brdf(s, l) / l.d2 * l.cone * l.visibility;";
  for (const char* broken :
       {"lit += brdf(s, l) / l.d2 * l.visibility;", "lit += brdf(s, l) / l.d2 * l.cone;"}) {
    test::TempDir dir;
    Check c = rasterCheck(test::mutateShaders(dir.path(), "common/entry.glsl", loop, broken));
    std::printf("%s: %zu values off\n", broken, c.failures.size());
    EXPECT_GT(c.failures.size(), 150u) << broken;
  }
}

}  // namespace
}  // namespace shadelab
