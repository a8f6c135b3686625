// Shell fur: one instanced draw is the same picture as a draw per shell; with lag the outer
// shells trail a spin (and without it they do not); gravity pulls the tips down; the golden.
#include <cmath>

#include <sstream>

#include <fmt/format.h>

#include "builtin_support.h"
#include "compare/metrics.h"
#include "gl/gl_environment.h"
#include "gl/pixel_rays.h"
#include "raster/renderer.h"
#include "scene/shapes.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kWidth = 320, kHeight = 180;

Image8 renderFur(const std::vector<std::string>& sets, float t, bool instanced = true,
                 const std::string& shaderDir = test::shaderDir(), int msaa = 0) {
  auto image = test::renderBuiltin("fur", sets, t,
                                   {.shaderDir = shaderDir,
                                    .width = kWidth,
                                    .height = kHeight,
                                    .msaa = msaa,
                                    .furInstancing = instanced});
  EXPECT_TRUE(image) << image.error().message;
  return image ? *image : Image8();
}

class FurTest : public test::GlTest {};

// Catches the instanced path (gl_InstanceID, shellBase) drawing other shells than the one-by-one
// path. Both sides run the same shaders: it cannot catch a bug in them.
TEST_F(FurTest, OneInstancedDrawEqualsADrawPerShell) {
  Image8 instanced = renderFur({}, 0.5f, true), separate = renderFur({}, 0.5f, false);
  ASSERT_FALSE(instanced.empty());
  EXPECT_TRUE(instanced == separate) << "30 shells, instanced or one by one, must match";
}

// Where the furry shape lies, seen from straight above on black: its coverage (any lit pixel)
// and the direction of its long axis (from the coverage's second moments), in radians.
struct Shape {
  int pixels = 0;
  glm::vec2 centroid{0.0f};
  float axis = 0.0f;
};
Shape shapeOf(const Image8& image) {
  Shape s;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      if (p[0] + p[1] + p[2] < 6) continue;
      ++s.pixels;
      sx += x;
      sy += y;
      sxx += double(x) * x;
      syy += double(y) * y;
      sxy += double(x) * y;
    }
  if (s.pixels == 0) return s;
  double n = s.pixels, mx = sx / n, my = sy / n;
  double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  s.centroid = {float(mx), float(my)};
  s.axis = float(0.5 * std::atan2(2.0 * cxy, cxx - cyy));
  return s;
}

const std::vector<std::string> kFromAbove = {"camera.eye=0,9,0", "camera.target=0,0,0",
                                             "camera.up=0,0,-1", "camera.fov=0.8",
                                             "floor.show=false", "sky.intensity=0",
                                             "fur.density=1",    "fur.length=1.2",
                                             "fur.gravity=0",    "spin=1.5"};

std::vector<std::string> with(std::vector<std::string> sets, const std::string& extra) {
  sets.push_back(extra);
  return sets;
}

// Slide 59's lag: shell i is drawn with the pose of i/4 steps ago. Spinning at 1.5 rad/s with
// 0.05 s a step, the outermost shells are 7 steps (0.5 rad) behind; the whole fur's long axis
// turns back toward where the teapot was, partway. Without lag it stays with the skin.
// Catches shells not taking past poses (no lag), lag with no lag asked for, fur left in model
// space.
TEST_F(FurTest, OuterShellsTrailTheSpinOnlyWithLag) {
  const float t = 1.0f;
  Shape skin = shapeOf(renderFur(with(kFromAbove, "fur.shells=1"), t, true, test::shaderDir(), 1));
  Shape before =
      shapeOf(renderFur(with(kFromAbove, "fur.shells=1"), t - 0.2f, true, test::shaderDir(), 1));
  Shape lagging =
      shapeOf(renderFur(with(kFromAbove, "fur.lag=0.05"), t, true, test::shaderDir(), 1));
  Shape still = shapeOf(renderFur(with(kFromAbove, "fur.lag=0"), t, true, test::shaderDir(), 1));
  ASSERT_GT(skin.pixels, 1000);
  float back = before.axis - skin.axis;  // which way "earlier" turns the shape on screen
  ASSERT_GT(std::abs(back), 0.2f) << "0.2 s at 1.5 rad/s should turn the teapot visibly";
  float lag = lagging.axis - skin.axis, none = still.axis - skin.axis;
  EXPECT_GT(lag * (back > 0 ? 1.0f : -1.0f), 0.05f)
      << "with lag the fur's axis should turn toward the past: " << lag << " rad";
  EXPECT_LT(std::abs(lag), 0.5f) << "but not past the outermost shell's 0.5 rad";
  EXPECT_LT(std::abs(none), 0.02f) << "without lag the fur stays on the skin: " << none << " rad";
  EXPECT_GT(lagging.pixels, skin.pixels) << "the fur covers more than the skin";
}

