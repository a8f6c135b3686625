// The `mirror` scene's goldens, and what a planar mirror must do: show what a camera mirrored in
// its plane sees, never show what lies behind its plane, and look the same by either method.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "builtin_support.h"
#include "gl/gl_environment.h"
#include "gl/pixel_rays.h"
#include "raster/renderer.h"
#include "scene/plane.h"
#include "scene/shapes.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kWidth = 320, kHeight = 180;
const float kMirrorHalf = 2.5f;  // the mirror scene's default mirror.size

Image8 render(const Scene& scene, int msaa, const std::string& shaderDir = test::shaderDir()) {
  auto image = test::renderScene(
      scene, {.shaderDir = shaderDir, .width = kWidth, .height = kHeight, .msaa = msaa});
  EXPECT_TRUE(image) << image.error().message;
  return image ? *image : Image8();
}

Scene mirrorScene(const std::vector<std::string>& sets) {
  auto scene = test::builtinScene("mirror", sets, 0.0f);
  EXPECT_TRUE(scene) << scene.error().message;
  return scene ? *scene : Scene();
}

void removeNodes(Scene& scene, std::initializer_list<std::string_view> names) {
  auto& c = scene.root.children;
  c.erase(std::remove_if(c.begin(), c.end(),
                         [&](const Node& n) {
                           return std::find(names.begin(), names.end(), n.name) != names.end();
                         }),
          c.end());
}

