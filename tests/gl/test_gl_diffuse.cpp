// The `diffuse` scene: its golden image, and the physics behind it — the floor under the light
// shows I * cos(theta) / d^2, computed here from the same camera, pixel by pixel.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/matrix.hpp>

#include "base/color.h"
#include "base/file.h"
#include "base/image_io.h"
#include "builtin/scene_spec.h"
#include "builtin_support.h"
#include "gl/floor_physics.h"
#include "gl/gl_environment.h"
#include "raster/renderer.h"
#include "test_support.h"

namespace shadelab {
namespace {

constexpr int kWidth = 320, kHeight = 180;

Result<Image8> renderBuiltin(const std::string& name, const std::vector<std::string>& sets, float t,
                             const std::string& shaderDir, int msaa) {
  auto scene = test::builtinScene(name, sets, t);
  if (!scene) return scene.error();
  return test::renderScene(
      *scene, {.shaderDir = shaderDir, .width = kWidth, .height = kHeight, .msaa = msaa});
}

using test::PhysicsCheck;

class DiffuseTest : public test::GlTest {};

// Catches any change of the diffuse picture, exactly, on the pinned llvmpipe only (FLIP elsewhere);
// the physics below is what holds on other drivers.
TEST_F(DiffuseTest, MatchesGolden) {
  auto image = renderBuiltin("diffuse", {}, 0.5f, test::shaderDir(), 0);
  ASSERT_TRUE(image) << image.error().message;
  test::expectMatchesGolden(*image, "diffuse");
}

// Catches any change of the scenegraph picture (slide 23's hierarchy), exactly on the pinned
// llvmpipe only.
TEST_F(DiffuseTest, ScenegraphMatchesGolden) {
  auto image = renderBuiltin("scenegraph", {}, 1.5f, test::shaderDir(), 0);
  ASSERT_TRUE(image) << image.error().message;
  test::expectMatchesGolden(*image, "scenegraph");
}

PhysicsCheck checkFloorIrradiance(const std::string& shaderDir) {
  test::TempDir dir;
  Image8 gray = Image8::create(4, 4, 3, 200);
  if (!savePng(gray, dir.path("gray.png"))) return {.failures = {"cannot write gray.png"}};
  auto image = renderBuiltin("diffuse",
                             {"teapot.show=false", "floor.texture=" + dir.path("gray.png"),
                              "exposure=" + std::to_string(test::kFloorExposure),
                              "camera.eye=0,7,9", "camera.target=0,0,0"},
                             0.0f, shaderDir, 1);
  return test::checkFloorIrradiance(image, kWidth, kHeight);
}

// Catches a wrong falloff, a missing cosine, a light or floor point in the wrong space, a flipped
// L: each floor pixel against I cos(theta) / d^2.
TEST_F(DiffuseTest, FloorShowsInverseSquareIrradiance) {
  PhysicsCheck check = checkFloorIrradiance(test::shaderDir());
  EXPECT_GE(check.checked, 8) << "too few of the chosen floor points are in view";
  for (const std::string& f : check.failures) ADD_FAILURE() << f;
}

// The same check against deliberately broken copies of diffuse.frag: it must fail them.
class MutantShaderTest : public test::GlTest {
 protected:
  std::string mutate(const std::string& from, const std::string& to) {
    return test::mutateShaders(dir.path(), "diffuse.frag", from, to);
  }
  test::TempDir dir;
};

// Shows the floor check sees a missing 1/d^2.
TEST_F(MutantShaderTest, NoAttenuationFailsThePhysicsCheck) {
  PhysicsCheck check = checkFloorIrradiance(mutate("1.0 / (dist * dist)", "1.0"));
  EXPECT_GE(check.checked, 8);
  EXPECT_GE(check.failures.size(), size_t(check.checked)) << "every point should be off";
}

// Shows the floor check sees 1/d in place of 1/d^2.
TEST_F(MutantShaderTest, LinearFalloffFailsThePhysicsCheck) {
  PhysicsCheck check = checkFloorIrradiance(mutate("1.0 / (dist * dist)", "10.0 / (dist * 100.0)"));
  EXPECT_GE(check.failures.size(), size_t(check.checked / 2));
}

// Shows the floor check sees a missing cos(theta).
TEST_F(MutantShaderTest, NoCosineFailsThePhysicsCheck) {
  PhysicsCheck check = checkFloorIrradiance(mutate("max(0.0, dot(L, N))", "1.0"));
  EXPECT_GE(check.failures.size(), size_t(check.checked / 2));
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// Hot reload, as the viewer will use it: a good edit takes effect, a broken or empty file is an
// error and the last good programs stay in use.
class ReloadTest : public test::GlTest {
 protected:
  test::TempDir dir;
};

// Catches hot reload losing the last good programs on a broken or empty file, or not taking a good
// edit; not a shader's math.
TEST_F(ReloadTest, KeepsTheLastGoodProgramsUntilTheFileIsFixed) {
  std::filesystem::copy(test::shaderDir(), dir.path("shaders"),
                        std::filesystem::copy_options::recursive);
  std::string frag = dir.path("shaders/diffuse.frag");
  auto original = readTextFile(frag);
  ASSERT_TRUE(original);
  auto scene = test::builtinScene("diffuse", {}, 0.5f);
  ASSERT_TRUE(scene);
  auto renderer =
      Renderer::create({.shaderDir = dir.path("shaders"), .width = 64, .height = 36, .msaa = 1});
  ASSERT_TRUE(renderer) << renderer.error().message;
  ASSERT_TRUE(renderer->upload(*scene));
  auto centre = [&] {
    renderer->render(*scene);
    Image8 image = renderer->readback();
    const uint8_t* p = image.at(32, 30);  // the floor in front of the teapot
    return glm::ivec3(p[0], p[1], p[2]);
  };
  glm::ivec3 wood = centre();
  EXPECT_GT(wood.x, wood.z);  // brown: more red than blue

  ASSERT_TRUE(writeFileAtomic(
      frag, std::string("#version 330 core\nout vec4 outputColor;\n"
                        "void main() { outputColor = vec4(0.0, 1.0, 0.0, 1.0); }\n")));
  ASSERT_TRUE(renderer->reloadShaders());
  EXPECT_EQ(centre(), glm::ivec3(0, 255, 0)) << "the edit takes effect";

  ASSERT_TRUE(writeFileAtomic(
      frag, std::string("#version 330 core\nout vec4 outputColor;\nvoid main() {\n")));
  auto broken = renderer->reloadShaders();
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("diffuse.frag:"), std::string::npos)
      << broken.error().message;
  EXPECT_EQ(centre(), glm::ivec3(0, 255, 0)) << "the last good program stays";

  ASSERT_TRUE(writeFileAtomic(frag, std::string()));
  auto empty = renderer->reloadShaders();
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("shader file is empty"), std::string::npos)
      << empty.error().message;
  EXPECT_EQ(centre(), glm::ivec3(0, 255, 0));

  ASSERT_TRUE(writeFileAtomic(frag, *original));
  ASSERT_TRUE(renderer->reloadShaders());
  EXPECT_EQ(centre(), wood) << "fixed: back to the original";
}

}  // namespace
}  // namespace shadelab
