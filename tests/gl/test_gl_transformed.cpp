// Physics on a transformed object, the bugs students make with spaces: an ellipsoid — a unit
// sphere scaled (1.5, 0.6, 0.9), turned about a tilted axis and moved off the origin — under one
// point light, in diffuse.frag, in phong with ambient, diffuse and specular all on, in fur's skin
// (fur.vert transforms on its own), and in the tracer. Every pixel it covers is held to the formula
// evaluated here at the surface point the pixel's ray hits, with the normal the geometry has there
// (the inverse transpose of the model matrix applied to the sphere's normal): one code value plus
// how much the formula changes across the pixel. Identity transforms and flat floors cannot tell
// model space from world space; this can — a position or normal left in model space, the normal
// transformed by the model matrix itself (slide 25's line, right only without non-uniform scale),
// the normal not renormalized, the eye assumed at the origin all fail it (mutants below).
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "base/color.h"
#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/pixel_rays.h"
#include "scene/shapes.h"
#include "test_support.h"
#include "trace/tracer.h"

namespace shadelab {
namespace {

constexpr int kWidth = 240, kHeight = 180;
// Colored ambient and specular colors: a term applied to one channel (ambient.r) shows.
const glm::vec3 kLight(2.5f, 3.0f, 3.5f), kLightColor(16.0f), kAmbient(0.08f, 0.04f, 0.12f);
const glm::vec3 kAlbedo(0.7f, 0.5f, 0.3f), kSpecular(0.5f, 0.3f, 0.4f);
// Seen from inside (every pixel a back face, lit from its own side, as the open teapot's
// inside is): the light and the eye within the ellipsoid, in model space.
const glm::vec3 kInsideLight(0.3f, 0.2f, 0.1f), kInsideLightColor(1.5f);
const glm::vec3 kInsideEye(-0.6f, 0.05f, 0.1f), kInsideTarget(1.0f, -0.1f, -0.2f);
constexpr float kShininess = 24.0f;
constexpr float kRootShade = 0.6f;  // fur: the skin (shell 0) is Phong-lit at albedo * rootShade

glm::mat4 modelMatrix() {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), {0.4f, 0.3f, -0.5f});
  m = glm::rotate(m, 0.9f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.5f)));
  return glm::scale(m, {1.5f, 0.6f, 0.9f});
}

glm::vec3 toWorld(glm::vec3 p) {
  return glm::vec3(modelMatrix() * glm::vec4(p, 1.0f));
}

Scene ellipsoidScene(Technique technique, bool inside = false) {
  Scene s;
  s.root.add({.name = "ellipsoid",
              .local = modelMatrix(),
              .mesh = s.addMesh(createSphere({.slices = 256, .stacks = 128})),
              .material = s.addMaterial({.technique = technique,
                                         .color = kAlbedo,
                                         .specular = kSpecular,
                                         .shininess = kShininess,
                                         // Fur: the skin alone (one shell), whose vertex stage
                                         // is fur.vert's own, not the shared one.
                                         .fur = {.shells = 1, .rootShade = kRootShade}})});
  s.lights = {{.position = kLight, .color = kLightColor, .specular = kLightColor}};
  s.ambient = kAmbient;
  s.camera = {.eye = {-1.0f, 1.5f, 4.5f}, .target = {0.3f, 0.2f, -0.4f}, .fovY = 0.75f};
  if (inside) {
    s.lights = {{.position = toWorld(kInsideLight),
                 .color = kInsideLightColor,
                 .specular = kInsideLightColor}};
    s.camera = {.eye = toWorld(kInsideEye), .target = toWorld(kInsideTarget), .fovY = 1.2f};
  }
  return s;
}

