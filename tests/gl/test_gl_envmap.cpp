// The `envmap` scene's golden, and the lookups behind it: inside a cube of six flat colors, a
// mirror sphere shows at each pixel the face that the test's own R = V - 2(V.N)N points at; the
// sky behind shows the face of the view ray; refraction and Schlick's Fresnel follow their
// formulas.
#include <array>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "base/file.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/pixel_rays.h"
#include "raster/renderer.h"
#include "scene/shapes.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kSize = 256;
const std::array<glm::vec3, 6> kFaceColors = {
    glm::vec3{0.9f, 0.1f, 0.1f}, glm::vec3{0.1f, 0.9f, 0.1f}, glm::vec3{0.1f, 0.1f, 0.9f},
    glm::vec3{0.9f, 0.9f, 0.1f}, glm::vec3{0.9f, 0.1f, 0.9f}, glm::vec3{0.1f, 0.9f, 0.9f}};

Scene cubeScene(const Material& sphere) {
  Scene s;
  s.environment = createFlatCube(kFaceColors, 64);
  s.root.add({.name = "sphere",
              .mesh = s.addMesh(createSphere({.slices = 256, .stacks = 128})),
              .material = s.addMaterial(sphere)});
  s.camera = {.eye = {0.6f, 0.9f, 4.0f}, .target = {0.0f, 0.0f, 0.0f}, .fovY = 0.75f};
  return s;
}

// The face a direction points at, or -1 when it is too close to an edge between faces to say.
int clearFace(glm::vec3 d) {
  glm::vec3 a = glm::abs(d);
  float major = std::max({a.x, a.y, a.z});
  float second = a.x + a.y + a.z - major - std::min({a.x, a.y, a.z});
  if (major - second < 0.1f * major) return -1;
  return cubeCoord(d).face;
}

class EnvmapTest : public test::GlTest {
 protected:
  ImageF render(const Scene& scene) {
    auto renderer =
        Renderer::create({.shaderDir = test::shaderDir(),
                          .width = kSize,
                          .height = kSize,
                          .msaa = 1,
                          .linearTarget = true});  // readbackLinear: unclamped, more than 8 bits
    EXPECT_TRUE(renderer) << renderer.error().message;
    if (!renderer) return {};
    EXPECT_TRUE(renderer->upload(scene));
    renderer->render(scene);
    return renderer->readbackLinear();
  }

  // For each pixel on the sphere (away from its silhouette) whose expected color `expect`
  // computes, checks the rendered color within `tolerance`; returns how many were checked.
  template <class Expect>
  int checkSphere(const ImageF& image, const Camera& camera, float tolerance, Expect expect,
                  float maxEdge = 0.9f) {
    int checked = 0, bad = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        test::Ray ray = test::pixelRay(camera, kSize, kSize, x, y);
        auto hit = test::hitSphere(ray, glm::vec3(0.0f), 1.0f);
        if (!hit || hit->edge > maxEdge) continue;
        glm::vec3 n = glm::normalize(ray.origin + ray.direction * hit->t);
        std::optional<glm::vec3> want = expect(ray.direction, n);
        if (!want) continue;
        ++checked;
        glm::vec3 got = test::pixelOf(image, x, y);
        if (!(glm::distance(got, *want) <= tolerance) && bad++ < 5)  // a NaN fails too
          ADD_FAILURE() << "pixel (" << x << ", " << y << "): got " << got.x << " " << got.y << " "
                        << got.z << ", expected " << want->x << " " << want->y << " " << want->z;
      }
    EXPECT_EQ(bad, 0);
    return checked;
  }
};

// Catches R reflected the wrong way, the eye or the normal in the wrong space, an unnormalized N:
// every sphere pixel shows the cube face glm::reflect(d, n) points at.
TEST_F(EnvmapTest, MirrorSphereShowsTheFaceTheReflectionVectorPointsAt) {
  Scene scene = cubeScene(
      {.technique = Technique::EnvironmentMap, .color = glm::vec3(0.0f), .reflectivity = 1.0f});
  ImageF image = render(scene);
  ASSERT_FALSE(image.empty());
  std::array<int, 6> seen{};
  int checked = checkSphere(image, scene.camera, 0.02f,
                            [&](glm::vec3 d, glm::vec3 n) -> std::optional<glm::vec3> {
                              int face = clearFace(glm::reflect(d, n));  // slide 37
                              if (face < 0) return std::nullopt;
                              ++seen[size_t(face)];
                              return kFaceColors[size_t(face)];
                            });
  EXPECT_GT(checked, 5000);
  for (int f = 0; f < 6; ++f) {
    if (f == kNegZ) continue;  // behind the sphere, as seen in it
    EXPECT_GT(seen[size_t(f)], 50) << "face " << kCubeFaceNames[f] << " unseen";
  }
}

