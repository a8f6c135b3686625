// Shadow maps against the geometry: a unit box standing on a floor, seen from above and lit by
// a directional light, a spot and a point light in turn. Where the box's shadow lies is computed
// here by casting a ray from each floor point toward the light; every pixel farther than 2 px
// from that shadow's edge must be dark inside it and lit as the formula says outside, in the
// rasterizer and in the tracer. The box stands on the floor, so the shadow must reach its base:
// a contact gap (peter-panning) wider than 2 px (0.14 units here) fails. A lit plane under
// grazing light must show no acne: shadows on, it is the same picture as shadows off.
#include <cmath>
#include <optional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "demo_support.h"
#include "gl/gl_environment.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

constexpr int kSize = 200;
constexpr float kAlbedo = 0.6f;
const glm::vec3 kBoxMin(-0.5f, 0.0f, -0.5f), kBoxMax(0.5f, 1.0f, 0.5f);

Light sun() {
  return {.color = glm::vec3(1.0f),
          .specular = glm::vec3(0.0f),
          .type = LightType::Directional,
          .direction = {1.0f, -0.7f, 0.5f}};
}
Light spotLight() {
  return {.position = {3.0f, 3.5f, 2.0f},
          .color = glm::vec3(30.0f),
          .specular = glm::vec3(0.0f),
          .type = LightType::Spot,
          .direction = {-3.0f, -3.5f, -2.0f},
          .angle = 0.9f,
          .softness = 0.1f};
}
Light pointLight() {
  return {.position = {-3.0f, 3.0f, 2.0f}, .color = glm::vec3(25.0f), .specular = glm::vec3(0.0f)};
}

Scene boxScene(const Light& light, bool box = true) {
  Scene scene;
  scene.camera = {
      .eye = {0.0f, 10.0f, 0.0f}, .target = {0.0f, 0.0f, 0.0f}, .up = {0.0f, 0.0f, -1.0f}};
  scene.lights = {light};
  scene.shadows = true;
  int material = scene.addMaterial({.technique = Technique::Phong, .color = glm::vec3(kAlbedo)});
  scene.root.add({.name = "floor",
                  .mesh = scene.addMesh(createPlane({.halfSize = 8.0f})),
                  .material = material});
  if (box)
    scene.root.add({.name = "box",
                    .local = glm::translate(glm::mat4(1.0f), {0.0f, 0.5f, 0.0f}),
                    .mesh = scene.addMesh(createCube({.halfSize = 0.5f})),
                    .material = material});
  return scene;
}

// The ray's entry into the box, if it enters it between tMin and tMax.
bool hitsBox(glm::vec3 origin, glm::vec3 dir, float tMin, float tMax) {
  for (int a = 0; a < 3; ++a) {
    float inv = 1.0f / dir[a];
    float t0 = (kBoxMin[a] - origin[a]) * inv, t1 = (kBoxMax[a] - origin[a]) * inv;
    if (inv < 0.0f) std::swap(t0, t1);
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
    if (tMax < tMin) return false;
  }
  return true;
}

struct Geometry {
  glm::mat4 inverse;
  std::optional<glm::vec3> floorAt(float x, float y) const {  // pixels from the top left
    glm::vec2 ndc(x / kSize * 2.0f - 1.0f, 1.0f - y / kSize * 2.0f);
    glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    glm::vec3 origin = glm::vec3(a) / a.w, dir = glm::normalize(glm::vec3(b) / b.w - origin);
    float t = -origin.y / dir.y;
    if (hitsBox(origin, dir, 0.0f, t - 1e-4f)) return std::nullopt;  // the box, not the floor
    return origin + dir * t;
  }
};

bool inShadow(const Light& l, glm::vec3 p) {
  if (l.type == LightType::Directional)
    return hitsBox(p, -glm::normalize(l.direction), 1e-4f, 1e9f);
  glm::vec3 to = l.position - p;
  return hitsBox(p, to, 1e-4f, 1.0f);
}

float litValue(const Light& l, glm::vec3 p) {  // the floor's irradiance times albedo, unshadowed
  LightIncidence in = lightIncidence(l, p);
  return kAlbedo * l.color.x * std::max(0.0f, in.toLight.y) * in.falloff;
}

struct Check {
  int shadowed = 0, lit = 0;
  std::vector<std::string> failures;
};

Check checkShadow(const Image8& image, const Scene& scene) {
  Check check;
  const Light& l = scene.lights[0];
  Geometry g{glm::inverse(scene.camera.projection(1.0f) * scene.camera.view())};
  for (int py = 2; py < kSize - 2; ++py)
    for (int px = 2; px < kSize - 2; ++px) {
      auto centre = g.floorAt(px + 0.5f, py + 0.5f);
      if (!centre) continue;
      bool shadow = inShadow(l, *centre), clear = true;
      for (int dy = -2; dy <= 2 && clear; dy += 2)
        for (int dx = -2; dx <= 2 && clear; dx += 2) {
          auto near = g.floorAt(px + 0.5f + float(dx), py + 0.5f + float(dy));
          clear = near && inShadow(l, *near) == shadow;
        }
      if (!clear) continue;  // within 2 px of the shadow's edge (or of the box)
      int got = image.at(px, py)[0];
      int want = shadow ? 0 : linearToSrgb8(litValue(l, *centre)), lo = want, hi = want;
      for (float cy : {0.0f, 1.0f})  // how much the lit value changes across the pixel
        for (float cx : {0.0f, 1.0f})
          if (auto corner = g.floorAt(px + cx, py + cy); corner && !shadow) {
            lo = std::min(lo, int(linearToSrgb8(litValue(l, *corner))));
            hi = std::max(hi, int(linearToSrgb8(litValue(l, *corner))));
          }
      (shadow ? check.shadowed : check.lit)++;
      if (got < lo - 2 || got > hi + 2) {
        std::ostringstream s;
        s << "floor (" << centre->x << ", " << centre->z << ") pixel (" << px << ", " << py
          << "): got " << got << ", want " << want
          << (shadow ? " (in the box's shadow)" : " (lit)");
        check.failures.push_back(s.str());
      }
    }
  return check;
}

