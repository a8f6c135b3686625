// The scene on screen (live/live_scene.h), as the viewer and the web page drive it: a change that
// fails leaves the scene drawing, a reloaded scene file keeps what the person set and takes the
// file's new defaults, the orbit camera turns about the target, from the viewer and the page alike.
#include <glm/geometric.hpp>

#include "base/file.h"
#include "builtin/common.h"
#include "gl/gl_environment.h"
#include "live/camera_input.h"
#include "live/live_scene.h"
#include "scene/orbit.h"
#include "test_support.h"

namespace shadelab {
namespace {

class LiveSceneTest : public test::GlTest {
 protected:
  LiveScene live{test::shaderDir(), 1};
  void SetUp() override {
    test::GlTest::SetUp();
    if (!IsSkipped()) {
      ASSERT_TRUE(live.resize({64, 36}));
    }
  }
  Image8 draw() {
    live.pose(0.5f);
    live.render();
    return live.renderer().readback();
  }
};

// Catches a reload that keeps every old value (the file's edited light would never show) or
// forgets what the person set.
TEST_F(LiveSceneTest, AReloadedFileKeepsTheParamsSetAndTakesItsNewDefaults) {
  test::TempDir dir;
  auto text = readTextFile(test::sourcePath("examples/slide23.json"));
  ASSERT_TRUE(text);
  std::string file = dir.path("scene.json");
  ASSERT_TRUE(writeFileAtomic(file, *text));
  ASSERT_TRUE(live.open(file, 0.0f));
  ASSERT_TRUE(live.set("exposure=9", 0.0f));
  auto unchanged = live.reloadChangedSceneFile(0.0f);
  EXPECT_TRUE(unchanged && !*unchanged) << "nothing saved yet";
  std::string dimmer = *text;
  size_t at = dimmer.find("\"color\": [10, 10, 8]");
  ASSERT_NE(at, std::string::npos);
  dimmer.replace(at, 20, "\"color\": [4, 4, 3]");
  ASSERT_TRUE(writeFileAtomic(file, dimmer));
  auto reloaded = live.reloadChangedSceneFile(0.0f);
  ASSERT_TRUE(reloaded) << reloaded.error().message;
  EXPECT_TRUE(*reloaded);
  EXPECT_EQ(live.params().get(kExposure), 9.0f) << "set by the person: kept";
  EXPECT_EQ(live.params().get(lightKeys(0).color), glm::vec3(4, 4, 3)) << "the file's new light";
  EXPECT_EQ(live.scene().lights.at(0).color, glm::vec3(4, 4, 3));
  // A broken save: the error names the file, the scene stays.
  Image8 before = draw();
  ASSERT_TRUE(writeFileAtomic(file, "{\"nodes\": [\n  {\"name\": }\n]}"));
  auto broken = live.reloadChangedSceneFile(0.0f);
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("scene.json:2:"), std::string::npos)
      << broken.error().message;
  EXPECT_TRUE(draw() == before);
}

// Catches a failed change that leaves half of itself behind.
TEST_F(LiveSceneTest, AChangeThatFailsLeavesTheSceneOnScreen) {
  ASSERT_TRUE(live.open("diffuse", 0.0f));
  Image8 before = draw();
  auto missing = live.set("mesh=" + test::dataPath("obj/does-not-exist.obj"), 0.0f);
  EXPECT_FALSE(missing);
  EXPECT_EQ(live.params().getString("mesh"), "") << "the Params as they were";
  EXPECT_FALSE(live.set("exposure=1e9", 0.0f)) << "out of range";
  EXPECT_TRUE(draw() == before);
  EXPECT_FALSE(live.open("no-such-scene", 0.0f));
  EXPECT_EQ(live.spec().name, "diffuse");
}

// Catches an orbit that drifts off its target or zooms the wrong way.
TEST_F(LiveSceneTest, TheOrbitTurnsAboutTheTargetAndZooms) {
  ASSERT_TRUE(live.open("diffuse", 0.0f));
  glm::vec3 eye = live.params().get(kCameraEye), target = live.params().get(kCameraTarget);
  float distance = glm::distance(eye, target);
  live.orbit({40.0f, -15.0f}, 0.0f);
  live.orbit({25.0f, 0.0f}, 0.0f);  // two moves before a frame: each from the last
  glm::vec3 turned = live.params().get(kCameraEye);
  EXPECT_GT(glm::distance(turned, eye), 0.5f);
  EXPECT_NEAR(glm::distance(turned, target), distance, 1e-4f);
  EXPECT_EQ(live.params().get(kCameraTarget), target);
  live.orbit({0.0f, 0.0f}, 1.0f);
  EXPECT_NEAR(glm::distance(live.params().get(kCameraEye), target), 0.9f * distance, 1e-4f);
}

// The camera Params after `move`, from diffuse's camera.
std::pair<glm::vec3, glm::vec3> movedBy(LiveScene& live, const CameraMove& move) {
  EXPECT_TRUE(live.open("diffuse", 0.0f));
  live.moveCamera(move);
  return {live.params().get(kCameraEye), live.params().get(kCameraTarget)};
}

// One orbit camera, driven from both: the viewer's drag (live/camera_input.h, from its mouse)
// and the page's (LiveScene::orbit, from shadelab_orbit) of the same pixels move the camera
// alike, and as scene/orbit.h moves it; a wheel notch zooms both 10% closer. The viewer's own
// moves: a right-drag pans eye and target together, flying turns about the eye, WASD flies.
// Catches one of them reversed, scaled or dropped, or the page's and the viewer's drifting apart.
TEST_F(LiveSceneTest, TheViewersAndThePagesDragsMoveOneOrbitCamera) {
  ASSERT_TRUE(live.open("diffuse", 0.0f));
  const glm::vec3 eye = live.params().get(kCameraEye), target = live.params().get(kCameraTarget);
  Orbit expected = Orbit::fromCamera(Camera{.eye = eye, .target = target});
  expected.rotate({40.0f, -15.0f});
  live.orbit({40.0f, -15.0f}, 0.0f);  // the page
  glm::vec3 page = live.params().get(kCameraEye);
  auto viewer = movedBy(live, cameraMove({.mouseDelta = {40.0f, -15.0f}, .left = true}));
  EXPECT_EQ(viewer.first, page) << "the viewer's drag is not the page's";
  EXPECT_NEAR(glm::distance(page, expected.eye()), 0.0f, 1e-5f);
  EXPECT_EQ(viewer.second, target);
  ASSERT_TRUE(live.open("diffuse", 0.0f));
  live.orbit({0.0f, 0.0f}, 1.0f);
  auto zoomed = movedBy(live, cameraMove({.wheel = 1.0f}));
  EXPECT_EQ(zoomed.first, live.params().get(kCameraEye));
  EXPECT_NEAR(glm::distance(zoomed.first, target), 0.9f * glm::distance(eye, target), 1e-4f);
  EXPECT_EQ(movedBy(live, cameraMove(
                              {.mouseDelta = {40.0f, -15.0f}, .left = true, .panelHasMouse = true}))
                .first,
            eye)
      << "a drag over the panel moves nothing";
  auto panned =
      movedBy(live, cameraMove({.mouseDelta = {30.0f, 10.0f}, .right = true, .viewHeight = 36.0f}));
  EXPECT_GT(glm::distance(panned.second, target), 0.1f);
  EXPECT_NEAR(glm::distance(panned.first - panned.second, eye - target), 0.0f, 1e-4f);
  auto looked =
      movedBy(live, cameraMove({.mouseDelta = {40.0f, 0.0f}, .left = true, .flying = true}));
  EXPECT_NEAR(glm::distance(looked.first, eye), 0.0f, 1e-4f) << "flying turns about the eye";
  EXPECT_GT(glm::distance(looked.second, target), 0.1f);
  auto flown = movedBy(live, cameraMove({.keys = {0.0f, 0.0f, 1.0f}, .flying = true, .dt = 0.5f}));
  float d = glm::distance(eye, target);
  EXPECT_NEAR(glm::dot(flown.first - eye, glm::normalize(target - eye)), 0.3f * d, 1e-3f * d)
      << "W flies forward 0.6 distances a second";
}

}  // namespace
}  // namespace shadelab