// Catches a sky looked up along a wrong or mirrored view ray (skyTransform, sky.frag).
TEST_F(EnvmapTest, SkyShowsTheFaceOfTheViewRay) {
  Scene scene = cubeScene({.technique = Technique::EnvironmentMap, .reflectivity = 1.0f});
  ImageF image = render(scene);
  ASSERT_FALSE(image.empty());
  int checked = 0;
  for (int y = 0; y < kSize; y += 3)
    for (int x = 0; x < kSize; x += 3) {
      test::Ray ray = test::pixelRay(scene.camera, kSize, kSize, x, y);
      if (test::hitSphere(ray, glm::vec3(0.0f), 1.05f)) continue;
      int face = clearFace(ray.direction);
      if (face < 0) continue;
      ++checked;
      glm::vec3 got = test::pixelOf(image, x, y);
      EXPECT_LT(glm::distance(got, kFaceColors[size_t(face)]), 0.02f)
          << "sky pixel (" << x << ", " << y << ")";
    }
  EXPECT_GT(checked, 1000);
}

// Catches refraction with the wrong ratio of indices (ior instead of 1/ior) or the wrong sign.
TEST_F(EnvmapTest, RefractionLooksUpTheRefractedRay) {
  const float ior = 1.5f;
  Scene scene = cubeScene({.technique = Technique::EnvironmentMap,
                           .color = glm::vec3(0.0f),
                           .transmission = 1.0f,
                           .ior = ior});
  ImageF image = render(scene);
  ASSERT_FALSE(image.empty());
  int checked = checkSphere(image, scene.camera, 0.02f,
                            [&](glm::vec3 d, glm::vec3 n) -> std::optional<glm::vec3> {
                              int face = clearFace(glm::refract(d, n, 1.0f / ior));
                              if (face < 0) return std::nullopt;
                              return kFaceColors[size_t(face)];
                            });
  EXPECT_GT(checked, 5000);
}

// Schlick: F = F0 + (1 - F0)(1 - N.V)^5 of the reflected face's color, the rest black.
// Catches Schlick's term with the wrong cosine or exponent, or reflectivity ignored.
TEST_F(EnvmapTest, FresnelFollowsSchlick) {
  const float f0 = 0.04f;
  Scene scene = cubeScene({.technique = Technique::EnvironmentMap,
                           .color = glm::vec3(0.0f),
                           .reflectivity = f0,
                           .fresnel = true});
  ImageF image = render(scene);
  ASSERT_FALSE(image.empty());
  float darkest = 1.0f, brightest = 0.0f;
  int checked = checkSphere(
      image, scene.camera, 0.01f,
      [&](glm::vec3 d, glm::vec3 n) -> std::optional<glm::vec3> {
        int face = clearFace(glm::reflect(d, n));
        if (face < 0) return std::nullopt;
        float c = std::clamp(glm::dot(n, -d), 0.0f, 1.0f);
        float F = f0 + (1.0f - f0) * std::pow(1.0f - c, 5.0f);
        darkest = std::min(darkest, F);
        brightest = std::max(brightest, F);
        return F * kFaceColors[size_t(face)];
      },
      0.97f);
  EXPECT_GT(checked, 5000);
  EXPECT_LT(darkest, 0.05f);
  EXPECT_GT(brightest, 0.2f) << "the checked pixels should reach toward grazing angles";
}

Result<Image8> renderEnvmapScene(const std::string& shaderDir) {
  return test::renderBuiltin("envmap", {}, 0.5f,
                             {.shaderDir = shaderDir, .width = 320, .height = 180, .msaa = 0});
}

// Catches any change of the envmap picture, exactly on the pinned llvmpipe only.
TEST_F(EnvmapTest, MatchesGolden) {
  auto image = renderEnvmapScene(test::shaderDir());
  ASSERT_TRUE(image) << image.error().message;
  test::expectMatchesGolden(*image, "envmap");
}

// Shows the golden, even by the loose off-pinned rule, sees R negated.
TEST_F(EnvmapTest, GoldenFailsWithTheReflectionVectorNegated) {
  test::TempDir dir;
  std::string shaders =
      test::mutateShaders(dir.path(), "envmap.frag", "vec3 R = reflect(-s.view, s.normal);",
                          "vec3 R = -reflect(-s.view, s.normal);");
  test::expectFailsGolden(renderEnvmapScene(shaders), "envmap", "R negated");
}