// Catches gravity ignored or pulling the wrong way.
TEST_F(FurTest, GravityPullsTheTipsDown) {
  const std::vector<std::string> side = {"floor.show=false", "sky.intensity=0", "fur.density=1",
                                         "fur.length=1.2", "spin=0"};
  Shape up = shapeOf(renderFur(with(side, "fur.gravity=0"), 0.0f, true, test::shaderDir(), 1));
  Shape down = shapeOf(renderFur(with(side, "fur.gravity=0.6"), 0.0f, true, test::shaderDir(), 1));
  EXPECT_GT(down.centroid.y - up.centroid.y, 1.0f) << "rows grow downward";
}

// Catches any change of the fur picture, exactly on the pinned llvmpipe only.
TEST_F(FurTest, MatchesGolden) {
  test::expectMatchesGolden(renderFur({}, 0.5f), "fur");
}

// Shows the golden, even by the loose off-pinned rule, sees shells that are not pushed out.
TEST_F(FurTest, GoldenFailsWithoutTheShellOffset) {
  test::TempDir dir;
  std::string shaders = test::mutateShaders(
      dir.path(), "fur.vert", "float(shell) * shellOffset * vNormal", "0.0 * vNormal");
  test::expectFailsGolden(renderFur({}, 0.5f, true, shaders), "fur", "the shells not pushed out");
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// The optimisation (back-facing shells culled: they lie behind the skin) against the plain
// method: within FLIP 0.01 of it (measured: 0.003 at 1920x1080).
// Catches the culling optimisation removing visible shells. Both sides run the same shaders.
TEST_F(FurTest, CullingHiddenShellsKeepsThePicture) {
  auto scene = test::builtinScene("fur", {}, 0.5f);
  ASSERT_TRUE(scene);
  RendererDesc desc{.shaderDir = test::shaderDir(), .width = kWidth, .height = kHeight};
  auto culled = test::renderScene(*scene, desc);
  desc.furCullBackShells = false;
  auto plain = test::renderScene(*scene, desc);
  ASSERT_TRUE(culled && plain);
  auto flip = computeFlip(*plain, *culled);
  ASSERT_TRUE(flip);
  EXPECT_LT(flip->mean, 0.01f);
  EXPECT_FALSE(*plain == *culled) << "the culled shells were not all hidden";
}

// With MSAA the shells are drawn after the resolve, at one sample per pixel, depth-tested
// against the resolved depth (RendererDesc::furShellsAfterResolve): within FLIP 0.01 of the
// shells multisampled (measured: 0.0012 at 1920x1080), in the sRGB8 target and the linear one.
// Catches the resolve's depth missing or stale (shells hidden by the skin, the handle or the
// floor show through), the shells drawn twice or not at all, and the skin leaving the
// multisampled pass: with one shell (the skin alone) both methods draw the same bytes.
TEST_F(FurTest, ShellsAfterTheResolveKeepThePicture) {
  if (resolveMsaa(0) < 4) GTEST_SKIP() << "the driver has no 4x MSAA";
  for (bool linear : {false, true}) {
    SCOPED_TRACE(linear ? "linear target" : "sRGB8 target");
    for (int shells : {30, 1}) {
      auto scene = test::builtinScene("fur", {fmt::format("fur.shells={}", shells)}, 0.5f);
      ASSERT_TRUE(scene);
      RendererDesc desc{.shaderDir = test::shaderDir(),
                        .width = kWidth,
                        .height = kHeight,
                        .msaa = 4,
                        .linearTarget = linear};
      auto late = test::renderScene(*scene, desc);
      desc.furShellsAfterResolve = false;
      auto multisampled = test::renderScene(*scene, desc);
      ASSERT_TRUE(late && multisampled);
      if (shells == 1) {
        EXPECT_TRUE(*late == *multisampled) << "the skin alone must stay multisampled";
        continue;
      }
      auto flip = computeFlip(*multisampled, *late);
      ASSERT_TRUE(flip);
      EXPECT_LT(flip->mean, 0.01f);
      EXPECT_FALSE(*late == *multisampled) << "the shells were not drawn after the resolve";
    }
  }
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// Gravity against shell height: shell i, at h = i / shells, is pulled by gravity * h^2 (slide
// 60: the tips bend most, the roots not at all). A furred square seen from straight above,
// gravity along +x, and a strand texture whose strands grow with v (as long as v), so that at
// each depth z the outermost shell drawn is the one at h = v: the fur's right edge there must
// sit h^2 * gravity beyond the skin's. A bend linear in h (or none, or the wrong sign) puts the
// edge elsewhere — at h = 0.5 half the gravity instead of a quarter.
constexpr int kGravitySize = 320;
constexpr int kGravityShells = 30;
constexpr float kGravity = 0.8f, kFurLengthUnits = 0.6f;

Scene gravityScene() {
  Scene s;
  Image8 strands = Image8::create(4, 64, 1);
  for (int y = 0; y < 64; ++y)  // texel row y holds v = (y + 0.5) / 64 (rows are uploaded as is)
    for (int x = 0; x < 4; ++x)
      strands.at(x, y)[0] = uint8_t(std::lround(255.0f * (y + 0.5f) / 64));
  int texture =
      s.addTexture({.name = "strands", .image = strands, .srgb = false, .anisotropy = 1.0f});
  s.root.add({.name = "square",
              .mesh = s.addMesh(createPlane({.halfSize = 1.0f})),
              .material = s.addMaterial({.technique = Technique::Fur,
                                         .color = glm::vec3(1.0f),
                                         .fur = {.shells = kGravityShells,
                                                 .length = kFurLengthUnits,
                                                 .strands = texture,
                                                 .strandScale = 1.0f,
                                                 .rootShade = 1.0f,
                                                 .gravity = {kGravity, 0.0f, 0.0f}}})});
  s.lights = {{.position = {0.4f, 10.0f, 0.0f}, .color = glm::vec3(150.0f)}};
  s.camera = {.eye = {0.4f, 12.0f, 0.0f},
              .target = {0.4f, 0.0f, 0.0f},
              .up = {0.0f, 0.0f, -1.0f},
              .fovY = 0.38f};
  return s;
}

struct GravityCheck {
  int rows = 0;
  std::vector<std::string> failures;
};

GravityCheck checkGravity(const Image8& image, const Camera& camera) {
  GravityCheck c;
  const int n = kGravitySize;
  for (int py = 0; py < n; ++py) {
    // The row's depth z on the plane of its outermost shell (found in two steps: the height
    // depends on z through v).
    float h = 0.0f, z = 0.0f;
    for (int step = 0; step < 3; ++step) {
      test::Ray ray = test::pixelRay(camera, n, n, n / 2, py);
      float y = h * kFurLengthUnits;
      z = (ray.origin + ray.direction * ((y - ray.origin.y) / ray.direction.y)).z;
      float v = (z + 1.0f) * 0.5f;
      h = (std::ceil(v * kGravityShells) - 1.0f) / kGravityShells;  // the last shell below v
    }
    if (z < -0.9f || z > 0.9f) continue;
    int right = -1;
    for (int px = n - 1; px >= 0 && right < 0; --px)
      if (image.at(px, py)[0] > 8) right = px;
    if (right < 0) continue;
    ++c.rows;
    auto xAt = [&](int px, float height) {  // where pixel px's centre ray meets a shell's plane
      test::Ray a = test::pixelRay(camera, n, n, px, py);
      return (a.origin + a.direction * ((height - a.origin.y) / a.direction.y)).x;
    };
    // The outermost shell's tip, or (its soft tip being faint) one of the two below it.
    float lo = std::max(h - 2.0f / kGravityShells, 0.0f);
    // A strand's 8-bit length is v to within 1/255, an eighth of a shell's step at 30 shells:
    // near a shell's height the next one may show too.
    float v = (z + 1.0f) * 0.5f;
    float hi = (std::ceil(v * kGravityShells + 0.15f) - 1.0f) / kGravityShells;
    float want = 1.0f + kGravity * hi * hi, wantLow = 1.0f + kGravity * lo * lo;
    float height = h * kFurLengthUnits;
    float pixel = xAt(right + 1, height) - xAt(right, height);
    float got = xAt(right, height) + 0.5f * pixel;  // the pixel's right edge
    if (!(got >= wantLow - 1.5f * pixel && got <= want + 1.5f * pixel)) {
      std::ostringstream s;
      s << "row " << py << " (z " << z << ", h " << h << "): the fur ends at x " << got
        << ", gravity * h^2 puts it at " << wantLow << " to " << want;
      c.failures.push_back(s.str());
    }
  }
  return c;
}

class FurGravityTest : public test::GlTest {
 protected:
  GravityCheck run(const std::string& shaderDir = test::shaderDir()) {
    Scene scene = gravityScene();
    auto image = test::renderScene(
        scene, {.shaderDir = shaderDir, .width = kGravitySize, .height = kGravitySize, .msaa = 1});
    EXPECT_TRUE(image) << image.error().message;
    return image ? checkGravity(*image, scene.camera) : GravityCheck{};
  }
};

// Catches gravity linear in height, on one component, or scaled wrongly: each shell row's drop
// against g h^2.
TEST_F(FurGravityTest, TipsBendAsTheSquareOfTheirHeight) {
  GravityCheck c = run();
  EXPECT_GT(c.rows, 100);
  std::printf("%d rows checked, %zu off\n", c.rows, c.failures.size());
  for (size_t i = 0; i < std::min<size_t>(c.failures.size(), 4); ++i)
    ADD_FAILURE() << c.failures[i];
  EXPECT_TRUE(c.failures.empty()) << c.failures.size() << " of " << c.rows << " rows";
}

// Shows the h^2 check sees a bend linear in height.
TEST_F(FurGravityTest, ABendLinearInHeightFails) {
  test::TempDir dir;
  GravityCheck c =
      run(test::mutateShaders(dir.path(), "fur.vert", "furGravity * h * h", "furGravity * h"));
  std::printf("gravity * h: %zu of %d rows off\n", c.failures.size(), c.rows);
  EXPECT_GT(c.failures.size(), size_t(c.rows / 2)) << "gravity * h must fail the check";
}

}  // namespace
}  // namespace shadelab
