// Normal mapping: a tilted map on a floor lights it as N' = x T + y B + z N says, in both green
// conventions and both encodings (the test computes every checked pixel); a flat map changes
// nothing; 2- and 3-channel maps of one height field agree; the golden.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/pixel_rays.h"
#include "raster/renderer.h"
#include "scene/shapes.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kWidth = 160, kHeight = 90;
const glm::vec3 kLight(1.0f, 3.0f, -1.0f);
const float kIntensity = 20.0f, kAlbedo = 0.5f;

// Every texel the same tangent-space normal, stored as the encoder stores it.
Image8 constantMap(glm::vec3 n, int channels) {
  n = glm::normalize(n);
  Image8 map = Image8::create(4, 4, channels);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < channels; ++c)
        map.at(x, y)[c] = uint8_t(std::lround((n[c] + 1.0f) * 127.5f));
  return map;
}

// A diffuse floor facing +y (T = +x; v runs toward +z, down the image, so B = up = -z).
Scene floorScene(const Image8* map, const Material& base = {}) {
  Scene s;
  Material m = base;
  m.technique = Technique::NormalMap;
  m.color = glm::vec3(kAlbedo);
  if (map) m.normalMap = s.addTexture({.name = "test", .image = *map, .srgb = false});
  s.root.add({.name = "floor",
              .mesh = s.addMesh(createPlane({.halfSize = 6.0f})),
              .material = s.addMaterial(m)});
  s.lights = {{.position = kLight, .color = glm::vec3(kIntensity), .specular = glm::vec3(0.0f)}};
  s.camera = {.eye = {0.0f, 6.0f, 5.0f}, .target = {0.0f, 0.0f, 0.0f}, .fovY = 0.9f};
  return s;
}

ImageF renderLinear(const Scene& scene, const std::string& shaderDir = test::shaderDir()) {
  auto renderer =
      Renderer::create({.shaderDir = shaderDir,
                        .width = kWidth,
                        .height = kHeight,
                        .msaa = 1,
                        .linearTarget = true});  // readbackLinear: unclamped, more than 8 bits
  EXPECT_TRUE(renderer) << renderer.error().message;
  if (!renderer) return {};
  EXPECT_TRUE(renderer->upload(scene));
  renderer->render(scene);
  return renderer->readbackLinear();
}

// The world normal the formula gives for a map's bytes: decode, rebuild z for 2 channels, flip
// green for DirectX maps, then N' = x T + y B + z N on the floor's frame.
glm::vec3 expectedNormal(const Image8& map, bool slide47, bool greenDown) {
  const uint8_t* b = map.at(0, 0);
  auto decode = [&](uint8_t v) {
    return slide47 ? float(v) / 128.0f - 1.0f : float(v) / 127.5f - 1.0f;
  };
  glm::vec3 n(decode(b[0]), decode(b[1]), 0.0f);
  n.z = map.channels == 3 ? decode(b[2]) : std::sqrt(std::max(0.0f, 1.0f - n.x * n.x - n.y * n.y));
  if (greenDown) n.y = -n.y;
  n = glm::normalize(n);
  const glm::vec3 T(1, 0, 0), B(0, 0, -1), N(0, 1, 0);
  return glm::normalize(n.x * T + n.y * B + n.z * N);
}

// Pixels of the floor whose lit value differs from the formula by more than 1% + 1e-3.
struct Check {
  int checked = 0, wrong = 0;
  std::string first;
};
Check checkFloor(const ImageF& image, const Camera& camera, glm::vec3 normal) {
  Check c;
  for (int y = 2; y < kHeight; y += 4)
    for (int x = 2; x < kWidth; x += 4) {
      test::Ray ray = test::pixelRay(camera, kWidth, kHeight, x, y);
      if (ray.direction.y >= 0.0f) continue;
      glm::vec3 p = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
      if (std::abs(p.x) > 5.9f || std::abs(p.z) > 5.9f) continue;
      glm::vec3 toLight = kLight - p;
      float d2 = glm::dot(toLight, toLight);
      float want =
          kAlbedo * std::max(0.0f, glm::dot(normal, toLight / std::sqrt(d2))) * kIntensity / d2;
      float got = image.at(x, y)[0];
      ++c.checked;
      if (!(std::abs(got - want) <= 0.01f * want + 1e-3f) && c.wrong++ == 0)  // NaN fails too
        c.first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): got " +
                  std::to_string(got) + ", N'.L / d^2 gives " + std::to_string(want);
    }
  return c;
}