// Catches a pass that keeps a program reloadShaders() rebuilt (raster/pass_sky.h): an edit of
// sky.frag reaches the sky in both of its programs, the level-0 variant where the view magnifies
// the cube (made on first use, before the edit) and the plain one.
TEST_F(EnvmapTest, AnEditOfTheSkyReachesBothOfItsPrograms) {
  test::TempDir dir;
  std::filesystem::copy(test::shaderDir(), dir.path("shaders"),
                        std::filesystem::copy_options::recursive);
  const std::string frag = dir.path("shaders/sky.frag");
  auto original = readTextFile(frag);
  ASSERT_TRUE(original);
  Scene scene = cubeScene({.technique = Technique::EnvironmentMap, .reflectivity = 1.0f});
  for (int height : {144, 36}) {
    SCOPED_TRACE(height);
    ASSERT_EQ(skyMagnified(64, scene.camera.projection(64.0f / float(height)), height),
              height == 144);
    ASSERT_TRUE(writeFileAtomic(frag, *original));
    auto renderer = Renderer::create(
        {.shaderDir = dir.path("shaders"), .width = 64, .height = height, .msaa = 1});
    ASSERT_TRUE(renderer) << renderer.error().message;
    ASSERT_TRUE(renderer->upload(scene));
    auto corner = [&] {
      renderer->render(scene);
      Image8 image = renderer->readback();
      const uint8_t* p = image.at(1, 1);  // sky: the sphere is in the middle
      return glm::ivec3(p[0], p[1], p[2]);
    };
    EXPECT_NE(corner(), glm::ivec3(255, 0, 255)) << "the cube's sky before the edit";
    ASSERT_TRUE(writeFileAtomic(
        frag, std::string("#version 330 core\nout vec4 outputColor;\n"
                          "void main() { outputColor = vec4(1.0, 0.0, 1.0, 1.0); }\n")));
    ASSERT_TRUE(renderer->reloadShaders());
    EXPECT_EQ(corner(), glm::ivec3(255, 0, 255)) << "the edit takes effect";
  }
}

// The sky pass's bound (raster/renderer.h): where it says the view magnifies the whole cube,
// no pixel steps more than one texel on any face, measured as GL measures a cube's level of
// detail (the face coordinates' change to the next pixel, in texels), with the view turned to a
// face's centre, an edge and a corner. Catches a bound that lets a minified view read level 0
// (a picture that is not the one the filter would give), and one so strict that 1280x720 never
// takes it.
TEST(SkyBound, AMagnifiedViewStepsAtMostOneTexel) {
  auto face = [](glm::vec3 d) {  // (s, t) in [-1, 1] on the major axis's face, and which
    glm::vec3 a = glm::abs(d);
    int axis = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
    glm::vec2 st = axis == 0   ? glm::vec2(d.y, d.z) / a.x
                   : axis == 1 ? glm::vec2(d.x, d.z) / a.y
                               : glm::vec2(d.x, d.y) / a.z;
    return std::pair{st, axis * 2 + (d[axis] < 0.0f)};
  };
  int magnifiedViews = 0;
  for (float fov : {0.6f, 0.9f, 1.2f})
    for (int height : {360, 540, 720, 1080})
      for (int size : {64, 256, 512}) {
        Camera camera{.eye = {0, 0, 0}, .target = {0, 0, -1}, .fovY = fov};
        glm::mat4 projection = camera.projection(16.0f / 9.0f);
        if (!skyMagnified(size, projection, height)) continue;
        ++magnifiedViews;
        int width = height * 16 / 9;
        for (glm::vec3 look : {glm::vec3(0, 0, -1), glm::vec3(1, 0, -1), glm::vec3(1, 1, -1)}) {
          camera.target = look;
          glm::mat4 inverse = glm::inverse(projection * camera.view());
          auto dir = [&](float x, float y) {
            glm::vec2 ndc(x / float(width) * 2.0f - 1.0f, 1.0f - y / float(height) * 2.0f);
            glm::vec4 a = inverse * glm::vec4(ndc, -1, 1), b = inverse * glm::vec4(ndc, 1, 1);
            return glm::vec3(b) / b.w - glm::vec3(a) / a.w;
          };
          float worst = 0.0f;
          for (int y = 0; y < height; y += height / 24)
            for (int x = 0; x < width; x += width / 24) {
              auto [st, f] = face(dir(float(x) + 0.5f, float(y) + 0.5f));
              for (glm::vec2 step : {glm::vec2(1, 0), glm::vec2(0, 1)}) {
                auto [st2, f2] = face(dir(float(x) + 0.5f + step.x, float(y) + 0.5f + step.y));
                if (f2 == f) worst = std::max(worst, glm::length(st2 - st) * float(size) / 2.0f);
              }
            }
          EXPECT_LE(worst, 1.0f) << "fov " << fov << ", " << height << " px, faces of " << size;
        }
      }
  EXPECT_GT(magnifiedViews, 3);
  Camera lab{.eye = {0, 2, 4}, .target = {0, 0, 0}};  // the default fov, 1.2
  EXPECT_TRUE(skyMagnified(256, lab.projection(16.0f / 9.0f), 720)) << "the scenes' sky at 720p";
}

}  // namespace
}  // namespace shadelab