Result<Image8> raster(const Scene& scene, const std::string& shaderDir = test::shaderDir()) {
  return test::renderScene(scene,
                           {.shaderDir = shaderDir, .width = kSize, .height = kSize, .msaa = 1});
}

void expectShadowWhereTheGeometryPutsIt(const Light& light, const std::string& what) {
  Scene scene = boxScene(light);
  auto image = raster(scene);
  ASSERT_TRUE(image) << image.error().message;
  auto traced = traceScene(scene, {.width = kSize, .height = kSize, .spp = 1});
  ASSERT_TRUE(traced) << traced.error().message;
  for (auto [name, picture] : {std::pair{"raster", &*image}, std::pair{"tracer", &traced->image}}) {
    Check check = checkShadow(*picture, scene);
    std::printf("%s %s: %d shadowed and %d lit floor pixels checked\n", what.c_str(), name,
                check.shadowed, check.lit);
    EXPECT_GT(check.shadowed, 100) << what << " " << name << ": the shadow must be in view";
    EXPECT_GT(check.lit, 1000) << what << " " << name;
    for (size_t i = 0; i < std::min<size_t>(check.failures.size(), 4); ++i)
      ADD_FAILURE() << what << " " << name << ": " << check.failures[i];
    EXPECT_TRUE(check.failures.empty()) << what << " " << name << ": " << check.failures.size();
  }
}

class ShadowTest : public test::GlTest {};

TEST_F(ShadowTest, DirectionalShadowWhereTheGeometryPutsIt) {
  expectShadowWhereTheGeometryPutsIt(sun(), "directional");
}
TEST_F(ShadowTest, SpotShadowWhereTheGeometryPutsIt) {
  expectShadowWhereTheGeometryPutsIt(spotLight(), "spot");
}
TEST_F(ShadowTest, PointShadowWhereTheGeometryPutsIt) {
  expectShadowWhereTheGeometryPutsIt(pointLight(), "point");
}

// A plane alone under light 81 degrees from its normal casts nothing on itself.
int acnePixels(const ShadowSettings& settings, const Light& light) {
  Scene lit = boxScene(light, false);
  lit.shadowSettings = settings;
  Scene plain = lit;
  plain.shadows = false;
  auto a = raster(lit), b = raster(plain);
  if (!a || !b) return -1;
  int differ = 0;
  for (size_t i = 0; i < a->pixels.size(); ++i) differ += a->pixels[i] != b->pixels[i];
  return differ;
}

TEST_F(ShadowTest, NoAcneUnderGrazingLight) {
  Light grazing = sun();
  grazing.direction = {1.0f, -0.15f, 0.2f};
  Light low = pointLight();
  low.position = {-7.0f, 1.2f, 0.0f};
  for (const Light& l : {grazing, low}) {
    EXPECT_EQ(acnePixels({}, l), 0) << "with the default bias and normal offset";
    // The test can fail: without bias and offset the plane shadows itself.
    EXPECT_GT(acnePixels({.bias = 0.0f, .normalOffset = 0.0f}, l), kSize * kSize / 50);
  }
}

// Shadows with the mapping broken as a student might: each must fail the geometry check.
class ShadowMutantTest : public test::GlTest {
 protected:
  size_t failures(const Light& light, const std::string& from, const std::string& to) {
    test::TempDir dir;
    Scene scene = boxScene(light);
    auto image = raster(scene, test::mutateShaders(dir.path(), "common/shadows.glsl", from, to));
    if (!image) return 0;
    return checkShadow(*image, scene).failures.size();
  }
};

TEST_F(ShadowMutantTest, TheCamerasMatrixInsteadOfTheLightsFails) {
  EXPECT_GT(
      failures(sun(), "shadowMatrix[layer] * vec4(moved, 1.0)", "viewProj * vec4(moved, 1.0)"),
      50u);
}

TEST_F(ShadowMutantTest, TheOppositeCubeFaceFails) {
  EXPECT_GT(failures(pointLight(), "layer += cubeFace(v);", "layer += cubeFace(-v);"), 50u);
}

TEST_F(ShadowMutantTest, ComparingTheWrongWayFails) {
  EXPECT_GT(failures(spotLight(), "vec4(s.xy + vec2(x, y) * texelStep, float(layer), s.z)",
                     "vec4(s.xy + vec2(x, y) * texelStep, float(layer), 1.0 - s.z)"),
            50u);
}

}  // namespace
}  // namespace shadelab