class NormalMapTest : public test::GlTest {};

// Catches a wrong decode (not remapped to -1..1), z not rebuilt for 2 channels, T or B swapped or
// negated, the frame in model space: the floor against N' = xT + yB + zN in every encoding.
TEST_F(NormalMapTest, TiltedMapLightsTheFloorAsTheFrameSays) {
  struct Case {
    const char* what;
    glm::vec3 n;
    int channels;
    bool slide47, greenDown;
  };
  const Case cases[] = {
      {"x tilt toward T (+x)", {0.45f, 0.0f, 1.0f}, 3, false, false},
      {"y tilt toward B (-z, up the image)", {0.0f, 0.45f, 1.0f}, 3, false, false},
      {"y tilt, DirectX green: toward +z", {0.0f, 0.45f, 1.0f}, 3, false, true},
      {"2 channels, z rebuilt", {0.3f, -0.4f, 1.0f}, 2, false, false},
      {"slide 47's decode", {-0.3f, 0.2f, 1.0f}, 3, true, false}};
  for (const Case& k : cases) {
    Image8 map = constantMap(k.n, k.channels);
    Material m{.normalDecode = k.slide47 ? NormalDecode::Slide47 : NormalDecode::Exact,
               .normalGreenDown = k.greenDown};
    Scene scene = floorScene(&map, m);
    Check c =
        checkFloor(renderLinear(scene), scene.camera, expectedNormal(map, k.slide47, k.greenDown));
    EXPECT_GT(c.checked, 300) << k.what;
    EXPECT_EQ(c.wrong, 0) << k.what << ": " << c.wrong << " of " << c.checked << " off; "
                          << c.first;
  }
}

// Both tangent handednesses (UVs mirrored in u: w = -1), a mirroring transform on the node (its
// winding flips too) and a strength other than 1: the floor is still lit as N' = x T + y B + z N
// says on the frame the geometry has — T along increasing u, B along decreasing v (up the
// image), N up — with (x, y) scaled by the strength before normalizing.
Check checkHandedness(const Image8& map, bool mirrorUvs, bool mirrorNode, float strength,
                      glm::vec3 T, const std::string& shaderDir = test::shaderDir()) {
  Scene scene = floorScene(&map, {.normalStrength = strength});
  Mesh& plane = scene.meshes[0];
  if (mirrorUvs) {
    for (glm::vec2& uv : plane.uvs) uv.x = 1.0f - uv.x;
    computeTangents(plane);
  }
  if (mirrorNode) scene.root.children[0].local = glm::scale(glm::mat4(1.0f), {-1, 1, 1});
  // The formula: the map's bytes decoded, (x, y) times the strength, on (T, B, N).
  const uint8_t* b = map.at(0, 0);
  glm::vec3 n(b[0] / 127.5f - 1.0f, b[1] / 127.5f - 1.0f, b[2] / 127.5f - 1.0f);
  n = glm::normalize(glm::vec3(n.x * strength, n.y * strength, n.z));
  const glm::vec3 B(0, 0, -1), N(0, 1, 0);
  return checkFloor(renderLinear(scene, shaderDir), scene.camera,
                    glm::normalize(n.x * T + n.y * B + n.z * N));
}