// The formula at the surface point a ray hits: linear RGB, or nothing off the ellipsoid or
// where the ray grazes it (the tessellation's silhouette differs from the true one there).
std::optional<glm::vec3> expected(const test::Ray& ray, Technique technique, bool inside) {
  glm::mat4 m = modelMatrix(), inverse = glm::inverse(m);
  glm::vec3 o(inverse * glm::vec4(ray.origin, 1.0f)), d(inverse * glm::vec4(ray.direction, 0.0f));
  float a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - 1.0f;
  float disc = b * b - a * c;
  if (disc < 0.0f) return std::nullopt;
  // From inside, the far root, and the surface's normal turned toward the eye.
  float t = (-b + (inside ? 1.0f : -1.0f) * std::sqrt(disc)) / a;
  if (t <= 0.0f) return std::nullopt;
  glm::vec3 p = ray.origin + ray.direction * t;
  glm::vec3 n = glm::normalize(glm::transpose(glm::mat3(inverse)) * (o + d * t));
  if (inside) n = -n;
  glm::vec3 v = -ray.direction;
  if (glm::dot(n, v) < 0.25f) return std::nullopt;
  glm::vec3 light = inside ? toWorld(kInsideLight) : kLight;
  glm::vec3 lightColor = inside ? kInsideLightColor : kLightColor;
  glm::vec3 toLight = light - p;
  float d2 = glm::dot(toLight, toLight);
  glm::vec3 l = toLight / std::sqrt(d2);
  float nl = std::max(0.0f, glm::dot(n, l));
  glm::vec3 albedo = technique == Technique::Fur ? kAlbedo * kRootShade : kAlbedo;
  glm::vec3 color = albedo * lightColor * nl / d2;
  if (technique == Technique::Diffuse) return color;
  color += kAmbient * albedo;
  if (nl > 0.0f)
    color += kSpecular * lightColor *
             std::pow(std::max(0.0f, glm::dot(glm::reflect(-v, n), l)), kShininess) / d2;
  return color;
}

struct Check {
  int checked = 0;
  std::vector<std::string> failures;
};

Check check(const Image8& image, const Scene& scene, Technique technique, bool fromInside = false) {
  Check result;
  for (int py = 0; py < kHeight; ++py)
    for (int px = 0; px < kWidth; ++px) {
      auto centre =
          expected(test::pixelRay(scene.camera, kWidth, kHeight, px, py), technique, fromInside);
      if (!centre) continue;
      // The formula's spread over the pixel: at its corners (rays through them).
      glm::vec3 lo = *centre, hi = *centre;
      bool inside = true;
      glm::mat4 inverse = glm::inverse(scene.camera.projection(float(kWidth) / float(kHeight)) *
                                       scene.camera.view());
      for (float cy : {0.0f, 1.0f})
        for (float cx : {0.0f, 1.0f}) {
          glm::vec2 ndc((float(px) + cx) / kWidth * 2.0f - 1.0f,
                        1.0f - (float(py) + cy) / kHeight * 2.0f);
          glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f),
                    b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
          glm::vec3 origin = glm::vec3(a) / a.w;
          auto corner = expected({origin, glm::normalize(glm::vec3(b) / b.w - origin)}, technique,
                                 fromInside);
          if (!corner) {
            inside = false;
            continue;
          }
          lo = glm::min(lo, *corner);
          hi = glm::max(hi, *corner);
        }
      if (!inside) continue;  // a pixel on the silhouette
      ++result.checked;
      for (int ch = 0; ch < 3; ++ch) {
        int got = image.at(px, py)[ch];
        int low = linearToSrgb8(lo[ch]) - 1, high = linearToSrgb8(hi[ch]) + 1;
        if (!(got >= low && got <= high)) {
          std::ostringstream s;
          s << "pixel (" << px << ", " << py << ") channel " << ch << ": got " << got
            << ", the formula gives " << low + 1 << " to " << high - 1;
          result.failures.push_back(s.str());
          break;
        }
      }
    }
  return result;
}

Result<Image8> raster(const Scene& scene, const std::string& shaderDir = test::shaderDir()) {
  return test::renderScene(scene,
                           {.shaderDir = shaderDir, .width = kWidth, .height = kHeight, .msaa = 1});
}

// The scene in the rasterizer (no MSAA) and in the tracer (1 sample a pixel).
struct Both {
  Image8 raster, traced;
  std::array<std::pair<const char*, const Image8*>, 2> named() const {
    return {{{"raster", &raster}, {"tracer", &traced}}};
  }
};
Result<Both> renderBoth(const Scene& scene) {
  auto image = raster(scene);
  if (!image) return image.error();
  auto traced = traceScene(scene, {.width = kWidth, .height = kHeight, .spp = 1});
  if (!traced) return traced.error();
  return Both{std::move(*image), std::move(traced->image)};
}

class TransformedTest : public test::GlTest {};

// Catches what identity transforms hide: a normal by the model matrix or left in model space, a
// position left in model space, a normal not renormalized, the eye at the origin, R reversed —
// every pixel of a transformed ellipsoid against the formula, in diffuse, phong and the tracer.
TEST_F(TransformedTest, EllipsoidFollowsTheFormulaInEveryRenderer) {
  for (Technique technique : {Technique::Diffuse, Technique::Phong, Technique::Fur}) {
    Scene scene = ellipsoidScene(technique);
    auto both = renderBoth(scene);
    ASSERT_TRUE(both) << both.error().message;
    for (auto [name, picture] : both->named()) {
      Check c = check(*picture, scene, technique);
      const char* what = technique == Technique::Diffuse ? "diffuse"
                         : technique == Technique::Phong ? "phong"
                                                         : "fur's skin";
      std::printf("%s %s: %d pixels checked, %zu off\n", what, name, c.checked, c.failures.size());
      EXPECT_GT(c.checked, 4000) << what << " " << name;
      for (size_t i = 0; i < std::min<size_t>(c.failures.size(), 3); ++i)
        ADD_FAILURE() << what << " " << name << ": " << c.failures[i];
      EXPECT_TRUE(c.failures.empty()) << what << " " << name << ": " << c.failures.size();
    }
  }
}

