// Soft shadows against the geometry: an area light's penumbra as wide as the box's geometry says,
// in both renderers; and the one-line shadow bugs a student makes (the wrong matrix, face,
// comparison or blocker depth) each caught.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <optional>
#include <sstream>
#include "base/color.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/shadow_scenes.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

using namespace shadow_test;

std::vector<Light> areaLights() {
  Light point = {.position = {-2.5f, 2.2f, 1.5f},
                 .color = glm::vec3(20.0f),
                 .specular = glm::vec3(0.0f),
                 .radius = 0.6f};
  Light spot = point;
  spot.type = LightType::Spot;
  spot.direction = -point.position;
  spot.angle = 1.0f;
  spot.softness = 0.1f;
  Light directional = sun();
  directional.radius = 0.15f;
  return {point, spot, directional};
}

float visibleFraction(const Light& l, glm::vec3 p) {
  LightIncidence in = lightIncidence(l, p);
  glm::vec3 axis = in.toLight;
  glm::vec3 t = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  glm::vec3 u = glm::normalize(glm::cross(t, axis)), v = glm::cross(axis, u);
  const int n = 32;  // n x n points, the cells' centres that fall inside the disc
  int inside = 0, visible = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      float a = (float(i) + 0.5f) / n * 2.0f - 1.0f, b = (float(j) + 0.5f) / n * 2.0f - 1.0f;
      if (a * a + b * b > 1.0f) continue;
      ++inside;
      if (l.type == LightType::Directional)
        visible += !hitsBox(p, axis + (u * a + v * b) * std::tan(l.radius), 1e-4f, 1e9f);
      else
        visible += !hitsBox(p, l.position + (u * a + v * b) * l.radius - p, 1e-4f, 1.0f);
    }
  return float(visible) / float(inside);
}

struct Penumbra {
  int pixels = 0;          // where the geometry's visibility is 0.1 to 0.9
  int drawn = 0;           // where the renderer's is
  double meanError = 0.0;  // |drawn - geometry| over the pixels where either is 0.02 to 0.98
  int compared = 0;
};

Penumbra measurePenumbra(const Image8& image, const Scene& scene) {
  Penumbra p;
  const Light& l = scene.lights[0];
  Geometry g{glm::inverse(scene.camera.projection(1.0f) * scene.camera.view())};
  double error = 0.0;
  for (int py = 0; py < kSize; ++py)
    for (int px = 0; px < kSize; ++px) {
      auto floor = g.floorAt(px + 0.5f, py + 0.5f);
      if (!floor) continue;
      float lit = litValue(l, *floor);
      if (lit < 0.05f || lit > 0.9f) continue;  // too dark to read a fraction from, or white
      // Within the spot's cone, not at its edge: the fraction is read where the light is smooth.
      if (l.type == LightType::Spot && spotCone(l, -lightIncidence(l, *floor).toLight) < 1.0f)
        continue;
      float want = visibleFraction(l, *floor);
      float got = std::clamp(srgb8ToLinear(image.at(px, py)[0]) / lit, 0.0f, 1.0f);
      p.pixels += want > 0.1f && want < 0.9f;
      p.drawn += got > 0.1f && got < 0.9f;
      if ((want > 0.02f && want < 0.98f) || (got > 0.02f && got < 0.98f)) {
        error += std::abs(got - want);
        ++p.compared;
      }
    }
  p.meanError = p.compared ? error / p.compared : 0.0;
  return p;
}

class SoftShadowTest : public test::GlTest {};

// Catches a penumbra of the wrong width (PCSS's blocker depth, the disc sampled partly) in either
// renderer: against the fraction of the light's disc each floor point sees.
TEST_F(SoftShadowTest, PenumbraAsWideAsTheGeometrysInBothRenderers) {
  for (const Light& light : areaLights()) {
    Scene scene = boxScene(light);
    scene.shadowSettings.areaSamples = 64;
    auto image = raster(scene);
    ASSERT_TRUE(image) << image.error().message;
    auto traced = traceScene(scene, {.width = kSize, .height = kSize, .spp = 1});
    ASSERT_TRUE(traced) << traced.error().message;
    Scene hard = scene;
    hard.lights[0].radius = 0.0f;
    auto hardImage = raster(hard);
    ASSERT_TRUE(hardImage) << hardImage.error().message;
    const char* type = kLightTypeNames[int(light.type)];
    for (auto [name, picture, meanBound] :
         {std::tuple{"raster", &*image, 0.1}, std::tuple{"tracer", &traced->image, 0.05}}) {
      Penumbra p = measurePenumbra(*picture, scene);
      std::printf("%s %s: penumbra %d px drawn, %d px by the geometry; mean error %.3f over %d\n",
                  type, name, p.drawn, p.pixels, p.meanError, p.compared);
      EXPECT_GT(p.pixels, 300) << type << ": the penumbra must be in view";
      EXPECT_NEAR(double(p.drawn) / p.pixels, 1.0, 0.25) << type << " " << name;
      EXPECT_LE(p.meanError, meanBound) << type << " " << name;
    }
    // The test can fail: the same light without its radius draws a hard edge.
    Penumbra h = measurePenumbra(*hardImage, scene);
    EXPECT_LT(double(h.drawn) / h.pixels, 0.5) << type << ": a point light's edge";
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

// An area light's penumbra with the soft-shadow code broken: the drawn penumbra's area over the
// geometry's, for the point light of areaLights() (1.04 unbroken).
double penumbraRatio(const std::string& from, const std::string& to) {
  test::TempDir dir;
  Scene scene = boxScene(areaLights()[0]);
  auto image = raster(scene, test::mutateShaders(dir.path(), "common/shadows.glsl", from, to));
  if (!image) return 0.0;
  Penumbra p = measurePenumbra(*image, scene);
  return double(p.drawn) / p.pixels;
}

TEST_F(ShadowMutantTest, APenumbraNotDividedByTheBlockersDepthFails) {
  double ratio = penumbraRatio("K * (zr - zb) / (max(zb, 1e-4) * zr)", "K * (zr - zb) / zr");
  EXPECT_GT(std::abs(ratio - 1.0), 0.25) << ratio;
}

TEST_F(ShadowMutantTest, ABlockerSearchThatIgnoresTheReceiversPlaneFails) {
  // Without the plane, the tilted floor around each point counts as a blocker of itself.
  double ratio = penumbraRatio("if (depth < s.z + dot(slope, offset))", "if (depth < s.z)");
  EXPECT_GT(std::abs(ratio - 1.0), 0.25) << ratio;
}

// Shows the geometry check sees the camera's matrix used for the map.
TEST_F(ShadowMutantTest, TheCamerasMatrixInsteadOfTheLightsFails) {
  EXPECT_GT(
      failures(sun(), "shadowMatrix[layer] * vec4(moved, 1.0)", "viewProj * vec4(moved, 1.0)"),
      50u);
}

// Shows the geometry check sees the opposite cube face.
TEST_F(ShadowMutantTest, TheOppositeCubeFaceFails) {
  EXPECT_GT(failures(pointLight(), "layer += cubeFace(v);", "layer += cubeFace(-v);"), 50u);
}

// Shows the geometry check sees a reversed depth comparison.
TEST_F(ShadowMutantTest, ComparingTheWrongWayFails) {
  EXPECT_GT(failures(spotLight(), "vec4(s.xy + vec2(x, y) * texelStep, float(layer), s.z)",
                     "vec4(s.xy + vec2(x, y) * texelStep, float(layer), 1.0 - s.z)"),
            50u);
}

}  // namespace
}  // namespace shadelab