const Image8& tiltedMap() {
  static const Image8 map = constantMap(glm::normalize(glm::vec3(0.3f, 0.35f, 1.0f)), 3);
  return map;
}

// Catches a forgotten handedness (w), w not flipped under a mirroring node, strength on one
// component or not renormalized.
TEST_F(NormalMapTest, BothHandednessesAMirroringTransformAndStrength) {
  struct Case {
    const char* what;
    bool mirrorUvs, mirrorNode;
    float strength;
    glm::vec3 T;  // where u increases, in world space
  };
  const Case cases[] = {{"UVs mirrored in u (w = -1)", true, false, 1.0f, {-1, 0, 0}},
                        {"the node scaled by -1 in x", false, true, 1.0f, {-1, 0, 0}},
                        {"both: the mirrors cancel", true, true, 1.0f, {1, 0, 0}},
                        {"normalmap.strength 2.5", false, false, 2.5f, {1, 0, 0}},
                        {"mirrored UVs at strength 0.4", true, false, 0.4f, {-1, 0, 0}}};
  for (const Case& k : cases) {
    Check c = checkHandedness(tiltedMap(), k.mirrorUvs, k.mirrorNode, k.strength, k.T);
    EXPECT_GT(c.checked, 300) << k.what;
    EXPECT_EQ(c.wrong, 0) << k.what << ": " << c.wrong << " of " << c.checked << " off; "
                          << c.first;
  }
}

// The frame's handedness forgotten, or the strength on one component, as a student does it:
// each fails the check above.
TEST_F(NormalMapTest, AForgottenHandednessOrAHalfAppliedStrengthFails) {
  struct Mutant {
    const char* what;
    const char* file;
    const char* from;
    const char* to;
    bool mirrorUvs, mirrorNode;
    float strength;
    glm::vec3 T;
  };
  const Mutant mutants[] = {{"B without w",
                             "common/entry.glsl",
                             "s.bitangent = s.handedness * cross(N, s.tangent);",
                             "s.bitangent = cross(N, s.tangent);",
                             true,
                             false,
                             1.0f,
                             {-1, 0, 0}},
                            {"w not flipped by a mirroring node",
                             "common/vertex.glsl",
                             "determinant(m) < 0.0 ? -t.w : t.w",
                             "t.w",
                             false,
                             true,
                             1.0f,
                             {-1, 0, 0}},
                            {"strength on x alone",
                             "normalmap.frag",
                             "n.xy *= normalStrength;",
                             "n.x *= normalStrength;",
                             false,
                             false,
                             2.5f,
                             {1, 0, 0}}};
  for (const Mutant& m : mutants) {
    test::TempDir dir;
    std::string shaders = test::mutateShaders(dir.path(), m.file, m.from, m.to);
    Check c = checkHandedness(tiltedMap(), m.mirrorUvs, m.mirrorNode, m.strength, m.T, shaders);
    EXPECT_GT(c.wrong, c.checked / 2) << m.what << ": " << c.wrong << " of " << c.checked;
  }
}

// Catches a tangent used without being made perpendicular to the normal (Gram-Schmidt skipped):
// a file's tangents are often a little off the surface (averaged, or quantized), and the frame
// must still be T, N x T, N. Here every vertex tangent leans 35 degrees into the normal; the
// floor must light as with exact tangents.
Check leaningTangents(const std::string& shaderDir = test::shaderDir()) {
  Image8 map = constantMap({0.45f, -0.3f, 1.0f}, 3);
  Scene scene = floorScene(&map);
  Mesh& floor = scene.meshes[0];
  EXPECT_EQ(floor.tangents.size(), floor.normals.size());
  for (size_t i = 0; i < floor.tangents.size(); ++i) {
    glm::vec3 t = glm::normalize(glm::vec3(floor.tangents[i]) + 0.7f * floor.normals[i]);
    floor.tangents[i] = glm::vec4(t, floor.tangents[i].w);
  }
  return checkFloor(renderLinear(scene, shaderDir), scene.camera,
                    expectedNormal(map, false, false));
}

