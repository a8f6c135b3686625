// The `phong` scene's golden, and the physics behind it: on a sphere under one light, every
// pixel's specular value is computed here from the geometry and slide 34's formula.
#include <cmath>

#include <glm/geometric.hpp>

#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/pixel_rays.h"
#include "raster/renderer.h"
#include "scene/shapes.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kSize = 256;  // square physics renders
const glm::vec3 kLight(3.0f, 4.0f, 4.0f);
const float kSpecularIntensity = 30.0f;

// A unit sphere at the origin, specular only (no diffuse, no ambient), one light.
Scene sphereScene(float shininess, bool blinn) {
  Scene s;
  s.root.add(
      {.name = "sphere",
       .mesh = s.addMesh(createSphere({.slices = 256, .stacks = 128})),
       .material = s.addMaterial({.technique = blinn ? Technique::BlinnPhong : Technique::Phong,
                                  .color = glm::vec3(0.0f),
                                  .specular = glm::vec3(1.0f),
                                  .shininess = shininess})});
  s.lights = {
      {.position = kLight, .color = glm::vec3(0.0f), .specular = glm::vec3(kSpecularIntensity)}};
  s.camera = {.eye = {0.0f, 0.0f, 4.0f}, .target = {0.0f, 0.0f, 0.0f}, .fovY = 0.7f};
  return s;
}

// What the formula says at a pixel's center: the surface point its ray hits, and there
// R.L (Phong's cosine, slide 32), N.H (Blinn's) and the specular radiance of either model.
struct Expected {
  bool onSphere = false;
  float rDotL = 0.0f, nDotH = 0.0f;
  float value = 0.0f;  // ks * cos^alpha * I_spec / d^2 of the model asked for
};

Expected expectedAt(const Camera& camera, int px, int py, float shininess, bool blinn) {
  Expected e;
  test::Ray ray = test::pixelRay(camera, kSize, kSize, px, py);
  auto hit = test::hitSphere(ray, glm::vec3(0.0f), 1.0f);
  if (!hit || hit->edge > 0.97f) return e;  // off the sphere, or too near the silhouette
  e.onSphere = true;
  glm::vec3 p = ray.origin + ray.direction * hit->t, n = glm::normalize(p), v = -ray.direction;
  glm::vec3 toLight = kLight - p;
  float d2 = glm::dot(toLight, toLight);
  glm::vec3 l = toLight / std::sqrt(d2);
  if (glm::dot(n, l) <= 0.0f) return e;
  e.rDotL = std::max(0.0f, glm::dot(glm::reflect(-v, n), l));
  e.nDotH = std::max(0.0f, glm::dot(n, glm::normalize(l + v)));
  e.value = std::pow(blinn ? e.nDotH : e.rDotL, shininess) * kSpecularIntensity / d2;
  return e;
}

class PhongTest : public test::GlTest {
 protected:
  ImageF render(float shininess, bool blinn) {
    auto renderer =
        Renderer::create({.shaderDir = test::shaderDir(),
                          .width = kSize,
                          .height = kSize,
                          .msaa = 1,
                          .linearTarget = true});  // readbackLinear: unclamped, more than 8 bits
    EXPECT_TRUE(renderer) << renderer.error().message;
    if (!renderer) return {};
    Scene scene = sphereScene(shininess, blinn);
    EXPECT_TRUE(renderer->upload(scene));
    renderer->render(scene);
    return renderer->readbackLinear();
  }
  const Camera camera = sphereScene(1.0f, false).camera;
};

// The rendered peak: the centroid of the pixels within 2% of the brightest (half floats make
// small plateaus).
glm::vec2 brightestPixel(const ImageF& image) {
  float peak = 0.0f;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) peak = std::max(peak, image.at(x, y)[0]);
  glm::vec2 sum(0.0f);
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y)[0] >= 0.98f * peak) {
        sum += glm::vec2(x, y);
        ++n;
      }
  return sum / float(n);
}

// Pixels at or above half the peak value.
int highlightArea(const ImageF& image) {
  float peak = 0.0f;
  for (float v : image.pixels) peak = std::max(peak, v);
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.at(x, y)[0] >= 0.5f * peak;
  return n;
}

// Catches R reflected the wrong way, the eye in the wrong place, V unnormalized: the highlight's
// pixel against where R.L peaks.
TEST_F(PhongTest, BrightestPixelIsWhereRDotLPeaks) {
  ImageF image = render(64.0f, false);
  ASSERT_FALSE(image.empty());
  glm::ivec2 best(-1);
  float bestCos = -1.0f;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      Expected e = expectedAt(camera, x, y, 64.0f, false);
      if (e.onSphere && e.rDotL > bestCos) {
        bestCos = e.rDotL;
        best = {x, y};
      }
    }
  ASSERT_GT(bestCos, 0.999f) << "the light's reflection should be on the sphere";
  glm::vec2 got = brightestPixel(image);
  EXPECT_LE(glm::distance(got, glm::vec2(best)), 2.0f)
      << "brightest at (" << got.x << ", " << got.y << "), R.L peaks at (" << best.x << ", "
      << best.y << ")";
  EXPECT_GT(glm::distance(glm::vec2(best), glm::vec2(kSize / 2)), 20.0f)
      << "the test light should put the highlight off the sphere's center";
}

