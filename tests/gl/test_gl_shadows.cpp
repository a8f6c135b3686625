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

// Catches a shadow map with the wrong matrix, comparison or bias: each floor pixel lit or dark as a
// ray to the light says, for a sun.
TEST_F(ShadowTest, DirectionalShadowWhereTheGeometryPutsIt) {
  expectShadowWhereTheGeometryPutsIt(sun(), "directional");
}
// The same for a spot.
TEST_F(ShadowTest, SpotShadowWhereTheGeometryPutsIt) {
  expectShadowWhereTheGeometryPutsIt(spotLight(), "spot");
}
// The same for a point light (wrong or missing cube face).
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

// Catches acne: a bias toward the wrong side, or none, under grazing light.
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

// The debug views (shadow.debug): each shows what it says, for the test's own geometry.
Result<Image8> rasterDebug(Scene scene, ShadowDebug view) {
  scene.shadowSettings.debug = view;
  return raster(scene);
}

// Catches the mask view disagreeing with the geometry.
TEST_F(ShadowTest, MaskViewIsWhereTheLightReaches) {
  Scene scene = boxScene(spotLight());
  scene.shadows = false;  // the views need no shadows in the picture
  auto image = rasterDebug(scene, ShadowDebug::Mask);
  ASSERT_TRUE(image) << image.error().message;
  Geometry g{glm::inverse(scene.camera.projection(1.0f) * scene.camera.view())};
  int shadowed = 0, lit = 0, wrong = 0;
  for (int py = 2; py < kSize - 2; ++py)
    for (int px = 2; px < kSize - 2; ++px) {
      auto centre = g.floorAt(px + 0.5f, py + 0.5f);
      if (!centre) continue;
      bool shadow = inShadow(scene.lights[0], *centre), clear = true;
      for (int dy = -2; dy <= 2 && clear; dy += 2)
        for (int dx = -2; dx <= 2 && clear; dx += 2) {
          auto near = g.floorAt(px + 0.5f + float(dx), py + 0.5f + float(dy));
          clear = near && inShadow(scene.lights[0], *near) == shadow;
        }
      if (!clear) continue;
      (shadow ? shadowed : lit)++;
      // Black in the shadow, white outside it: the spot's cone and falloff are not in the mask.
      for (int c = 0; c < 3; ++c) wrong += image->at(px, py)[c] != (shadow ? 0 : 255);
    }
  EXPECT_GT(shadowed, 100);
  EXPECT_GT(lit, 10000);
  EXPECT_EQ(wrong, 0);
}

// Catches the map view's faces in the wrong cells or depths shown wrongly.
TEST_F(ShadowTest, MapViewShowsEachCubeFaceInItsCell) {
  // A point light just above the box: its -y face sees the box's top (the nearest caster,
  // black) amid the floor (gray), its +y face nothing (white); the 3 x 2 grid is centred.
  Light above = pointLight();
  above.position = {0.0f, 3.0f, 0.0f};
  auto image = rasterDebug(boxScene(above), ShadowDebug::Map);
  ASSERT_TRUE(image) << image.error().message;
  float cell = kSize / 3.0f, top = 0.5f * (kSize - 2.0f * cell);  // rows counted from the top
  auto at = [&](int column, int row, float u, float v) {          // u, v: 0-1 across the cell
    return int(image->at(int((float(column) + u) * cell), int(top + (float(row) + v) * cell))[0]);
  };
  EXPECT_EQ(at(2, 0, 0.5f, 0.5f), 255) << "+y: nothing above the light";
  EXPECT_LT(at(0, 1, 0.5f, 0.5f), 10) << "-y: the box's top";
  int floor = at(0, 1, 0.1f, 0.1f);
  EXPECT_GT(floor, at(0, 1, 0.5f, 0.5f) + 5) << "-y: the floor beyond the box";
  EXPECT_LT(floor, 255) << "-y: the floor beyond the box";
  EXPECT_EQ(image->at(kSize / 2, 2)[0], image->at(kSize / 2, kSize - 3)[0])
      << "outside the grid: the same background above and below";
  EXPECT_LT(image->at(kSize / 2, 2)[0], 20);
}

// Catches the frustum view drawn elsewhere than the light's frusta, or changing the picture
// beneath.
TEST_F(ShadowTest, FrustumViewMeetsAtTheSpot) {
  Scene scene = boxScene(spotLight());
  auto plain = raster(scene), lines = rasterDebug(scene, ShadowDebug::Frustum);
  ASSERT_TRUE(plain && lines);
  int changed = 0, notLine = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      auto a = plain->at(x, y), b = lines->at(x, y);
      int most = 0;
      for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(a[c]) - int(b[c])));
      if (most <= 1) continue;  // the post pass's filter takes a little of a line beside
      ++changed;
      bool line = b[0] == 255 && b[1] == linearToSrgb8(0.6f) && b[2] == 0;  // (1, 0.6, 0)
      notLine += !line;
      if (!line)
        ADD_FAILURE() << "pixel (" << x << ", " << y << "): " << int(a[0]) << " " << int(a[1])
                      << " " << int(a[2]) << " -> " << int(b[0]) << " " << int(b[1]) << " "
                      << int(b[2]);
    }
  EXPECT_GT(changed, 200) << "the frustum's edges are drawn";
  EXPECT_EQ(notLine, 0) << "in the lines' color only";
  // Its four side edges meet at the light, the perspective frustum's apex (its near plane).
  glm::vec4 clip = scene.camera.projection(1.0f) * scene.camera.view() *
                   glm::vec4(scene.lights[0].position, 1.0f);
  int ax = int((clip.x / clip.w * 0.5f + 0.5f) * kSize),
      ay = int((0.5f - clip.y / clip.w * 0.5f) * kSize);
  int near = 0;
  for (int y = ay - 2; y <= ay + 2; ++y)
    for (int x = ax - 2; x <= ax + 2; ++x)
      near += lines->at(x, y)[2] == 0 && lines->at(x, y)[1] == linearToSrgb8(0.6f);
  EXPECT_GE(near, 4) << "at the light's pixel (" << ax << ", " << ay << ")";
}

// Soft shadows: an area light's penumbra against the geometry. How much of the light's disc
// each floor point sees past the box is integrated here (stratified rays toward 1024 points of
// the disc, against the box), the visibility each renderer drew is read back as the pixel over
// the formula's unshadowed value, and the two are compared where the light is partly hidden:
// the penumbra's area (pixels seeing 10-90 % of the light, its width times its length) within
// 25 % of the geometry's in both renderers, the tracer's visibility within 0.05 on average, the
// rasterizer's (PCSS: a blocker search and a filter as wide as the penumbra) within 0.1.
// Measured on llvmpipe: penumbrae 1.03-1.15x the geometry's in the rasterizer, mean errors
// 0.047-0.057; the tracer's 1.00x and 0.022-0.038.
// A light low beside the box, so that its shadow is long: a sphere of radius 0.6 (the spot's
// cone covers the shadow), the sun a disc 0.15 radians in radius.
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