TEST_F(NormalMapTest, ATangentOffTheSurfaceIsMadePerpendicular) {
  Check c = leaningTangents();
  EXPECT_GT(c.checked, 300);
  EXPECT_EQ(c.wrong, 0) << c.wrong << " of " << c.checked << " off; " << c.first;
}

TEST_F(NormalMapTest, ATangentNotMadePerpendicularFails) {
  test::TempDir dir;
  Check c = leaningTangents(test::mutateShaders(dir.path(), "common/entry.glsl",
                                                "vec3 T = tangent.xyz - N * dot(N, tangent.xyz);",
                                                "vec3 T = tangent.xyz;"));
  EXPECT_GT(c.wrong, c.checked / 2) << c.wrong << " of " << c.checked;
}

// The same check against a shader that always flips green: the OpenGL-convention map is wrong.
TEST_F(NormalMapTest, FlippedGreenFailsTheCheck) {
  test::TempDir dir;
  std::string shaders = test::mutateShaders(dir.path(), "normalmap.frag",
                                            "if (NORMAL_GREEN_DOWN) n.y = -n.y;", "n.y = -n.y;");
  Image8 map = constantMap({0.0f, 0.45f, 1.0f}, 3);
  Scene scene = floorScene(&map);
  Check c =
      checkFloor(renderLinear(scene, shaders), scene.camera, expectedNormal(map, false, false));
  EXPECT_GT(c.wrong, c.checked / 2) << "green flipped should light the floor visibly differently";
}

// (128, 128, 255) with slide 47's decode is exactly (0, 0, 1): the same picture as no map. The
// exact decode reads 128 as +0.004, a tilt of 0.3 degrees: a mean difference under 0.25 of 255.
// Catches a flat map that tilts the normal (decode off by more than a rounding), or a mapped normal
// left in tangent space.
TEST_F(NormalMapTest, FlatMapChangesNothing) {
  auto scene = test::builtinScene("normalmap", {}, 0.5f);
  ASSERT_TRUE(scene) << scene.error().message;
  Image8 flat = Image8::create(4, 4, 3, 128);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) flat.at(x, y)[2] = 255;
  RendererDesc desc{.shaderDir = test::shaderDir(), .width = 320, .height = 180, .msaa = 0};
  Scene none = *scene, slide47 = *scene, exact = *scene;
  int texture = slide47.addTexture({.name = "flat", .image = flat, .srgb = false});
  exact.addTexture({.name = "flat", .image = flat, .srgb = false});
  for (Material& m : none.materials) m.normalMap = -1;
  for (Material& m : slide47.materials) {
    m.normalMap = texture;
    m.normalDecode = NormalDecode::Slide47;
  }
  for (Material& m : exact.materials) m.normalMap = texture;
  auto a = test::renderScene(none, desc), b = test::renderScene(slide47, desc),
       c = test::renderScene(exact, desc);
  ASSERT_TRUE(a && b && c);
  int maxSlide47 = 0, maxExact = 0;
  for (size_t i = 0; i < a->pixels.size(); ++i) {
    maxSlide47 = std::max(maxSlide47, std::abs(int(a->pixels[i]) - int(b->pixels[i])));
    maxExact = std::max(maxExact, std::abs(int(a->pixels[i]) - int(c->pixels[i])));
  }
  long total = 0;
  for (size_t i = 0; i < a->pixels.size(); ++i)
    total += std::abs(int(a->pixels[i]) - int(c->pixels[i]));
  EXPECT_LE(maxSlide47, 1) << "slide 47's decode of 128 is 0: only rounding may differ";
  // The exact decode's 0.3-degree tilt moves the teapot's sharp highlights a little.
  EXPECT_LE(double(total) / double(a->pixels.size()), 0.25);
  EXPECT_LE(maxExact, 6);
}