// Every pixel of the sphere, for both models: within 3% (+0.002) of the formula.
// Catches any term of the Phong and Blinn-Phong models wrong: a dropped or misweighted term,
// H or V unnormalized, light from behind lighting the highlight.
TEST_F(PhongTest, EveryPixelFollowsTheFormula) {
  for (bool blinn : {false, true}) {
    ImageF image = render(16.0f, blinn);
    ASSERT_FALSE(image.empty());
    int checked = 0, bad = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        Expected e = expectedAt(camera, x, y, 16.0f, blinn);
        if (!e.onSphere) continue;
        ++checked;
        float got = image.at(x, y)[0];
        if (!(std::abs(got - e.value) <= 0.03f * e.value + 0.002f) && bad++ < 5)  // NaN fails
          ADD_FAILURE() << (blinn ? "Blinn-Phong" : "Phong") << " pixel (" << x << ", " << y
                        << "): got " << got << ", the formula gives " << e.value;
      }
    EXPECT_GT(checked, 10000);
    EXPECT_EQ(bad, 0) << (blinn ? "Blinn-Phong" : "Phong");
  }
}

// Half-max area ~ 1/alpha for a small highlight: eight times the exponent, about an eighth of
// the area. The rendered ratio must match the formula's own ratio within 15%.
// Catches the exponent ignored or applied to the wrong quantity.
TEST_F(PhongTest, HigherExponentGivesANarrowerHighlight) {
  auto predictedArea = [&](float shininess) {
    float peak = 0.0f;
    std::vector<float> values;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        values.push_back(expectedAt(camera, x, y, shininess, false).value);
        peak = std::max(peak, values.back());
      }
    int n = 0;
    for (float v : values) n += v >= 0.5f * peak;
    return n;
  };
  int wide = highlightArea(render(16.0f, false)), narrow = highlightArea(render(128.0f, false));
  ASSERT_GT(wide, 0);
  double ratio = double(narrow) / double(wide);
  double predicted = double(predictedArea(128.0f)) / double(predictedArea(16.0f));
  EXPECT_LT(ratio, 0.25) << narrow << " vs " << wide << " pixels";
  EXPECT_NEAR(ratio, predicted, 0.15 * predicted) << narrow << " vs " << wide << " pixels";
}

// A pixel off the peak, where the two cosines differ: each model's value is its own formula's.
// Catches Blinn-Phong drawn as Phong or the reverse (the blinnPhong switch not reaching the
// shader).
TEST_F(PhongTest, PhongAndBlinnPhongDifferAsTheirFormulasPredict) {
  ImageF phong = render(32.0f, false), blinn = render(32.0f, true);
  ASSERT_FALSE(phong.empty());
  glm::ivec2 peak(brightestPixel(phong));
  glm::ivec2 pixel = peak + glm::ivec2(-14, 10);
  Expected p = expectedAt(camera, pixel.x, pixel.y, 32.0f, false);
  Expected b = expectedAt(camera, pixel.x, pixel.y, 32.0f, true);
  ASSERT_TRUE(p.onSphere);
  ASSERT_GT(b.value, 2.0f * p.value) << "N.H falls off more slowly than R.L";
  EXPECT_NEAR(phong.at(pixel.x, pixel.y)[0], p.value, 0.03f * p.value + 0.002f);
  EXPECT_NEAR(blinn.at(pixel.x, pixel.y)[0], b.value, 0.03f * b.value + 0.002f);
}

constexpr int kGoldenWidth = 320, kGoldenHeight = 180;

Result<Image8> renderPhongScene(const std::string& shaderDir) {
  return test::renderBuiltin(
      "phong", {}, 0.5f,
      {.shaderDir = shaderDir, .width = kGoldenWidth, .height = kGoldenHeight, .msaa = 0});
}

// Catches any change of the phong picture, exactly on the pinned llvmpipe only.
TEST_F(PhongTest, MatchesGolden) {
  auto image = renderPhongScene(test::shaderDir());
  ASSERT_TRUE(image) << image.error().message;
  test::expectMatchesGolden(*image, "phong");
}

// Shows the golden, even by the loose off-pinned rule, sees the specular term dropped.
TEST_F(PhongTest, GoldenFailsWithoutTheSpecularTerm) {
  test::TempDir dir;
  std::string shaders = test::mutateShaders(dir.path(), "common/lights.glsl",
                                            "return diffuse + specular;", "return diffuse;");
  test::expectFailsGolden(renderPhongScene(shaders), "phong", "the specular term dropped");
}

}  // namespace
}  // namespace shadelab