// Catches a back face lit as if it faced the other way (the flip by gl_FrontFacing forgotten):
// the ellipsoid from inside, where every pixel is a back face lit from its own side, in diffuse,
// phong and normalmap (no map: Phong-lit through the surface entry point's flip) and the tracer.
TEST_F(TransformedTest, BackFacesAreLitFromTheirOwnSide) {
  for (Technique technique : {Technique::Diffuse, Technique::Phong, Technique::NormalMap}) {
    Scene scene = ellipsoidScene(technique, true);
    auto both = renderBoth(scene);
    ASSERT_TRUE(both) << both.error().message;
    Technique formula = technique == Technique::NormalMap ? Technique::Phong : technique;
    for (auto [name, picture] : both->named()) {
      Check c = check(*picture, scene, formula, true);
      std::printf("inside, %s %s: %d pixels checked, %zu off\n",
                  std::string(techniqueName(technique)).c_str(), name, c.checked,
                  c.failures.size());
      EXPECT_GT(c.checked, 10000) << techniqueName(technique) << " " << name;
      for (size_t i = 0; i < std::min<size_t>(c.failures.size(), 3); ++i)
        ADD_FAILURE() << techniqueName(technique) << " " << name << ": " << c.failures[i];
      EXPECT_TRUE(c.failures.empty()) << techniqueName(technique) << " " << name;
    }
  }
}

// One line broken the way a student breaks it; each must fail the check above.
size_t failures(Technique technique, const std::string& file, const std::string& from,
                const std::string& to, bool inside = false) {
  test::TempDir dir;
  Scene scene = ellipsoidScene(technique, inside);
  auto image = raster(scene, test::mutateShaders(dir.path(), file, from, to));
  if (!image) return 0;
  Technique formula = technique == Technique::NormalMap ? Technique::Phong : technique;
  return check(*image, scene, formula, inside).failures.size();
}

class TransformedMutantTest : public test::GlTest {};

TEST_F(TransformedMutantTest, TheNormalByTheModelMatrixFails) {  // slide 25's line
  EXPECT_GT(failures(Technique::Diffuse, "diffuse.vert", "vec4(normalToWorld * vNormal, 0.0)",
                     "toWorld * vec4(vNormal, 0.0)"),
            500u);
  EXPECT_GT(failures(Technique::Phong, "common/vertex.glsl", "vec4(normalToWorld * n, 0.0)",
                     "toWorld * vec4(n, 0.0)"),
            500u);
}

TEST_F(TransformedMutantTest, TheNormalLeftInModelSpaceFails) {
  EXPECT_GT(failures(Technique::Diffuse, "diffuse.vert", "vec4(normalToWorld * vNormal, 0.0)",
                     "vec4(vNormal, 0.0)"),
            500u);
  // fur.vert has its own vertex stage (the shells' past poses): the same bug there.
  EXPECT_GT(
      failures(Technique::Fur, "fur.vert", "vec4(transpose(inverse(mat3(toWorld))) * vNormal, 0.0)",
               "vec4(vNormal, 0.0)"),
      500u);
}

TEST_F(TransformedMutantTest, ThePositionLeftInModelSpaceFails) {
  EXPECT_GT(
      failures(Technique::Phong, "common/vertex.glsl", "worldPos = toWorld * vec4(position, 1.0);",
               "worldPos = vec4(position, 1.0);"),
      500u);
}

TEST_F(TransformedMutantTest, TheNormalNotRenormalizedFails) {
  EXPECT_GT(failures(Technique::Diffuse, "diffuse.frag", "vec3 N = normalize(normal.xyz)",
                     "vec3 N = normal.xyz"),
            500u);
}

TEST_F(TransformedMutantTest, TheEyeAtTheOriginFails) {  // V as if world space were eye space
  EXPECT_GT(failures(Technique::Phong, "common/entry.glsl", "normalize(cameraPos - worldPos.xyz)",
                     "normalize(-worldPos.xyz)"),
            200u);  // the highlight moves (468 pixels on llvmpipe)
}