// World bounds of a node's own mesh.
Bounds nodeBounds(const Scene& scene, std::string_view name) {
  const Node* node = findNode(scene.root, name);
  glm::mat4 world;
  EXPECT_TRUE(node && worldTransform(scene.root, name, world));
  Bounds local = computeBounds(scene.meshes[size_t(node->mesh)]);
  Bounds b{glm::vec3(1e9f), glm::vec3(-1e9f)};
  for (int i = 0; i < 8; ++i) {
    glm::vec3 corner(i & 1 ? local.max.x : local.min.x, i & 2 ? local.max.y : local.min.y,
                     i & 4 ? local.max.z : local.min.z);
    glm::vec3 p = glm::vec3(world * glm::vec4(corner, 1.0f));
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

int sumAbsDiff(const uint8_t* a, const uint8_t* b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

// Slide 40: the mirror is a hole onto a mirrored copy of the world. So inside the mirror, the
// picture is what a camera mirrored in the plane sees of the real scene (left and right swapped).
// Compared: pixels whose ray meets the mirror (2 px from its edges) with no object in front.
// Every test that draws fails on a GL error (test::GlTest).
class MirrorTest : public test::GlTest {};

// Catches a wrong reflection matrix, winding or clip plane: each mirror pixel against the mirrored
// camera's own render.
TEST_F(MirrorTest, ReflectionIsTheMirroredCamerasView) {
  if (!test::glContext()) GTEST_SKIP() << test::glSkipReason();
  Scene scene = mirrorScene({"mirror.reflectivity=1"});
  Image8 a = render(scene, 1);

  Scene mirrored = scene;
  removeNodes(mirrored, {"mirror", "frame", "floor"});  // all at or behind the mirror's plane
  glm::mat4 r = reflectionMatrix(Plane{});
  mirrored.camera.eye = glm::vec3(r * glm::vec4(scene.camera.eye, 1.0f));
  mirrored.camera.target = glm::vec3(r * glm::vec4(scene.camera.target, 1.0f));
  mirrored.camera.up = glm::mat3(r) * scene.camera.up;
  Image8 b = render(mirrored, 1);
  ASSERT_FALSE(a.empty() || b.empty());

  Bounds teapot = nodeBounds(scene, "teapot"), ball = nodeBounds(scene, "ball");
  int compared = 0, objects = 0, off = 0, total = 0, maxDiff = 0;
  float margin = 2.0f * 2.0f * kMirrorHalf / 140.0f;  // ~2 px at the mirror's distance
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      test::Ray ray = test::pixelRay(scene.camera, kWidth, kHeight, x, y);
      if (ray.direction.y >= 0.0f) continue;
      float t = -ray.origin.y / ray.direction.y;
      glm::vec3 hit = ray.origin + ray.direction * t;
      if (std::abs(hit.x) > kMirrorHalf - margin || std::abs(hit.z) > kMirrorHalf - margin)
        continue;
      if (test::hitsBox(ray, teapot.min, teapot.max, t) ||
          test::hitsBox(ray, ball.min, ball.max, t))
        continue;
      test::Ray bounced{hit, glm::reflect(ray.direction, glm::vec3(0, 1, 0))};
      objects += test::hitsBox(bounced, teapot.min, teapot.max, 100.0f) ||
                 test::hitsBox(bounced, ball.min, ball.max, 100.0f);
      int d = sumAbsDiff(a.at(x, y), b.at(kWidth - 1 - x, y));
      ++compared;
      total += d;
      maxDiff = std::max(maxDiff, d);
      off += d > 6;
    }
  EXPECT_GT(compared, 5000);
  EXPECT_GT(objects, 800) << "the compared pixels should include the objects' reflections";
  // Tolerance: rasterization of the mirrored triangles ties differently on shared edges.
  EXPECT_LE(double(total) / compared, 0.5) << "mean |difference| over " << compared << " pixels";
  EXPECT_LE(off, compared / 200) << off << " of " << compared << " pixels differ by more than 6"
                                 << " (max " << maxDiff << ")";
}

// A bright ball under the floor mirror: without the clip plane its reflection would float above
// the mirror; with it, nothing changes. The same check against a shader that never clips shows
// that the check can see it.
// Catches a clip plane not set, set in the wrong space or with the wrong sign.
TEST_F(MirrorTest, NothingBehindTheMirrorShowsInIt) {
  if (!test::glContext()) GTEST_SKIP() << test::glSkipReason();
  Scene plain = mirrorScene({});
  Scene buried = plain;
  buried.root.add(
      {.name = "buried",
       .local = glm::translate(glm::mat4(1.0f), {-1.4f, -0.6f, 1.2f}),
       .mesh = buried.addMesh(createSphere({.radius = 0.5f})),
       .material = buried.addMaterial({.technique = Technique::Phong, .color = {1, 1, 0}})});
  EXPECT_EQ(render(plain, 1), render(buried, 1));

  test::TempDir dir;
  std::string noClip = test::mutateShaders(dir.path(), "common/vertex.glsl",
                                           "gl_ClipDistance[0] = dot(clipPlane, worldPos);",
                                           "gl_ClipDistance[0] = 1.0;");
  Image8 a = render(plain, 1, noClip), b = render(buried, 1, noClip);
  int differing = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) differing += sumAbsDiff(a.at(x, y), b.at(x, y)) > 30;
  EXPECT_GT(differing, 300) << "without the clip plane the buried ball should show";
}

// The two methods draw the same picture: render-to-texture samples one resolved value per pixel
// where the stencil method keeps every sample, so only antialiased edges may differ.
// Catches one mirror method drawing another picture than the other. Both run the same shaders.
TEST_F(MirrorTest, StencilAndTextureMethodsAgree) {
  if (!test::glContext()) GTEST_SKIP() << test::glSkipReason();
  for (const char* placement : {"floor", "wall"}) {
    std::string where = std::string("mirror.placement=") + placement;
    Image8 stencil = render(mirrorScene({where}), 0);
    Image8 texture = render(mirrorScene({where, "mirror.method=texture"}), 0);
    ASSERT_EQ(stencil.pixels.size(), texture.pixels.size());
    long total = 0;
    int off = 0;
    for (size_t i = 0; i < stencil.pixels.size(); ++i) {
      int d = std::abs(int(stencil.pixels[i]) - int(texture.pixels[i]));
      total += d;
      off += d > 16;
    }
    EXPECT_LE(double(total) / double(stencil.pixels.size()), 0.3) << placement;
    EXPECT_LE(off, int(stencil.pixels.size() / 200)) << placement;
  }
}

// Catches a curved mesh accepted as a planar mirror.
TEST_F(MirrorTest, AMirrorMustBeFlat) {
  if (!test::glContext()) GTEST_SKIP() << test::glSkipReason();
  Scene scene;
  scene.root.add({.name = "ball",
                  .mesh = scene.addMesh(createSphere()),
                  .material = scene.addMaterial({.technique = Technique::PlanarMirror})});
  auto renderer = Renderer::create({.shaderDir = test::shaderDir(), .width = 16, .height = 16});
  ASSERT_TRUE(renderer);
  auto r = renderer->upload(scene);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("node 'ball': a planar mirror's mesh must be flat"),
            std::string::npos)
      << r.error().message;
}

class MirrorGoldenTest : public test::GlTest {};

// Catches any change of the mirror picture, exactly on the pinned llvmpipe only.
TEST_F(MirrorGoldenTest, FloorMatchesGolden) {
  test::expectMatchesGolden(render(mirrorScene({}), 0), "mirror");
}

// Catches any change of the wall-mirror picture, exactly on the pinned llvmpipe only.
TEST_F(MirrorGoldenTest, WallMatchesGolden) {
  test::expectMatchesGolden(render(mirrorScene({"mirror.placement=wall"}), 0), "mirror_wall");
}

// Shows the golden, even by the loose off-pinned rule, sees a mirror pass that does not clip.
TEST_F(MirrorGoldenTest, GoldenFailsWithoutTheClipPlane) {
  test::TempDir dir;
  std::string noClip = test::mutateShaders(dir.path(), "common/vertex.glsl",
                                           "gl_ClipDistance[0] = dot(clipPlane, worldPos);",
                                           "gl_ClipDistance[0] = 1.0;");
  // The wooden floor below the mirror then covers its reflection.
  test::expectFailsGolden(render(mirrorScene({}), 0, noClip), "mirror", "no clip plane");
}

}  // namespace
}  // namespace shadelab