// One height field stored with z, and with z left out (slide 48): the pictures agree within a
// stated tolerance (mean 0.25 of 255, at most 0.5% of the values off by more than 4).
// Catches z rebuilt wrongly from two channels (without the square root, or not at all).
TEST_F(NormalMapTest, TwoAndThreeChannelMapsAgree) {
  RendererDesc desc{.shaderDir = test::shaderDir(), .width = 320, .height = 180, .msaa = 0};
  auto three = test::renderBuiltin("normalmap", {}, 0.5f, desc);
  auto two = test::renderBuiltin("normalmap", {"normalmap.channels=2"}, 0.5f, desc);
  ASSERT_TRUE(three && two);
  long total = 0;
  int maxDiff = 0;
  for (size_t i = 0; i < three->pixels.size(); ++i) {
    int d = std::abs(int(three->pixels[i]) - int(two->pixels[i]));
    total += d;
    maxDiff = std::max(maxDiff, d);
  }
  int over4 = 0;
  for (size_t i = 0; i < three->pixels.size(); ++i)
    over4 += std::abs(int(three->pixels[i]) - int(two->pixels[i])) > 4;
  // Where a normal is steep (the bricks' bevels), z = sqrt(1 - x^2 - y^2) from 8-bit x and y
  // is off by more than a level: a few highlights move.
  EXPECT_LE(double(total) / double(three->pixels.size()), 0.25);
  EXPECT_LE(over4, int(three->pixels.size() / 200));
  EXPECT_LE(maxDiff, 16);
}

// Debug views show the vectors as a normal map stores them: (n + 1) / 2 in bytes.
// Catches the debug views showing another vector than the frame's.
TEST_F(NormalMapTest, DebugViewsShowTheFrame) {
  Image8 flat = constantMap({0, 0, 1}, 3);
  Scene scene = floorScene(&flat);
  auto renderer =
      Renderer::create({.shaderDir = test::shaderDir(), .width = 64, .height = 36, .msaa = 1});
  ASSERT_TRUE(renderer);
  ASSERT_TRUE(renderer->upload(scene));
  auto pixelFor = [&](DebugView view) {
    scene.debugView = view;
    renderer->render(scene);
    Image8 image = renderer->readback();
    const uint8_t* p = image.at(32, 30);  // the floor
    return glm::ivec3(p[0], p[1], p[2]);
  };
  auto near = [](glm::ivec3 a, glm::ivec3 b) {
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::ivec3(2)));
  };
  EXPECT_TRUE(near(pixelFor(DebugView::Normals), {128, 255, 128}));
  EXPECT_TRUE(near(pixelFor(DebugView::Tangents), {255, 128, 128}));
  glm::ivec3 handed = pixelFor(DebugView::Handedness);
  EXPECT_GT(handed.y, handed.x) << "w = +1 shows green";
}

Result<Image8> renderNormalmapScene(const std::string& shaderDir) {
  return test::renderBuiltin("normalmap", {}, 0.5f,
                             {.shaderDir = shaderDir, .width = 320, .height = 180, .msaa = 0});
}

// Catches any change of the normalmap picture, exactly on the pinned llvmpipe only.
TEST_F(NormalMapTest, MatchesGolden) {
  auto image = renderNormalmapScene(test::shaderDir());
  ASSERT_TRUE(image) << image.error().message;
  test::expectMatchesGolden(*image, "normalmap");
}

// Shows the golden, even by the loose off-pinned rule, sees the map ignored.
TEST_F(NormalMapTest, GoldenFailsWithoutTheMap) {
  test::TempDir dir;
  std::string shaders =
      test::mutateShaders(dir.path(), "normalmap.frag",
                          "if (NORMAL_MAP_ON && dot(s.tangent, s.tangent) > 0.0)", "if (false)");
  test::expectFailsGolden(renderNormalmapScene(shaders), "normalmap", "the map ignored");
}

}  // namespace
}  // namespace shadelab