TEST_F(TransformedMutantTest, TheReflectionTheWrongWayFails) {
  EXPECT_GT(failures(Technique::Phong, "common/lights.glsl", "vec3 R = reflect(-V, N);",
                     "vec3 R = reflect(V, N);"),
            200u);
}

TEST_F(TransformedMutantTest, ABackFaceNotTurnedFails) {
  EXPECT_GT(
      failures(Technique::Diffuse, "diffuse.frag", " * (gl_FrontFacing ? 1.0 : -1.0)", "", true),
      500u);
  // The surface entry point's flip, which phong and normalmap (without a map) light by.
  EXPECT_GT(failures(Technique::NormalMap, "common/entry.glsl",
                     "s.normal = N * (s.frontFacing ? 1.0 : -1.0);", "s.normal = N;", true),
            500u);
}

TEST_F(TransformedMutantTest, AColorAppliedToOneChannelFails) {
  EXPECT_GT(failures(Technique::Phong, "common/entry.glsl", "vec3 lit = ambient * s.albedo;",
                     "vec3 lit = ambient.r * s.albedo;"),
            500u);
  EXPECT_GT(
      failures(Technique::Phong, "common/lights.glsl", "specularColor * specularTerm(N, L, V)",
               "specularColor.r * specularTerm(N, L, V)"),
      100u);
}

// The camera's orientation, on the screen: an emissive red cube one unit along `up` from the
// target, a green one along forward x up (the right), a blue one at the target. In every
// renderer, from each eye and with each up (a rolled camera, one looking straight down), red
// must show above blue and green to its right — where the definition puts them, not where the
// camera's own matrices put them. Broken by hand in src/scene/camera.cpp: x = up x z (the
// picture mirrored) fails 16 checks, y = z x x (upside down) 8.
struct Marker {
  float x = 0.0f, y = 0.0f;
  int pixels = 0;
};

Marker find(const Image8& image, int channel) {
  Marker m;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      bool mine = p[channel] > 200;
      for (int c = 0; c < 3; ++c) mine = mine && (c == channel || p[c] < 60);
      if (!mine) continue;
      m.x += float(x);
      m.y += float(y);
      ++m.pixels;
    }
  if (m.pixels) m.x /= float(m.pixels), m.y /= float(m.pixels);
  return m;
}

// Catches a camera whose up or right is flipped or swapped (look-at, projection, read-back order).
TEST_F(TransformedTest, UpStaysUpAndRightStaysRight) {
  struct View {
    glm::vec3 eye, target, up;
  };
  const View views[] = {{{0.0f, 0.0f, 6.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}},
                        {{4.0f, 2.5f, 3.0f}, {0.5f, 0.2f, -0.3f}, {0.0f, 1.0f, 0.0f}},
                        {{1.0f, 0.5f, 5.0f}, {0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f}},    // rolled
                        {{0.0f, 6.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}}};  // down
  for (const View& v : views) {
    glm::vec3 forward = glm::normalize(v.target - v.eye);
    glm::vec3 right = glm::normalize(glm::cross(forward, v.up));
    glm::vec3 up = glm::cross(right, forward);
    Scene scene;
    scene.camera = {.eye = v.eye, .target = v.target, .up = v.up, .fovY = 0.9f};
    int cube = scene.addMesh(createCube({.halfSize = 0.2f}));
    for (auto [place, color] :
         {std::pair{v.target + up, glm::vec3(1, 0, 0)},
          std::pair{v.target + right, glm::vec3(0, 1, 0)}, std::pair{v.target, glm::vec3(0, 0, 1)}})
      scene.root.add(
          {.local = glm::translate(glm::mat4(1.0f), place),
           .mesh = cube,
           .material = scene.addMaterial(
               {.technique = Technique::Phong, .color = glm::vec3(0.0f), .emissive = color})});
    auto both = renderBoth(scene);
    ASSERT_TRUE(both) << both.error().message;
    for (auto [name, picture] : both->named()) {
      Marker red = find(*picture, 0), green = find(*picture, 1), blue = find(*picture, 2);
      ASSERT_GT(red.pixels * green.pixels * blue.pixels, 0) << name << ": every marker in view";
      EXPECT_LT(red.y, blue.y - 10.0f) << name << " up " << v.up.x << "," << v.up.y << "," << v.up.z
                                       << ": the cube along up shows above (rows down)";
      EXPECT_NEAR(red.x, blue.x, 3.0f) << name << ": and straight above";
      EXPECT_GT(green.x, blue.x + 10.0f) << name << ": the cube along forward x up shows right";
      EXPECT_NEAR(green.y, blue.y, 3.0f) << name << ": and level with it";
    }
  }
}

}  // namespace
}  // namespace shadelab
